// Verifies core::AppendGeneralNumber (core/general_number.h): the characters printf gives for
// "%.<P>g" at every precision 1-17, for values spread over the whole double range, values on and
// next to rounding boundaries (halves, powers of ten, 9.99...95), and the time history's own kinds
// of number; and that the fast path decides nearly every ordinary value (else it would save
// nothing).
#include "core/general_number.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace sideswipe::core {
namespace {

std::string Printf(double value, int precision) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*g", precision, value);
  return text;
}

void ExpectPrintfCharacters(double value, int precision) {
  std::string cell = "x,";
  AppendGeneralNumber(cell, value, precision);
  ASSERT_EQ(cell, "x," + Printf(value, precision))
      << "value " << Printf(value, 17) << " at precision " << precision;
}

/// Values on and beside the boundaries where printf's rounding or exponent changes.
std::vector<double> BoundaryValues() {
  std::vector<double> values = {0.0,
                                -0.0,
                                1.0,
                                2.0,
                                0.5,
                                1.5,
                                2.5,
                                0.125,
                                1e-5,
                                1e-4,
                                9.9999e-5,
                                0.00099999999995,
                                123456789.0,
                                12345678901.0,
                                9.9999999995,
                                99999.999995,
                                9999999999.5,
                                0.1,
                                0.3,
                                1.0 / 3.0,
                                2.0 / 3.0,
                                -9.81,
                                299792458.0,
                                std::numeric_limits<double>::min(),
                                std::numeric_limits<double>::denorm_min(),
                                std::numeric_limits<double>::max(),
                                std::numeric_limits<double>::infinity(),
                                -std::numeric_limits<double>::infinity(),
                                std::numeric_limits<double>::quiet_NaN()};
  for (int e = -40; e <= 40; ++e) {
    const double p = std::pow(10.0, e);
    for (const double m : {1.0, 5.0, 9.5, 9.95, 9.9999999995, 1.0000000005, 4.5, 0.5}) {
      const double v = m * p;
      values.push_back(v);
      values.push_back(std::nextafter(v, 0.0));
      values.push_back(std::nextafter(v, 2.0 * v));
      values.push_back(-v);
    }
  }
  return values;
}

TEST(GeneralNumber, BoundaryValuesArePrintfCharacters) {
  for (const double v : BoundaryValues()) {
    for (int precision = 1; precision <= 17; ++precision) ExpectPrintfCharacters(v, precision);
  }
}

TEST(GeneralNumber, ValuesOverTheWholeRangeArePrintfCharacters) {
  std::mt19937_64 random(20261221);  // fixed seed: the same values every run
  std::uniform_real_distribution<double> exponent(-320.0, 308.0), mantissa(1.0, 10.0);
  for (int i = 0; i < 100000; ++i) {
    const double v = (i % 2 ? -1.0 : 1.0) * mantissa(random) * std::pow(10.0, exponent(random));
    ExpectPrintfCharacters(v, 1 + i % 17);
  }
  // Uniform bit patterns: every exponent, every mantissa.
  for (int i = 0; i < 50000; ++i) {
    const std::uint64_t bits = random();
    double v = 0.0;
    std::memcpy(&v, &bits, sizeof v);
    ExpectPrintfCharacters(v, 1 + i % 17);
  }
}

TEST(GeneralNumber, TimeHistoryKindsOfNumberArePrintfCharacters) {
  // Times on a 1 kHz grid, sums of a step, small noise, forces, degrees: ten digits.
  for (int i = 0; i < 6000; ++i) {
    const double t = i / 1000.0;
    for (const double v : {t, i * 0.001, 5.3 / 3.6 * std::cos(t), 1e-17 * std::sin(i + 0.5),
                           4321.5 * std::sin(t) * std::exp(-t), t * 57.29577951308232}) {
      ExpectPrintfCharacters(v, 10);
      ExpectPrintfCharacters(v, 6);
    }
  }
}

TEST(GeneralNumber, FastPathDecidesOrdinaryValues) {
  // The fast path hands a value to std::to_chars only within 1e-15 of a rounding boundary: about
  // 2 in 10^5 values of ten digits. Fewer than 1 in 1000 is required of it here.
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> exponent(-20.0, 20.0), mantissa(1.0, 10.0);
  constexpr int kValues = 100000;
  int decided = 0;
  for (int i = 0; i < kValues; ++i) {
    std::string cell;
    decided +=
        AppendGeneralNumberFast(cell, mantissa(random) * std::pow(10.0, exponent(random)), 10);
  }
  EXPECT_GT(decided, kValues - kValues / 1000);
}

}  // namespace
}  // namespace sideswipe::core
