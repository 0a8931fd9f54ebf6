// Verifies the quoting helper (core/quoted_string.h): quotes, backslashes and every control
// character are escaped with the short escapes or \uXXXX, so the text is one valid JSON and TOML
// basic string; comment text keeps its quotes but loses its line breaks; UTF-8 is told from
// malformed bytes (cut-short sequences, overlong forms, surrogates, beyond U+10FFFF).
#include "core/quoted_string.h"

#include <gtest/gtest.h>

#include <string>

namespace sideswipe::core {
namespace {

TEST(QuotedString, EscapesQuotesBackslashesAndControlCharacters) {
  EXPECT_EQ(QuotedString("plain"), "\"plain\"");
  EXPECT_EQ(QuotedString("a\"b\\c"), "\"a\\\"b\\\\c\"");
  EXPECT_EQ(QuotedString("l1\nl2\tx\r\b\f"), "\"l1\\nl2\\tx\\r\\b\\f\"");
  EXPECT_EQ(QuotedString(std::string("\x01\x1f\x7f", 3)), "\"\\u0001\\u001f\\u007f\"");
  EXPECT_EQ(QuotedString(std::string(1, '\0')), "\"\\u0000\"");
  EXPECT_EQ(QuotedString("Stra\xc3\x9f"
                         "e"),
            "\"Stra\xc3\x9f"
            "e\"");  // UTF-8 stays as it is
}

TEST(QuotedString, CommentTextKeepsQuotesAndEscapesLineBreaks) {
  EXPECT_EQ(CommentText("a \"b\" \\ c"), "a \"b\" \\ c");
  EXPECT_EQ(CommentText("x\n[contact]\nk = 1"), "x\\n[contact]\\nk = 1");
}

TEST(QuotedString, TellsUtf8FromMalformedBytes) {
  EXPECT_TRUE(IsValidUtf8("ascii"));
  EXPECT_TRUE(IsValidUtf8("\xc3\xa9\xe2\x82\xac\xf0\x9f\x9a\x97"));  // e-acute, euro, car
  EXPECT_FALSE(IsValidUtf8("\xff"));
  EXPECT_FALSE(IsValidUtf8("\xc3"));              // cut short
  EXPECT_FALSE(IsValidUtf8("\xe2\x82"));          // cut short
  EXPECT_FALSE(IsValidUtf8("\xc0\xaf"));          // overlong '/'
  EXPECT_FALSE(IsValidUtf8("\xe0\x80\xaf"));      // overlong '/'
  EXPECT_FALSE(IsValidUtf8("\xed\xa0\x80"));      // a surrogate
  EXPECT_FALSE(IsValidUtf8("\xf4\x90\x80\x80"));  // beyond U+10FFFF
  EXPECT_FALSE(IsValidUtf8("\xc3\x28"));          // not a continuation byte
}

}  // namespace
}  // namespace sideswipe::core
