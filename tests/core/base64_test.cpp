// Base64 against the test vectors of RFC 4648, section 10, and every padding case.
#include "core/base64.h"

#include <gtest/gtest.h>

#include <string>

namespace {

using sideswipe::core::Base64Encode;

TEST(Base64, Rfc4648TestVectors) {
  EXPECT_EQ(Base64Encode(""), "");
  EXPECT_EQ(Base64Encode("f"), "Zg==");
  EXPECT_EQ(Base64Encode("fo"), "Zm8=");
  EXPECT_EQ(Base64Encode("foo"), "Zm9v");
  EXPECT_EQ(Base64Encode("foob"), "Zm9vYg==");
  EXPECT_EQ(Base64Encode("fooba"), "Zm9vYmE=");
  EXPECT_EQ(Base64Encode("foobar"), "Zm9vYmFy");
}

TEST(Base64, HighBytesUseTheLastLetters) {
  // 0xFF 0xFF 0xFF is six bits of ones four times: "////"; 0xFB 0xEF 0xBE gives "++++" (62s).
  EXPECT_EQ(Base64Encode(std::string("\xFF\xFF\xFF", 3)), "////");
  EXPECT_EQ(Base64Encode(std::string("\xFB\xEF\xBE", 3)), "++++");
  EXPECT_EQ(Base64Encode(std::string("\0", 1)), "AA==");
}

}  // namespace
