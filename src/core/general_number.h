// A double as printf's "%.<P>g" prints it, fast: the writer of the time history's 300,000 cells.
//
// Method: with k = floor(log10 |v|), the P significant digits are N = round(|v| * 10^(P-1-k)),
// an integer below 10^P < 2^53. The scale is one or two multiplications (or one division) by
// exactly representable powers of ten, so the computed product is within a few units in the last
// place of the exact one; when that product lies farther than a safe margin (1e-15 relative, about
// nine units in the last place) from a rounding boundary (a half-integer, or the ends 10^(P-1) and
// 10^P of the digit range), N and k are those of the exact value and the characters follow
// printf's %g rules (C17 7.21.6.1: fixed when -4 <= X < P, else exponential with at least two
// exponent digits; trailing zeros and a bare point removed). Every other value (within the margin,
// zero, not finite, |v| outside about 1e-30..1e30, P outside 1..13) goes to std::to_chars, which
// the standard defines to give printf's characters. The result is the same characters either way.
#pragma once

#include <string>

namespace sideswipe::core {

/// Most characters a "%.<precision>g" of precision 1 to 17 can take ("-1.2345678901234567e-308").
inline constexpr int kGeneralNumberMaxChars = 32;

/// Writes `value` as printf "%.<precision>g" prints it (precision 1 to 17) at `out`, which has
/// room for kGeneralNumberMaxChars characters (all of which it may use as scratch); returns the
/// end of the characters (no terminator).
char* WriteGeneralNumber(char* out, double value, int precision);
/// The same, appended to `out`.
void AppendGeneralNumber(std::string& out, double value, int precision);

/// The fast path alone: writes and returns the end when it decides the characters, else nullptr
/// (then std::to_chars must print the value).
char* WriteGeneralNumberFast(char* out, double value, int precision);
/// The fast path alone, appending: true when it decided the characters. For tests.
bool AppendGeneralNumberFast(std::string& out, double value, int precision);

}  // namespace sideswipe::core
