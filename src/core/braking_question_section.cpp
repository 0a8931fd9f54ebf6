// The [braking_question] section (see braking_question_section.h). Each hypothesis's driver keys
// go through the driver section's own reader (driver_section.h) as overrides, so they are checked
// exactly as a [target.driver] section is.
#include "core/braking_question_section.h"

#include <toml++/toml.h>

#include <set>
#include <sstream>

#include "core/driver_section.h"
#include "core/errors.h"
#include "core/toml_file.h"

namespace sideswipe::core {
namespace {

constexpr std::string_view kSection = "braking_question";
constexpr std::string_view kOverridePrefix = "--set: ";

std::string TomlText(const toml::node& node) {
  std::ostringstream out;
  node.visit([&out](const auto& value) { out << value; });
  return out.str();
}

}  // namespace

BrakingQuestion LoadBrakingQuestion(const std::string& scene_path, double tire_mu) {
  const toml::table root = ParseTomlFile(scene_path);
  BrakingQuestion q;
  const toml::node_view<const toml::node> section = root[kSection];
  if (!section) return q;
  const std::string at = scene_path + ": " + std::string(kSection);
  const toml::table* table = section.as_table();
  if (table == nullptr) throw InputError(at, TomlText(*section.node()), "a table");
  q.origin = scene_path;
  for (const auto& [key, node] : *table) {
    if (key.str() != "vehicle" && key.str() != "hypotheses") {
      throw InputError(at + "." + std::string(key.str()), "an unknown key",
                       "vehicle or hypotheses");
    }
  }
  if (const auto vehicle = (*table)["vehicle"]) {
    const auto* text = vehicle.as_string();
    if (text == nullptr || (text->get() != "target" && text->get() != "bullet")) {
      throw InputError(at + ".vehicle", TomlText(*vehicle.node()), "\"target\" or \"bullet\"");
    }
    q.vehicle = text->get();
  }
  if (root[q.vehicle]["driver"]) {
    throw InputError(at,
                     "a question about the " + q.vehicle + "'s braking beside its [" + q.vehicle +
                         ".driver] section",
                     "one of the two: the driver section fixes the braking, the question leaves "
                     "it open");
  }
  const toml::array* list = (*table)["hypotheses"].as_array();
  if (list == nullptr || list->size() < 2) {
    throw InputError(at + ".hypotheses",
                     list == nullptr ? "nothing" : std::to_string(list->size()) + " hypotheses",
                     "an array of at least two tables, each a label and the driver keys of that "
                     "hypothesis, e.g. [{ label = \"rolling free\" }, { label = \"locked\", "
                     "brakes_locked = true }]");
  }
  std::set<std::string> labels;
  for (std::size_t i = 0; i < list->size(); ++i) {
    const std::string where = at + ".hypotheses[" + std::to_string(i) + "]";
    const toml::table* h = list->get(i)->as_table();
    if (h == nullptr) throw InputError(where, TomlText(*list->get(i)), "a table");
    const auto* label = (*h)["label"].as_string();
    if (label == nullptr || label->get().empty() || !labels.insert(label->get()).second) {
      throw InputError(where + ".label", label == nullptr ? "nothing" : "\"" + label->get() + "\"",
                       "a label that names the hypothesis, different from the others'");
    }
    BrakingHypothesis hypothesis;
    hypothesis.label = label->get();
    std::vector<std::string> overrides;
    for (const auto& [key, node] : *h) {
      if (key.str() == "label") continue;
      const std::string text = std::string(key.str()) + " = " + TomlText(node);
      hypothesis.written += (hypothesis.written.empty() ? "" : ", ") + text;
      overrides.push_back(q.vehicle + ".driver." + std::string(key.str()) + "=" + TomlText(node));
    }
    try {
      hypothesis.driver = LoadDriverInputs(scene_path, q.vehicle, overrides, tire_mu);
    } catch (const InputError& e) {
      std::string message = e.what();
      if (message.starts_with(kOverridePrefix)) message.erase(0, kOverridePrefix.size());
      throw InputError(where + " (\"" + hypothesis.label + "\"): " + message);
    }
    hypothesis.driver.source = where;
    q.hypotheses.push_back(std::move(hypothesis));
  }
  return q;
}

}  // namespace sideswipe::core
