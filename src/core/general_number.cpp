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
/// Block size of the digit copies [bytes].
constexpr int kCopy = 16;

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

char* WriteGeneralNumberFast(char* out, double value, int precision) {
  if (precision < 1 || precision > kMaxFastPrecision) return nullptr;
  const double a = std::fabs(value);
  if (!(a >= kSmallest && a <= kLargest)) return nullptr;  // zero, tiny, huge, not finite
  // k = floor(log10 a) is floor(e2 log10 2) or one more, for a in [2^e2, 2^(e2+1)); with
  // 78913 / 2^18 for log10 2 (7.9e-7 low) the first k is that or one off: one low, the first
  // scale reaches 10^P and k grows by one; one high, the scale stays below 10^(P-1) and the
  // value goes to std::to_chars.
  std::uint64_t bits = 0;
  std::memcpy(&bits, &a, sizeof bits);
  const int e2 = static_cast<int>(bits >> 52) - 1023;
  int k = (e2 * 78913) >> 18;
  const double lo = kPow10[precision - 1], hi = kPow10[precision];
  double scaled = Scaled(a, precision - 1 - k);
  if (scaled >= hi) {
    ++k;
    scaled = Scaled(a, precision - 1 - k);
  }
  const double margin = scaled * kMargin;
  // Too near the ends of the digit range (the exponent would be uncertain) or out of range.
  if (!(scaled >= lo + margin && scaled <= hi - margin)) return nullptr;
  const auto whole = static_cast<std::int64_t>(scaled);  // floor: 0 < scaled < 2^53
  const double fraction = scaled - static_cast<double>(whole);
  if (std::fabs(fraction - 0.5) < margin) return nullptr;  // too near a half: rounding is open
  std::uint64_t n = static_cast<std::uint64_t>(whole) + (fraction > 0.5 ? 1 : 0);
  int x = k;  // the decimal exponent after rounding to `precision` digits
  if (n == static_cast<std::uint64_t>(hi)) {
    n = static_cast<std::uint64_t>(lo);
    ++x;
  }
  // The digits: all kMaxFastPrecision of n, zero-padded, as two independent chains (the low seven
  // and the high six); the value's own are the last `precision` of them.
  // (The array is longer than the digits: the copies below move fixed blocks of kCopy bytes.)
  char all_digits[kMaxFastPrecision + kCopy + 4] = {};
  {
    auto low = static_cast<std::uint32_t>(n % 10000000);
    auto high = static_cast<std::uint32_t>(n / 10000000);
    for (int i = kMaxFastPrecision - 1; i >= kMaxFastPrecision - 7; --i) {
      all_digits[i] = static_cast<char>('0' + low % 10);
      low /= 10;
    }
    for (int i = kMaxFastPrecision - 8; i >= 0; --i) {
      all_digits[i] = static_cast<char>('0' + high % 10);
      high /= 10;
    }
  }
  const char* digits = all_digits + (kMaxFastPrecision - precision);
  int significant = precision;  // without trailing zeros
  while (significant > 1 && digits[significant - 1] == '0') --significant;

  // Runs of digits are copied as fixed blocks of kCopy bytes (no loop, no length-dependent
  // branch), then the pointer moves on by the run's length: what lies beyond is overwritten next
  // or left past the end, within the kGeneralNumberMaxChars the caller provides.
  char* p = out;
  if (value < 0.0) *p++ = '-';
  if (x >= -4 && x < precision) {
    // Fixed: precision - 1 - x decimals, trailing zeros and a bare point removed.
    if (x >= 0) {
      std::memcpy(p, digits, kCopy);
      p += x + 1;
      if (significant > x + 1) {
        *p++ = '.';
        std::memcpy(p, digits + x + 1, kCopy);
        p += significant - x - 1;
      }
    } else {
      std::memcpy(p, "0.000000", 8);
      p += 1 - x;  // "0." and -x - 1 zeros
      std::memcpy(p, digits, kCopy);
      p += significant;
    }
  } else {
    // Exponential: d.ddd e+XX, at least two exponent digits.
    *p++ = digits[0];
    if (significant > 1) {
      *p++ = '.';
      std::memcpy(p, digits + 1, kCopy);
      p += significant - 1;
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
  return p;
}

char* WriteGeneralNumber(char* out, double value, int precision) {
  if (char* end = WriteGeneralNumberFast(out, value, precision)) return end;
  return std::to_chars(out, out + kGeneralNumberMaxChars, value, std::chars_format::general,
                       precision)
      .ptr;
}

bool AppendGeneralNumberFast(std::string& out, double value, int precision) {
  char text[kGeneralNumberMaxChars];
  char* end = WriteGeneralNumberFast(text, value, precision);
  if (!end) return false;
  out.append(text, static_cast<std::size_t>(end - text));
  return true;
}

void AppendGeneralNumber(std::string& out, double value, int precision) {
  char text[kGeneralNumberMaxChars];
  out.append(text, WriteGeneralNumber(text, value, precision));
}

}  // namespace sideswipe::core
