// The rules `sideswipe vehicle new` estimates a vehicle's unknown values by (docs/case.md
// "Estimated vehicle values"): named constants with the rule they enter and their source, read from
// data/vehicles/estimation_rules.toml, one table per constant:
//   [yaw_dynamic_index]
//   value = 1.0
//   rule = "I_yaw = index * m * a * b"
//   source = "..."
#pragma once

#include <map>
#include <string>
#include <string_view>

namespace sideswipe::core {

struct EstimationRule {
  double value = 0.0;
  std::string rule;    ///< The formula the constant enters.
  std::string source;  ///< Where the constant comes from.
};

/// The rules of one file.
struct EstimationRules {
  std::string file;
  std::map<std::string, EstimationRule, std::less<>> rules;
  /// Rule `name`; throws InputError naming the file and the key when it is missing.
  const EstimationRule& At(std::string_view name) const;
};

/// Reads `path`. Throws InputError naming the file, the key, the value and what was expected
/// for a missing file, a table without a numeric `value` in (0, 10], or a missing rule/source.
EstimationRules LoadEstimationRules(const std::string& path);

}  // namespace sideswipe::core
