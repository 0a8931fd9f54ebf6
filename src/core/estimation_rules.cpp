// Estimation rules of `vehicle new` (see estimation_rules.h). One of the few files that include
// toml++ (docs/architecture.md).
#include "core/estimation_rules.h"

#include <toml++/toml.h>

#include "core/errors.h"

namespace sideswipe::core {

const EstimationRule& EstimationRules::At(std::string_view name) const {
  const auto it = rules.find(name);
  if (it == rules.end()) {
    throw InputError(file + ": " + std::string(name), "nothing",
                     "a table [" + std::string(name) + "] with value, rule and source");
  }
  return it->second;
}

EstimationRules LoadEstimationRules(const std::string& path) {
  toml::table root;
  try {
    root = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    throw InputError(path + ": " + std::string(e.description()) +
                     " (an estimation rules file such as data/vehicles/estimation_rules.toml)");
  }
  EstimationRules out;
  out.file = path;
  for (const auto& [key, node] : root) {
    const std::string name(key.str());
    const toml::table* t = node.as_table();
    if (t == nullptr) {
      throw InputError(path + ": " + name, "a plain value", "a table with value, rule and source");
    }
    EstimationRule r;
    const std::optional<double> value = (*t)["value"].value<double>();
    if (!value || !(*value > 0.0) || *value > 10.0) {
      throw InputError(path + ": " + name + ".value", value ? std::to_string(*value) : "nothing",
                       "a number in (0, 10]");
    }
    r.value = *value;
    r.rule = (*t)["rule"].value_or(std::string());
    r.source = (*t)["source"].value_or(std::string());
    if (r.rule.empty() || r.source.empty()) {
      throw InputError(path + ": " + name, r.rule.empty() ? "no rule" : "no source",
                       "both `rule` and `source` strings");
    }
    out.rules.emplace(name, std::move(r));
  }
  return out;
}

}  // namespace sideswipe::core
