// printf "%.<P>g" characters of a double, fast path and std::to_chars: see general_number.h.
#include "core/general_number.h"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace sideswipe::core {
namespace {

/// 10^0 .. 10^22, every one a double exactly.
constexpr double kPow10[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                             1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
constexpr int kExactPow10 = 22;
/// Largest precision of the fast path: the margin below stays far under 1/2 there [-].
constexpr int kMaxFastPrecision = 13;
/// Relative distance from a rounding boundary the fast path needs: the scaled value carries at
/// most two roundings (2.2e-16 relative), so 1e-15 leaves a factor of four [-].
constexpr double kMargin = 1e-15;
/// The fast path's range of |value| (the scale stays within two exact powers of ten).
constexpr double kSmallest = 1e-30, kLargest = 1e30;
/// log10(2).
constexpr double kLog10Of2 = 0.30102999566398120;

/// |value| * 10^m with at most two roundings, or 0 outside the range.
double Scaled(double a, int m) {
  if (m >= 0) {
    if (m <= kExactPow10) return a * kPow10[m];
    if (m <= 2 * kExactPow10) return a * kPow10[kExactPow10] * kPow10[m - kExactPow10];
    return 0.0;
  }
  if (m >= -kExactPow10) return a / kPow10[-m];
  return 0.0;
}

}  // namespace

bool AppendGeneralNumberFast(std::string& out, double value, int precision) {
  if (precision < 1 || precision > kMaxFastPrecision) return false;
  const double a = std::fabs(value);
  if (!(a >= kSmallest && a <= kLargest)) return false;  // zero, tiny, huge, not finite
  // k = floor(log10 a) is floor(e2 log10 2) or one more, for a in [2^e2, 2^(e2+1)).
  std::uint64_t bits = 0;
  std::memcpy(&bits, &a, sizeof bits);
  const int e2 = static_cast<int>(bits >> 52) - 1023;
  int k = static_cast<int>(std::floor(e2 * kLog10Of2));
  const double lo = kPow10[precision - 1], hi = kPow10[precision];
  double scaled = Scaled(a, precision - 1 - k);
  if (scaled >= hi) {
    ++k;
    scaled = Scaled(a, precision - 1 - k);
  }
  const double margin = scaled * kMargin;
  // Too near the ends of the digit range (the exponent would be uncertain) or out of range.
  if (!(scaled >= lo + margin && scaled <= hi - margin)) return false;
  const double whole = std::floor(scaled);
  const double fraction = scaled - whole;
  if (std::fabs(fraction - 0.5) < margin) return false;  // too near a half: the rounding is open
  std::uint64_t n = static_cast<std::uint64_t>(whole) + (fraction > 0.5 ? 1 : 0);
  int x = k;  // the decimal exponent after rounding to `precision` digits
  if (n == static_cast<std::uint64_t>(hi)) {
    n = static_cast<std::uint64_t>(lo);
    ++x;
  }
  char digits[kMaxFastPrecision];
  for (int i = precision - 1; i >= 0; --i) {
    digits[i] = static_cast<char>('0' + n % 10);
    n /= 10;
  }
  int significant = precision;  // without trailing zeros
  while (significant > 1 && digits[significant - 1] == '0') --significant;

  char text[48];
  char* p = text;
  if (value < 0.0) *p++ = '-';
  if (x >= -4 && x < precision) {
    // Fixed: precision - 1 - x decimals, trailing zeros and a bare point removed.
    if (x >= 0) {
      for (int i = 0; i <= x; ++i) *p++ = digits[i];
      if (significant > x + 1) {
        *p++ = '.';
        for (int i = x + 1; i < significant; ++i) *p++ = digits[i];
      }
    } else {
      *p++ = '0';
      *p++ = '.';
      for (int i = 0; i < -x - 1; ++i) *p++ = '0';
      for (int i = 0; i < significant; ++i) *p++ = digits[i];
    }
  } else {
    // Exponential: d.ddd e+XX, at least two exponent digits.
    *p++ = digits[0];
    if (significant > 1) {
      *p++ = '.';
      for (int i = 1; i < significant; ++i) *p++ = digits[i];
    }
    *p++ = 'e';
    *p++ = x < 0 ? '-' : '+';
    int ax = x < 0 ? -x : x;
    if (ax >= 100) {
      *p++ = static_cast<char>('0' + ax / 100);
      ax %= 100;
    }
    *p++ = static_cast<char>('0' + ax / 10);
    *p++ = static_cast<char>('0' + ax % 10);
  }
  out.append(text, p);
  return true;
}

void AppendGeneralNumber(std::string& out, double value, int precision) {
  if (AppendGeneralNumberFast(out, value, precision)) return;
  char text[64];
  const std::to_chars_result r =
      std::to_chars(text, text + sizeof text, value, std::chars_format::general, precision);
  out.append(text, r.ptr);
}

}  // namespace sideswipe::core
