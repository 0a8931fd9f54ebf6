// Unit tables per quantity kind and conversion to and from SI (see units.h).
#include "core/units.h"

#include <array>
#include <stdexcept>

namespace sideswipe::core::units {
namespace {

constexpr std::array kLengthUnits{Unit{"m", 1.0}, Unit{"cm", 0.01}, Unit{"mm", 0.001},
                                  Unit{"in", kInch_m}, Unit{"ft", kFoot_m}};
constexpr std::array kSpeedUnits{Unit{"mps", 1.0}, Unit{"kph", kKph_mps}, Unit{"mph", kMph_mps},
                                 Unit{"in_per_s", kInch_m}};
constexpr std::array kStiffnessUnits{Unit{"N_per_m", 1.0}, Unit{"kN_per_m", 1000.0},
                                     Unit{"lbf_per_in", kLbfPerIn_N_per_m}};
constexpr std::array kQuadraticUnits{Unit{"N_per_m2", 1.0},
                                     Unit{"lbf_per_in2", kLbfPerIn2_N_per_m2}};
constexpr std::array kDampingUnits{Unit{"N_s_per_m", 1.0},
                                   Unit{"lbf_s_per_in", kLbfSPerIn_N_s_per_m}};
constexpr std::array kMassUnits{Unit{"kg", 1.0}, Unit{"lb", kPound_kg}};
constexpr std::array kInertiaUnits{Unit{"kgm2", 1.0}};
constexpr std::array kAngleUnits{Unit{"rad", 1.0}, Unit{"deg", kDeg_rad}};
constexpr std::array kTimeUnits{Unit{"s", 1.0}, Unit{"ms", 0.001}};
constexpr std::array kForceUnits{Unit{"N", 1.0}, Unit{"kN", 1000.0}, Unit{"lbf", kPoundForce_N}};
constexpr std::array kAccelerationUnits{Unit{"mps2", 1.0}, Unit{"g", kG_mps2}};
constexpr std::array kDimensionlessUnits{Unit{"", 1.0}};
constexpr std::array kFrequencyUnits{Unit{"hz", 1.0}};

}  // namespace

std::span<const Unit> UnitsOf(QuantityKind kind) {
  switch (kind) {
    case QuantityKind::kLength:
      return kLengthUnits;
    case QuantityKind::kSpeed:
      return kSpeedUnits;
    case QuantityKind::kStiffness:
      return kStiffnessUnits;
    case QuantityKind::kQuadraticStiffness:
      return kQuadraticUnits;
    case QuantityKind::kDamping:
      return kDampingUnits;
    case QuantityKind::kMass:
      return kMassUnits;
    case QuantityKind::kInertia:
      return kInertiaUnits;
    case QuantityKind::kAngle:
      return kAngleUnits;
    case QuantityKind::kTime:
      return kTimeUnits;
    case QuantityKind::kForce:
      return kForceUnits;
    case QuantityKind::kAcceleration:
      return kAccelerationUnits;
    case QuantityKind::kDimensionless:
      return kDimensionlessUnits;
    case QuantityKind::kFrequency:
      return kFrequencyUnits;
  }
  throw std::invalid_argument("unknown quantity kind");
}

std::string_view SiSuffix(QuantityKind kind) { return UnitsOf(kind).front().suffix; }

std::string_view KindName(QuantityKind kind) {
  switch (kind) {
    case QuantityKind::kLength:
      return "length";
    case QuantityKind::kSpeed:
      return "speed";
    case QuantityKind::kStiffness:
      return "stiffness";
    case QuantityKind::kQuadraticStiffness:
      return "quadratic stiffness";
    case QuantityKind::kDamping:
      return "damping";
    case QuantityKind::kMass:
      return "mass";
    case QuantityKind::kInertia:
      return "inertia";
    case QuantityKind::kAngle:
      return "angle";
    case QuantityKind::kTime:
      return "time";
    case QuantityKind::kForce:
      return "force";
    case QuantityKind::kAcceleration:
      return "acceleration";
    case QuantityKind::kDimensionless:
      return "number";
    case QuantityKind::kFrequency:
      return "frequency";
  }
  return "quantity";
}

std::optional<double> ToSiFactor(QuantityKind kind, std::string_view suffix) {
  for (const Unit& unit : UnitsOf(kind)) {
    if (unit.suffix == suffix) return unit.to_si;
  }
  return std::nullopt;
}

double ToSi(double value, QuantityKind kind, std::string_view suffix) {
  const std::optional<double> factor = ToSiFactor(kind, suffix);
  if (!factor) {
    throw std::invalid_argument("unknown " + std::string(KindName(kind)) + " unit '" +
                                std::string(suffix) + "' (units: " + UnitList(kind) + ")");
  }
  return value * *factor;
}

double FromSi(double value_si, QuantityKind kind, std::string_view suffix) {
  return value_si / ToSi(1.0, kind, suffix);
}

std::string UnitList(QuantityKind kind) {
  std::string list;
  for (const Unit& unit : UnitsOf(kind)) {
    if (!list.empty()) list += ", ";
    list += unit.suffix;
  }
  return list;
}

}  // namespace sideswipe::core::units
