// Verifies core::Format and the significant-figure helpers (core/text_format.h): every conversion
// prints as std::snprintf prints it (flags, widths, '*', lengths, strings and %%), except that a
// floating conversion that rounds to zero prints no minus sign; the decimals for N significant
// figures and for a value with an uncertainty follow the rounding of the printed digits.
#include "core/text_format.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <cstdio>
#include <limits>
#include <string>

namespace sideswipe::core {
namespace {

TEST(TextFormat, ConversionsPrintAsSnprintf) {
  char expected[256];
  std::snprintf(expected, sizeof expected,
                "%s|%5d|%-4d|%+d|%05.1f|%.3e|%g|%x|%c|%zu|%ld|%llu|%%|%.*f|%*d", "car #1", 42, 7, 3,
                2.25, 12345.678, 0.5, 255u, 'k', std::size_t{9}, -5L, 6ULL, 2, 3.14159, 4, 8);
  EXPECT_EQ(Format("%s|%5d|%-4d|%+d|%05.1f|%.3e|%g|%x|%c|%zu|%ld|%llu|%%|%.*f|%*d", "car #1", 42, 7,
                   3, 2.25, 12345.678, 0.5, 255u, 'k', std::size_t{9}, -5L, 6ULL, 2, 3.14159, 4, 8),
            expected);
  EXPECT_EQ(Format("no conversions"), "no conversions");
  EXPECT_EQ(Format("%s", ""), "");
  const std::string long_text(5000, 'x');
  EXPECT_EQ(Format("[%s]", long_text.c_str()), "[" + long_text + "]");
}

TEST(TextFormat, NoNegativeZero) {
  EXPECT_EQ(Format("%.2f", -0.001), "0.00");
  EXPECT_EQ(Format("%.2f", -0.0), "0.00");
  EXPECT_EQ(Format("%.0f", -0.4), "0");
  EXPECT_EQ(Format("%g", -0.0), "0");
  EXPECT_EQ(Format("%.3e", -0.0), "0.000e+00");
  EXPECT_EQ(Format("%+.1f", -0.04), "+0.0");
  EXPECT_EQ(Format("%6.2f|", -0.001), "  0.00|");
  EXPECT_EQ(Format("%-6.2f|", -0.001), "0.00  |");
  EXPECT_EQ(Format("%.*f", 1, -0.01), "0.0");
  // Values that are not zero at the precision keep their sign; so does a negative infinity.
  EXPECT_EQ(Format("%.2f", -0.006), "-0.01");
  EXPECT_EQ(Format("%.2g", -1e-300), "-1e-300");
  EXPECT_EQ(Format("%.1f", -std::numeric_limits<double>::infinity()), "-inf");
  // A minus in a string argument or an integer is not a number's sign to drop.
  EXPECT_EQ(Format("%s %.1f %d", "x-0.0", -0.01, -0), "x-0.0 0.0 0");
  EXPECT_EQ(Format("%.1f %.1f", -0.01, -2.0), "0.0 -2.0");
}

TEST(TextFormat, DecimalsForSignificantFigures) {
  EXPECT_EQ(DecimalsForSignificant(0.0016, 2), 4);
  EXPECT_EQ(DecimalsForSignificant(1.449, 3), 2);
  EXPECT_EQ(DecimalsForSignificant(254.3, 3), 0);
  EXPECT_EQ(DecimalsForSignificant(25430.0, 3), 0);  // fixed notation: no negative decimals
  EXPECT_EQ(DecimalsForSignificant(9.96, 2), 0);     // rounds to 10: two figures, no decimal
  EXPECT_EQ(DecimalsForSignificant(0.001, 1), 3);
  EXPECT_EQ(DecimalsForSignificant(1000.0, 1), 0);
  EXPECT_EQ(DecimalsForSignificant(0.0, 3), 0);
  EXPECT_EQ(DecimalsForSignificant(std::nan(""), 3), 0);
  EXPECT_EQ(FormatSignificant(0.0016059, 2), "0.0016");
  EXPECT_EQ(FormatSignificant(-0.0016059, 2), "-0.0016");
  EXPECT_EQ(FormatSignificant(1.449, 3), "1.45");
  // Clamped to 9 decimals, a tiny value prints as a zero, without a sign.
  EXPECT_EQ(FormatSignificant(-1e-12, 2), "0.000000000");
}

TEST(TextFormat, DecimalsForAnUncertainty) {
  EXPECT_EQ(DecimalsForSpread(0.03), 2);   // 0.03: one figure
  EXPECT_EQ(DecimalsForSpread(0.3), 1);    // 0.3 (its binary quotient is 2.999...): one figure
  EXPECT_EQ(DecimalsForSpread(0.254), 2);  // 0.25: first digit 2 keeps two figures
  EXPECT_EQ(DecimalsForSpread(2.54), 1);   // 2.5
  EXPECT_EQ(DecimalsForSpread(0.15), 2);   // 0.15
  EXPECT_EQ(DecimalsForSpread(0.1), 2);    // 0.10
  EXPECT_EQ(DecimalsForSpread(0.096), 1);  // 0.1
  EXPECT_EQ(DecimalsForSpread(40.0), 0);   // 40
  EXPECT_EQ(DecimalsForSpread(0.0), 0);
}

}  // namespace
}  // namespace sideswipe::core
