// The key schema of scene and vehicle files: one table row per key (section, base name, quantity
// kind, value type, required, valid range in SI). The loader reads keys only through this table, so
// a new parameter is one new row here plus the line that copies it into the Scenario.
// A key is `<base>_<unit>` for dimensioned quantities (`stiffness_lbf_per_in`) and `<base>` for
// dimensionless ones, strings and integers; units come from units.h.
#pragma once

#include <limits>
#include <span>
#include <string>
#include <string_view>

#include "core/units.h"

namespace sideswipe::core {

/// The TOML value a key takes.
enum class ValueType { kNumber, kInteger, kString, kBool, kNumberArray };

/// Valid range of a number, checked in SI after the unit conversion (docs/input-bounds.md). Every
/// number key has finite bounds: a quantity kind's own, narrowed by the key where it needs it.
enum class Range {
  kClosed,     ///< [lo, hi]
  kOpen,       ///< (lo, hi)
  kLowerOpen,  ///< (lo, hi]: e.g. a positive quantity, lo = 0
  kUpperOpen,  ///< [lo, hi)
};

/// One key of the scene format.
struct KeySpec {
  /// "" for top-level keys, "vehicle" for vehicle files (also accepted in [bullet] and [target] as
  /// per-test overrides), otherwise the scene section ("impact", "contact", ...).
  std::string_view section;
  std::string_view base;  ///< Key name without the unit suffix.
  units::QuantityKind kind = units::QuantityKind::kDimensionless;
  ValueType type = ValueType::kNumber;
  /// Required (for a group: one key of the group is required). Conditional requirements (e.g. the
  /// stiffness of the linear law) are checked by the loader.
  bool required = false;
  Range range = Range::kClosed;
  /// Lower and upper bound [SI]. The defaults are no bounds, which no number key may keep
  /// (tests/core/input_bounds_test.cpp); strings and booleans ignore them.
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  /// Keys sharing a group are alternatives for one quantity (only one may be given; an override
  /// of one replaces the others). Empty: the group is the base name.
  std::string_view group = {};
  std::string_view choices = {};  ///< Allowed strings, "|"-separated (kString only).
  int array_size = 0;             ///< Required element count (kNumberArray; 0: any, >= 1).
  std::string_view doc = {};      ///< One-line meaning, for messages and the README.

  /// The group name (base when no group is set).
  std::string_view Group() const { return group.empty() ? base : group; }
};

/// Every key of the scene and vehicle formats.
std::span<const KeySpec> SceneSchema();

/// Sections a scene file may hold ("bullet", "target", "impact", ...).
std::span<const std::string_view> SceneSections();

/// Sections reserved for later features: accepted and ignored.
std::span<const std::string_view> ReservedSections();

/// The result of matching a key written in a file against the schema.
struct KeyMatch {
  const KeySpec* spec = nullptr;  ///< nullptr: no such key.
  std::string suffix;             ///< Unit suffix the key used ("" for dimensionless keys).
  bool unknown_unit = false;      ///< The base exists but `suffix` is not one of its units.
};

/// Matches `key` of scene section `section` ("" top level; "bullet"/"target" also accept every
/// "vehicle" key; "vehicle" for vehicle files).
KeyMatch MatchKey(std::string_view section, std::string_view key);

/// Whether `si` is finite and lies in the valid range of `spec` [SI].
bool InSpecRange(const KeySpec& spec, double si);

/// Whether `spec` takes numbers (kNumber, kInteger, kNumberArray).
bool IsNumeric(const KeySpec& spec);

/// Text for the "expected ..." part of a range error, in the unit the user wrote, e.g.
/// "a stiffness in [0.571015, 57101.5] lbf_per_in" or "an angle in (0, 180) deg".
std::string ExpectedRange(const KeySpec& spec, std::string_view suffix);

/// Comma-separated list of the keys a section accepts, with "_<unit>" for dimensioned ones.
std::string KeyList(std::string_view section);

}  // namespace sideswipe::core
