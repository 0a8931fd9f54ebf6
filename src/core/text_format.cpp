// printf-style formatting (see text_format.h). Each conversion of the format is formatted on its
// own with std::snprintf (its arguments taken with va_arg by the conversion's type), so that a
// floating conversion can be checked for a negative zero and formatted again from +0.
#include "core/text_format.h"

#include <cmath>
#include <cstdarg>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <type_traits>

namespace sideswipe::core {
namespace {

/// Relative slack when reading a leading digit off a binary quotient [-].
constexpr double kDigitSlack = 1e-12;

/// Appends one conversion `spec` ("%-8.3f", "%*d", ...) of `value`, with the `stars` ints that
/// its '*' width and precision take first.
template <typename T>
void AppendConversion(std::string& out, const std::string& spec, const int (&stars)[2],
                      int star_count, T value) {
  auto write = [&](char* buffer, std::size_t size) {
    switch (star_count) {
      case 0:
        return std::snprintf(buffer, size, spec.c_str(), value);
      case 1:
        return std::snprintf(buffer, size, spec.c_str(), stars[0], value);
      default:
        return std::snprintf(buffer, size, spec.c_str(), stars[0], stars[1], value);
    }
  };
  const int size = write(nullptr, 0);
  if (size <= 0) return;
  const std::size_t at = out.size();
  out.resize(at + static_cast<std::size_t>(size));
  write(out.data() + at, static_cast<std::size_t>(size) + 1);
}

/// True when `text` (a floating conversion's output) is a zero with a minus sign: a '-' and no
/// digit 1-9 before any exponent ("-0.00", "  -0", "-0.000e+00", "-0x0p+0").
bool IsNegativeZero(const std::string& text, std::size_t from) {
  const std::size_t minus = text.find('-', from);
  if (minus == std::string::npos) return false;
  for (std::size_t i = minus + 1; i < text.size(); ++i) {
    const char c = text[i];
    if (c == 'e' || c == 'E' || c == 'p' || c == 'P') break;
    if (c >= '1' && c <= '9') return false;
  }
  return true;
}

template <typename T>
void AppendFloating(std::string& out, const std::string& spec, const int (&stars)[2],
                    int star_count, T value) {
  const std::size_t at = out.size();
  AppendConversion(out, spec, stars, star_count, value);
  if (std::isfinite(value) && std::signbit(value) && IsNegativeZero(out, at)) {
    out.resize(at);
    AppendConversion(out, spec, stars, star_count, T(0));
  }
}

}  // namespace

std::string Format(const char* format, ...) {
  va_list args;
  va_start(args, format);
  std::string out;
  const char* p = format;
  while (*p != '\0') {
    const char* percent = std::strchr(p, '%');
    if (percent == nullptr) {
      out.append(p);
      break;
    }
    out.append(p, static_cast<std::size_t>(percent - p));
    if (percent[1] == '%') {
      out += '%';
      p = percent + 2;
      continue;
    }
    // The conversion: flags, width, precision, length, then the conversion character.
    const char* q = percent + 1;
    int stars[2] = {0, 0};
    int star_count = 0;
    while (*q != '\0' && std::strchr("-+ #0", *q) != nullptr) ++q;
    for (int part = 0; part < 2; ++part) {  // the width, then the precision after a '.'
      if (part == 1) {
        if (*q != '.') break;
        ++q;
      }
      if (*q == '*') {
        stars[star_count++] = va_arg(args, int);
        ++q;
      } else {
        while (*q >= '0' && *q <= '9') ++q;
      }
    }
    std::string length;
    while (*q != '\0' && std::strchr("hljztL", *q) != nullptr) length += *q++;
    const char conversion = *q;
    if (conversion == '\0') {  // a format ending in a lone '%': printed as it stands
      out.append(percent);
      break;
    }
    const std::string spec(percent, static_cast<std::size_t>(q + 1 - percent));
    p = q + 1;
    switch (conversion) {
      case 'd':
      case 'i':
        if (length == "hh" || length == "h" || length.empty()) {
          AppendConversion(out, spec, stars, star_count, va_arg(args, int));
        } else if (length == "l") {
          AppendConversion(out, spec, stars, star_count, va_arg(args, long));
        } else if (length == "ll") {
          AppendConversion(out, spec, stars, star_count, va_arg(args, long long));
        } else if (length == "j") {
          AppendConversion(out, spec, stars, star_count, va_arg(args, std::intmax_t));
        } else if (length == "z") {
          AppendConversion(out, spec, stars, star_count,
                           va_arg(args, std::make_signed_t<std::size_t>));
        } else {
          AppendConversion(out, spec, stars, star_count, va_arg(args, std::ptrdiff_t));
        }
        break;
      case 'o':
      case 'u':
      case 'x':
      case 'X':
        if (length == "hh" || length == "h" || length.empty()) {
          AppendConversion(out, spec, stars, star_count, va_arg(args, unsigned));
        } else if (length == "l") {
          AppendConversion(out, spec, stars, star_count, va_arg(args, unsigned long));
        } else if (length == "ll") {
          AppendConversion(out, spec, stars, star_count, va_arg(args, unsigned long long));
        } else if (length == "j") {
          AppendConversion(out, spec, stars, star_count, va_arg(args, std::uintmax_t));
        } else if (length == "z") {
          AppendConversion(out, spec, stars, star_count, va_arg(args, std::size_t));
        } else {
          AppendConversion(out, spec, stars, star_count,
                           va_arg(args, std::make_unsigned_t<std::ptrdiff_t>));
        }
        break;
      case 'f':
      case 'F':
      case 'e':
      case 'E':
      case 'g':
      case 'G':
      case 'a':
      case 'A':
        if (length == "L") {
          AppendFloating(out, spec, stars, star_count, va_arg(args, long double));
        } else {
          AppendFloating(out, spec, stars, star_count, va_arg(args, double));
        }
        break;
      case 'c':
        AppendConversion(out, spec, stars, star_count, va_arg(args, int));
        break;
      case 's':
        AppendConversion(out, spec, stars, star_count, va_arg(args, const char*));
        break;
      case 'p':
        AppendConversion(out, spec, stars, star_count, va_arg(args, void*));
        break;
      default:  // %n and unknown conversions print as written and take no argument
        out += spec;
    }
  }
  va_end(args);
  return out;
}

int DecimalsForSignificant(double magnitude, int significant) {
  magnitude = std::abs(magnitude);
  if (!(magnitude > 0.0) || !std::isfinite(magnitude)) return 0;
  // The exponent of the leading digit as the rounded value prints it (9.96 at 2 figures is 10).
  int exponent = static_cast<int>(std::floor(std::log10(magnitude)));
  const double unit = std::pow(10.0, exponent - significant + 1);
  if (std::round(magnitude / unit) * unit >= std::pow(10.0, exponent + 1)) ++exponent;
  const int decimals = significant - 1 - exponent;
  return decimals < 0 ? 0 : decimals > 9 ? 9 : decimals;
}

std::string FormatSignificant(double value, int significant) {
  significant = significant < 1 ? 1 : significant > 17 ? 17 : significant;
  return Format("%.*f", DecimalsForSignificant(value, significant), value);
}

int DecimalsForSpread(double spread) {
  const double magnitude = std::abs(spread);
  if (!(magnitude > 0.0) || !std::isfinite(magnitude)) return 0;
  // The first digit as written (0.3 is 3, not the 2.999... of its binary quotient).
  double first_digit = std::floor(magnitude / std::pow(10.0, std::floor(std::log10(magnitude))) *
                                  (1.0 + kDigitSlack));
  if (first_digit >= 10.0) first_digit = std::floor(first_digit / 10.0);  // log10 just below
  return DecimalsForSignificant(magnitude, first_digit < 3.0 ? 2 : 1);
}

}  // namespace sideswipe::core
