// Units and conversions. SI is used everywhere inside the rig; non-SI input carries its unit in the
// key name (`stiffness_lbf_per_in`) and is converted here, once, by the loader. Each quantity kind
// has a table of the unit suffixes it accepts and their factor to SI (value_SI = value * factor).
// Exact definitions: inch 0.0254 m, pound 0.45359237 kg, standard gravity 9.80665 m/s^2 (so
// lbf = 4.4482216152605 N), mph 0.44704 m/s.
#pragma once

#include <numbers>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace sideswipe::core::units {

/// Standard gravity [m/s^2]; 1 g.
inline constexpr double kG_mps2 = 9.80665;
/// One inch [m].
inline constexpr double kInch_m = 0.0254;
/// One foot [m].
inline constexpr double kFoot_m = 0.3048;
/// One avoirdupois pound of mass [kg].
inline constexpr double kPound_kg = 0.45359237;
/// One pound-force [N].
inline constexpr double kPoundForce_N = kPound_kg * kG_mps2;
/// One mile per hour [m/s].
inline constexpr double kMph_mps = 0.44704;
/// One kilometre per hour [m/s].
inline constexpr double kKph_mps = 1.0 / 3.6;
/// One degree [rad].
inline constexpr double kDeg_rad = std::numbers::pi / 180.0;
/// One lbf/in [N/m].
inline constexpr double kLbfPerIn_N_per_m = kPoundForce_N / kInch_m;
/// One lbf/in^2 [N/m^2].
inline constexpr double kLbfPerIn2_N_per_m2 = kPoundForce_N / (kInch_m * kInch_m);
/// One lbf s/in [N s/m].
inline constexpr double kLbfSPerIn_N_s_per_m = kPoundForce_N / kInch_m;

/// The kinds of physical quantity that data files use; each has its own unit table.
enum class QuantityKind {
  kLength,
  kSpeed,
  kStiffness,
  kQuadraticStiffness,
  kDamping,
  kMass,
  kInertia,
  kAngle,
  kTime,
  kForce,
  kAcceleration,
  kDimensionless,
  kFrequency,
};

/// One accepted unit: the key suffix that names it and its factor to SI.
struct Unit {
  std::string_view suffix;  ///< Key suffix, e.g. "lbf_per_in" (empty for dimensionless).
  double to_si;             ///< value_SI = value * to_si.
};

/// Units accepted for `kind`; the first is the SI unit.
std::span<const Unit> UnitsOf(QuantityKind kind);

/// The SI unit suffix of `kind` ("m", "N_per_m", ...; "" for dimensionless).
std::string_view SiSuffix(QuantityKind kind);

/// Human-readable name of `kind` ("length", "stiffness", ...).
std::string_view KindName(QuantityKind kind);

/// Factor to SI of unit `suffix` of `kind`, or nullopt when `kind` has no such unit.
std::optional<double> ToSiFactor(QuantityKind kind, std::string_view suffix);

/// `value` in unit `suffix` converted to SI; throws std::invalid_argument for an unknown unit.
double ToSi(double value, QuantityKind kind, std::string_view suffix);

/// `value_si` converted from SI to unit `suffix`; throws std::invalid_argument for an unknown unit.
double FromSi(double value_si, QuantityKind kind, std::string_view suffix);

/// Comma-separated list of the unit suffixes of `kind`, e.g. "N_per_m, kN_per_m, lbf_per_in".
std::string UnitList(QuantityKind kind);

}  // namespace sideswipe::core::units
