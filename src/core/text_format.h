// printf-style formatting into a std::string, for reports, tables and messages. A floating
// conversion that rounds to zero prints without a minus sign ("0.00", not "-0.00"): a value that
// small has no sign a reader can use, and a report must not show one.
#pragma once

#include <string>

namespace sideswipe::core {

/// `format` filled with the arguments as std::snprintf would, of any length, except that a
/// floating conversion (f, F, e, E, g, G, a, A) of a finite value whose printed digits are all
/// zero prints as the same conversion of +0 (so "%.2f" of -0.001 is "0.00", "%+.1f" of -0.0 is
/// "+0.0"). The %n conversion is not supported.
std::string Format(const char* format, ...) __attribute__((format(printf, 1, 2)));

/// `value` with `significant` significant figures (1-17) in fixed notation (no exponent), no
/// negative zero: 0.0016 -> "0.0016", 1.449 -> "1.45", 254.3 -> "254" for 3. Non-finite values
/// print as printf prints them.
std::string FormatSignificant(double value, int significant);

/// The decimals that give `magnitude` `significant` significant figures in fixed notation,
/// clamped to 0-9 (0 for a zero or non-finite magnitude).
int DecimalsForSignificant(double magnitude, int significant);

/// Decimals for a value measured with uncertainty `spread` (an sd or half range, > 0): the spread
/// rounded to one significant figure, or two when its first digit is 1 or 2 (0.03 -> 2,
/// 0.254 -> 2, 2.54 -> 1, 0.15 -> 2); the value is then shown to the same decimal place.
int DecimalsForSpread(double spread);

}  // namespace sideswipe::core
