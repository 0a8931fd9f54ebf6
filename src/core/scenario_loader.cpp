// Scene and vehicle TOML loading with validation (see scenario_loader.h, scene_schema.h).
// Steps: parse the scene into sections of entries (each entry remembers the file it came from),
// apply the --set overrides, merge each vehicle file under its [bullet]/[target] section (scene
// keys replace the vehicle file's value of the same quantity), then check every entry against the
// schema, convert it to SI and copy it into the Scenario. Cross-key checks come last.
#include "core/scenario_loader.h"

#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>

#include "core/driver_section.h"
#include "core/errors.h"
#include "core/evidence_section.h"
#include "core/quoted_string.h"
#include "core/scene_id.h"
#include "core/scene_schema.h"
#include "core/suspension_section.h"
#include "core/toml_file.h"
#include "core/uncertainty_section.h"
#include "core/units.h"

namespace sideswipe::core {
namespace {

namespace fs = std::filesystem;

/// A TOML value, reduced to what the schema can ask for.
struct Value {
  enum class Type { kInteger, kFloat, kString, kBool, kArray, kTable, kOther };
  Type type = Type::kOther;
  double number = 0.0;          ///< kInteger, kFloat.
  std::int64_t integer = 0;     ///< kInteger.
  std::string text;             ///< kString.
  bool boolean = false;         ///< kBool.
  std::vector<double> numbers;  ///< kArray of numbers.
  bool all_numbers = true;      ///< kArray: every element is a number.
  std::string repr;             ///< As written, for messages.
};

/// One key of a section and where it came from.
struct Entry {
  std::string key;  ///< As written, e.g. "stiffness_lbf_per_in".
  Value value;
  std::string origin;   ///< File path, or "--set".
  std::string display;  ///< Key as shown in messages, e.g. "contact.stiffness_lbf_per_in".
  std::string Where() const { return origin + ": " + display; }
};

struct Section {
  std::string name;
  std::vector<Entry> entries;
};

using Sections = std::map<std::string, Section, std::less<>>;

std::string FormatNumber(double value) {
  std::ostringstream out;
  out.precision(10);
  out << value;
  return out.str();
}

std::string TypeName(Value::Type type) {
  switch (type) {
    case Value::Type::kInteger:
      return "integer";
    case Value::Type::kFloat:
      return "float";
    case Value::Type::kString:
      return "string";
    case Value::Type::kBool:
      return "boolean";
    case Value::Type::kArray:
      return "array";
    case Value::Type::kTable:
      return "table";
    case Value::Type::kOther:
      return "date/time";
  }
  return "value";
}

Value ToValue(const toml::node& node) {
  Value value;
  if (const auto* i = node.as_integer()) {
    value.type = Value::Type::kInteger;
    value.integer = i->get();
    value.number = static_cast<double>(value.integer);
    value.repr = std::to_string(value.integer);
  } else if (const auto* f = node.as_floating_point()) {
    value.type = Value::Type::kFloat;
    value.number = f->get();
    value.repr = FormatNumber(value.number);
  } else if (const auto* s = node.as_string()) {
    value.type = Value::Type::kString;
    value.text = s->get();
    value.repr = QuotedString(value.text);
  } else if (const auto* b = node.as_boolean()) {
    value.type = Value::Type::kBool;
    value.boolean = b->get();
    value.repr = value.boolean ? "true" : "false";
  } else if (const auto* a = node.as_array()) {
    value.type = Value::Type::kArray;
    value.repr = "[";
    for (const toml::node& element : *a) {
      const Value item = ToValue(element);
      if (value.repr.size() > 1) value.repr += ", ";
      value.repr += item.repr;
      if (item.type == Value::Type::kInteger || item.type == Value::Type::kFloat) {
        value.numbers.push_back(item.number);
      } else {
        value.all_numbers = false;
      }
    }
    value.repr += "]";
  } else if (node.is_table()) {
    value.type = Value::Type::kTable;
    value.repr = "a table";
  } else {
    value.repr = "a date/time";
  }
  return value;
}

bool IsIn(std::string_view name, std::span<const std::string_view> names) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

std::string SectionList() {
  std::string list;
  for (std::string_view name : SceneSections())
    list += (list.empty() ? "" : ", ") + std::string(name);
  return list;
}

/// The scene file as sections; section "" holds the top-level keys.
Sections ReadScene(const std::string& path) {
  const toml::table root = ParseTomlFile(path);
  Sections sections;
  sections[""].name = "";
  for (std::string_view name : SceneSections()) sections[std::string(name)].name = name;
  for (const auto& [key_node, node] : root) {
    const std::string key(key_node.str());
    if (const toml::table* table = node.as_table()) {
      if (IsIn(key, ReservedSections()) || key == "uncertainty") continue;  // uncertainty_section
      if (key == "evidence") continue;                                      // evidence_section
      if (key == "braking_question") continue;  // braking_question_section
      if (!IsIn(key, SceneSections())) {
        throw InputError(path + ": [" + key + "]", "an unknown section",
                         "one of " + SectionList() + ", uncertainty, evidence, braking_question");
      }
      for (const auto& [sub_key, sub_node] : *table) {
        const std::string sub(sub_key.str());
        if (sub == "driver" && (key == "bullet" || key == "target")) continue;  // driver_section
        sections[key].entries.push_back({sub, ToValue(sub_node), path, key + "." + sub});
      }
    } else if (node.is_array_of_tables() && IsIn(key, ReservedSections())) {
      continue;
    } else {
      sections[""].entries.push_back({key, ToValue(node), path, key});
    }
  }
  return sections;
}

/// Removes from `section` every entry of the same quantity group as `spec`.
void RemoveGroup(Section& section, const KeySpec& spec) {
  std::erase_if(section.entries, [&](const Entry& entry) {
    const KeyMatch match = MatchKey(section.name, entry.key);
    return match.spec != nullptr && match.spec->Group() == spec.Group();
  });
}

/// Parses the value of a --set override: a TOML value, or else a bare string.
Value ParseOverrideValue(const std::string& text) {
  try {
    const toml::table table = toml::parse("v = " + text);
    if (const toml::node* node = table.get("v")) return ToValue(*node);
  } catch (const toml::parse_error&) {
  }
  Value value;
  value.type = Value::Type::kString;
  value.text = text;
  value.repr = QuotedString(text);
  return value;
}

void ApplyOverride(Sections& sections, const std::string& override_text) {
  const std::size_t eq = override_text.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw InputError("--set " + override_text, "\"" + override_text + "\"",
                     "path=value, e.g. contact.stiffness_lbf_per_in=110");
  }
  const std::string path = override_text.substr(0, eq);
  const std::string text = override_text.substr(eq + 1);
  const std::size_t dot = path.find('.');
  const std::string section_name = dot == std::string::npos ? "" : path.substr(0, dot);
  const std::string key = dot == std::string::npos ? path : path.substr(dot + 1);
  if (IsIn(section_name, ReservedSections()) || IsDriverPath(path)) return;  // driver_section
  if (section_name == "uncertainty") {
    throw InputError("--set: " + path, "a range of [uncertainty]",
                     "a scene value; the studies' own flags replace [uncertainty] ranges");
  }
  auto it = sections.find(section_name);
  if (it == sections.end()) {
    throw InputError("--set: " + path, "unknown section \"" + section_name + "\"",
                     "a section of " + SectionList());
  }
  const KeyMatch match = MatchKey(section_name, key);
  if (section_name == "scene3d") RejectMovedScene3dKey(key, "--set: " + path);
  if (match.spec == nullptr) {
    throw InputError("--set: " + path, "an unknown key",
                     "a key of [" + section_name + "]: " + KeyList(section_name));
  }
  if (match.unknown_unit) {
    throw InputError("--set: " + path, "unit '" + match.suffix + "'",
                     "a " + std::string(units::KindName(match.spec->kind)) + " unit (" +
                         units::UnitList(match.spec->kind) + ")");
  }
  RemoveGroup(it->second, *match.spec);
  it->second.entries.push_back({key, ParseOverrideValue(text), "--set", path});
}

/// A value checked against its schema row and converted to SI.
struct Resolved {
  const KeySpec* spec = nullptr;
  std::string where;             ///< "file: key", for cross-key errors.
  std::string repr;              ///< As written.
  std::string suffix;            ///< Unit suffix written.
  double si = 0.0;               ///< kNumber [SI].
  std::vector<double> si_array;  ///< kNumberArray [SI].
  std::string text;              ///< kString.
  bool boolean = false;          ///< kBool.
  std::int64_t integer = 0;      ///< kInteger.
};

/// The checked values of one section, by base name.
class ResolvedSection {
 public:
  ResolvedSection(std::string name, std::string origin) : name_(name), origin_(origin) {}

  const Resolved* Find(std::string_view base) const {
    auto it = values_.find(base);
    return it == values_.end() ? nullptr : &it->second;
  }
  double Number(std::string_view base, double fallback) const {
    const Resolved* r = Find(base);
    return r ? r->si : fallback;
  }
  std::optional<double> Optional(std::string_view base) const {
    const Resolved* r = Find(base);
    return r ? std::optional<double>(r->si) : std::nullopt;
  }
  std::string Text(std::string_view base, const std::string& fallback) const {
    const Resolved* r = Find(base);
    return r ? r->text : fallback;
  }
  /// The value of a key that must be present; throws naming the origin file otherwise.
  const Resolved& Require(std::string_view base) const {
    if (const Resolved* r = Find(base)) return *r;
    for (const KeySpec& spec : SceneSchema()) {
      if (spec.base == base) throw Missing(spec);
    }
    throw InputError(origin_ + ": " + std::string(base) + ": missing");
  }
  InputError Missing(const KeySpec& spec) const {
    const std::string prefix = name_.empty() ? "" : name_ + ".";
    std::string key = prefix + std::string(spec.base);
    std::string expected = "a required " + std::string(units::KindName(spec.kind));
    if (spec.kind != units::QuantityKind::kDimensionless) {
      key += "_<unit>";
      expected += " key (units: " + units::UnitList(spec.kind) + ")";
    } else if (spec.type == ValueType::kString) {
      expected = "a required string";
    }
    return InputError(origin_ + ": " + key, "nothing", expected);
  }
  void Add(std::string base, Resolved value) { values_.emplace(std::move(base), std::move(value)); }
  const std::string& origin() const { return origin_; }

 private:
  std::string name_;    ///< Section name; "" for top level and vehicle files.
  std::string origin_;  ///< File named in "missing key" errors.
  std::map<std::string, Resolved, std::less<>> values_;
};

void CheckFinite(const Entry& entry, double value) {
  if (!std::isfinite(value)) {
    throw InputError(entry.Where(), entry.value.repr, "a finite number");
  }
}

std::string TypeExpectation(const KeySpec& spec, const std::string& suffix) {
  switch (spec.type) {
    case ValueType::kNumber:
      return suffix.empty()
                 ? "a number"
                 : "a number (" + std::string(units::KindName(spec.kind)) + " in " + suffix + ")";
    case ValueType::kInteger:
      return "an integer";
    case ValueType::kString:
      return spec.choices.empty() ? "a string" : "one of \"" + std::string(spec.choices) + "\"";
    case ValueType::kBool:
      return "true or false";
    case ValueType::kNumberArray:
      return spec.array_size > 0 ? "an array of " + std::to_string(spec.array_size) + " numbers"
                                 : "an array of numbers";
  }
  return "a value";
}

Resolved ResolveEntry(const Entry& entry, const KeySpec& spec, const std::string& suffix) {
  Resolved r;
  r.spec = &spec;
  r.where = entry.Where();
  r.repr = entry.value.repr;
  r.suffix = suffix;
  const Value& v = entry.value;
  const std::string type_error_value = v.repr + " (" + TypeName(v.type) + ")";
  auto type_error = [&]() {
    return InputError(entry.Where(), type_error_value, TypeExpectation(spec, suffix));
  };
  const double factor = units::ToSiFactor(spec.kind, suffix).value_or(1.0);
  switch (spec.type) {
    case ValueType::kNumber: {
      if (v.type != Value::Type::kInteger && v.type != Value::Type::kFloat) throw type_error();
      CheckFinite(entry, v.number);
      r.si = v.number * factor;
      if (!InSpecRange(spec, r.si)) {
        throw InputError(entry.Where(), v.repr, ExpectedRange(spec, suffix));
      }
      break;
    }
    case ValueType::kInteger: {
      if (v.type != Value::Type::kInteger) throw type_error();
      r.integer = v.integer;
      r.si = static_cast<double>(v.integer);
      if (!InSpecRange(spec, r.si)) {
        throw InputError(entry.Where(), v.repr, ExpectedRange(spec, suffix));
      }
      break;
    }
    case ValueType::kString: {
      if (v.type != Value::Type::kString) throw type_error();
      if (!spec.choices.empty()) {
        bool ok = false;
        std::string_view choices = spec.choices;
        while (!choices.empty()) {
          const std::size_t bar = choices.find('|');
          if (choices.substr(0, bar) == v.text) ok = true;
          choices = bar == std::string_view::npos ? std::string_view{} : choices.substr(bar + 1);
        }
        if (!ok) throw InputError(entry.Where(), v.repr, TypeExpectation(spec, suffix));
      }
      r.text = v.text;
      break;
    }
    case ValueType::kBool: {
      if (v.type != Value::Type::kBool) throw type_error();
      r.boolean = v.boolean;
      break;
    }
    case ValueType::kNumberArray: {
      if (v.type != Value::Type::kArray || !v.all_numbers ||
          (spec.array_size > 0 && static_cast<int>(v.numbers.size()) != spec.array_size)) {
        throw type_error();
      }
      for (double x : v.numbers) {
        CheckFinite(entry, x);
        if (!InSpecRange(spec, x * factor)) {
          throw InputError(entry.Where(), v.repr, "every element " + ExpectedRange(spec, suffix));
        }
        r.si_array.push_back(x * factor);
      }
      break;
    }
  }
  return r;
}

/// Checks every entry of `section` against the schema of `schema_section`; `origin` is the file
/// named when a required key is missing.
ResolvedSection ResolveSection(const Section& section, const std::string& schema_section,
                               const std::string& origin, const std::string& display_name) {
  ResolvedSection resolved(display_name, origin);
  std::map<std::string, const Entry*, std::less<>> by_group;
  for (const Entry& entry : section.entries) {
    const KeyMatch match = MatchKey(schema_section, entry.key);
    if (match.spec == nullptr) {
      const std::string where_section = schema_section.empty()        ? "the top level"
                                        : schema_section == "vehicle" ? "a vehicle file"
                                                                      : "[" + schema_section + "]";
      throw InputError(entry.Where(), "an unknown key",
                       "a key of " + where_section + ": " + KeyList(schema_section));
    }
    if (match.unknown_unit) {
      throw InputError(entry.Where(), "unit '" + match.suffix + "'",
                       "a " + std::string(units::KindName(match.spec->kind)) + " unit (" +
                           units::UnitList(match.spec->kind) + ")");
    }
    const std::string group(match.spec->Group());
    if (auto it = by_group.find(group); it != by_group.end()) {
      throw InputError(entry.Where(), entry.value.repr,
                       "one key for this quantity, but " + it->second->Where() +
                           " is also given (use one unit, or one of the alternatives)");
    }
    by_group[group] = &entry;
    resolved.Add(std::string(match.spec->base), ResolveEntry(entry, *match.spec, match.suffix));
  }
  for (const KeySpec& spec : SceneSchema()) {
    const bool own = spec.section == schema_section ||
                     (spec.section == "vehicle" && schema_section == "vehicle");
    if (own && spec.required && !by_group.contains(std::string(spec.Group()))) {
      throw resolved.Missing(spec);
    }
  }
  return resolved;
}

/// Vehicle entries of a vehicle file (origin: that file; keys shown without a section).
Section ReadVehicleFile(const std::string& path) {
  const toml::table root = ParseTomlFile(path);
  Section section;
  section.name = "vehicle";
  for (const auto& [key_node, node] : root) {
    const std::string key(key_node.str());
    section.entries.push_back({key, ToValue(node), path, key});
  }
  return section;
}

VehicleParams VehicleFrom(const ResolvedSection& v, const std::string& source_file) {
  VehicleParams p;
  p.name = v.Require("name").text;
  p.source_file = source_file;
  p.mass_kg = v.Require("mass").si;
  p.yaw_inertia_kgm2 = v.Require("yaw_inertia").si;
  p.length_m = v.Require("length").si;
  p.width_m = v.Require("width").si;
  p.height_m = v.Require("height").si;
  p.wheelbase_m = v.Require("wheelbase").si;
  p.front_overhang_m = v.Require("front_overhang").si;
  p.track_front_m = v.Require("track_front").si;
  p.track_rear_m = v.Require("track_rear").si;
  p.cg_height_m = v.Require("cg_height").si;
  p.roll_inertia_kgm2 = v.Require("roll_inertia").si;
  p.pitch_inertia_kgm2 = v.Require("pitch_inertia").si;
  p.body_height_m = v.Number("body_height", p.body_height_m);
  p.ground_clearance_m = v.Number("ground_clearance", p.ground_clearance_m);
  p.wheel_radius_m = v.Number("wheel_radius", p.wheel_radius_m);
  if (const Resolved* a = v.Find("cg_to_front_axle")) {
    p.cg_to_front_axle_m = a->si;
    if (!(a->si < p.wheelbase_m)) {
      throw InputError(a->where, a->repr,
                       "a CG-to-front-axle distance inside the wheelbase (0, " +
                           FormatNumber(p.wheelbase_m) + ") m");
    }
  } else {
    p.cg_to_front_axle_m = p.wheelbase_m * (1.0 - v.Require("front_weight_fraction").si);
  }
  const Resolved& wheelbase = v.Require("wheelbase");
  if (!(p.wheelbase_m < p.length_m)) {
    throw InputError(wheelbase.where, wheelbase.repr,
                     "a wheelbase shorter than the length " + FormatNumber(p.length_m) + " m");
  }
  if (p.RearOverhang_m() < 0.0) {
    const Resolved& overhang = v.Require("front_overhang");
    throw InputError(overhang.where, overhang.repr,
                     "a front overhang of at most length - wheelbase = " +
                         FormatNumber(p.length_m - p.wheelbase_m) +
                         " m (the rear overhang would be negative)");
  }
  return p;
}

/// Resolves [bullet] or [target]: loads its vehicle file, lays the scene's keys over it.
VehicleParams LoadVehicleOf(const Section& scene_section, const std::string& scene_path) {
  const ResolvedSection own =
      ResolveSection(scene_section, scene_section.name, scene_path, scene_section.name);
  const Resolved& file = own.Require("vehicle");
  const fs::path vehicle_path = (fs::path(scene_path).parent_path() / file.text).lexically_normal();
  std::error_code ec;
  if (!fs::is_regular_file(vehicle_path, ec)) {
    throw InputError(file.where, file.repr,
                     "an existing vehicle file (" + vehicle_path.string() + " not found)");
  }
  Section merged = ReadVehicleFile(vehicle_path.string());
  for (const Entry& entry : scene_section.entries) {
    const KeyMatch match = MatchKey("vehicle", entry.key);
    if (match.spec == nullptr || match.spec->section != "vehicle") continue;
    RemoveGroup(merged, *match.spec);
    merged.entries.push_back(entry);
  }
  const ResolvedSection v = ResolveSection(merged, "vehicle", vehicle_path.string(), "");
  return VehicleFrom(v, vehicle_path.string());
}

ForceLawSpec ForceLawFrom(const ResolvedSection& c, const std::string& path) {
  ForceLawSpec law;
  const std::string kind = c.Text("law", "linear");
  auto require = [&](std::string_view base) -> double {
    if (const Resolved* r = c.Find(base)) return r->si;
    for (const KeySpec& spec : SceneSchema()) {
      if (spec.section == "contact" && spec.base == base) {
        throw InputError(path + ": contact." + std::string(base) + "_<unit>", "nothing",
                         "a " + std::string(units::KindName(spec.kind)) + " for law \"" + kind +
                             "\" (units: " + units::UnitList(spec.kind) + ")");
      }
    }
    throw InputError(path + ": contact." + std::string(base) + ": missing");
  };
  if (kind == "linear") {
    law.kind = ForceLawSpec::Kind::kLinear;
    law.stiffness_N_per_m = require("stiffness");
  } else if (kind == "quadratic") {
    law.kind = ForceLawSpec::Kind::kQuadratic;
    law.stiffness_N_per_m = require("stiffness");
    law.quadratic_N_per_m2 = require("quadratic");
  } else if (kind == "spring_dashpot") {
    law.kind = ForceLawSpec::Kind::kSpringDashpot;
    law.stiffness_N_per_m = require("stiffness");
    law.damping_N_s_per_m = require("damping");
  } else {
    law.kind = ForceLawSpec::Kind::kTabulated;
    require("table_deflection");
    require("table_force");
    const Resolved& d = *c.Find("table_deflection");
    const Resolved& f = *c.Find("table_force");
    if (d.si_array.size() != f.si_array.size() || d.si_array.size() < 2) {
      throw InputError(
          f.where, f.repr,
          "as many forces as deflections (" + std::to_string(d.si_array.size()) + "), at least 2");
    }
    for (std::size_t i = 0; i < d.si_array.size(); ++i) {
      if (i > 0 && !(d.si_array[i] > d.si_array[i - 1])) {
        throw InputError(d.where, d.repr, "strictly increasing deflections");
      }
      law.table_m_N.emplace_back(d.si_array[i], f.si_array[i]);
    }
  }
  // Parameters of other laws are accepted (so --set can switch laws) but must still be valid.
  if (const Resolved* k = c.Find("stiffness")) law.stiffness_N_per_m = k->si;
  if (const Resolved* k2 = c.Find("quadratic")) law.quadratic_N_per_m2 = k2->si;
  if (const Resolved* damping = c.Find("damping")) law.damping_N_s_per_m = damping->si;
  return law;
}

/// Adds to the scene's [smac] entries those of the defaults file it names, for every quantity the
/// scene does not give itself (the file's keys are checked like the scene's).
void MergeSmacDefaults(Section& smac, const std::string& scene_path) {
  const auto named = std::find_if(smac.entries.begin(), smac.entries.end(),
                                  [](const Entry& e) { return e.key == "defaults"; });
  if (named == smac.entries.end() || named->value.type != Value::Type::kString) return;
  const fs::path file = (fs::path(scene_path).parent_path() / named->value.text).lexically_normal();
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) {
    throw InputError(named->Where(), named->value.repr,
                     "an existing file of [smac] defaults (" + file.string() + " not found)");
  }
  Sections defaults = ReadScene(file.string());
  std::set<std::string, std::less<>> given;
  for (const Entry& e : smac.entries) {
    const KeyMatch match = MatchKey("smac", e.key);
    if (match.spec != nullptr) given.insert(std::string(match.spec->Group()));
  }
  for (Entry& e : defaults.at("smac").entries) {
    const KeyMatch match = MatchKey("smac", e.key);
    if (match.spec != nullptr && match.spec->base == "defaults") {
      throw InputError(e.Where(), e.value.repr, "no defaults key inside a defaults file");
    }
    if (match.spec == nullptr || !given.contains(std::string(match.spec->Group()))) {
      smac.entries.push_back(std::move(e));
    }
  }
}

/// Driver inputs may act before first contact (negative times), but not before the run starts:
/// every time of the windows and tables at or after -solver.start_before_contact_s.
void RequireDriverTimesInRun(const Scenario& s) {
  const double first_s = -s.solver.start_before_contact_s;
  for (int v = 0; v < 2; ++v) {
    const DriverInputs& d = s.Driver(v);
    const std::pair<const char*, double> times[] = {
        {".start_s", d.start_s},
        {".end_s", d.end_s},
        {".brake_g_table", d.brake_table_s_mps2.empty() ? 0.0 : d.brake_table_s_mps2.front().first},
        {".drive_force_N_table", d.drive_table_s_N.empty() ? 0.0 : d.drive_table_s_N.front().first},
        {".steer_deg_table", d.steer_table_s_rad.empty() ? 0.0 : d.steer_table_s_rad.front().first},
    };
    for (const auto& [key, t_s] : times) {
      if (t_s >= first_s) continue;
      throw InputError(
          d.source + key, FormatNumber(t_s) + " s",
          "a time at or after the start of the run, -solver.start_before_contact_s = " +
              FormatNumber(first_s) +
              " s (negative times are before first contact; raise "
              "solver.start_before_contact_s for inputs earlier than that)");
    }
  }
}

/// The [solver] values over the defaults, with the cross-key checks of the recording; a case runs
/// to rest unless it says otherwise (docs/model.md "Run to rest").
SolverParams SolverFrom(const ResolvedSection& solver, const std::string& path, bool is_case) {
  SolverParams p;
  p.run_to_rest = is_case;
  p.end_time_s = solver.Number("end_time", p.end_time_s);
  p.rel_tolerance = solver.Number("rel_tolerance", p.rel_tolerance);
  p.abs_tolerance = solver.Number("abs_tolerance", p.abs_tolerance);
  p.max_step_s = solver.Number("max_step", p.max_step_s);
  p.output_hz = solver.Number("output", p.output_hz);
  p.filter_hz = solver.Number("filter", p.filter_hz);
  p.separation_hold_s = solver.Number("separation_hold", p.separation_hold_s);
  if (const Resolved* rest = solver.Find("run_to_rest")) p.run_to_rest = rest->boolean;
  p.rest_time_limit_s = solver.Number("rest_time_limit", p.rest_time_limit_s);
  p.start_before_contact_s =
      solver.Number("start_before_contact", is_case ? kCaseStartBeforeContact_s : 0.0);
  if (const Resolved* steps = solver.Find("max_steps")) {
    if (steps->integer > std::numeric_limits<int>::max()) {
      throw InputError(steps->where, steps->repr, "an integer below 2^31");
    }
    p.max_steps = static_cast<int>(steps->integer);
  }
  if (!(p.LongestRun_s() * p.output_hz <= kMaxOutputSamples)) {
    const Resolved* rate = solver.Find("output");
    const Resolved* end = solver.Find(p.run_to_rest ? "rest_time_limit" : "end_time");
    const Resolved* named = rate ? rate : end;
    const std::string span =
        std::string(p.start_before_contact_s > 0.0 ? "(start_before_contact_s + " : "(") +
        (p.run_to_rest ? "end_time_s + rest_time_limit_s)" : "end_time_s)");
    throw InputError(named ? named->where : path + ": solver.output_hz",
                     named ? named->repr : FormatNumber(p.output_hz),
                     "at most " + FormatNumber(kMaxOutputSamples) + " recorded samples, " + span +
                         " * output_hz (here " + FormatNumber(p.LongestRun_s()) + " s * " +
                         FormatNumber(p.output_hz) +
                         " Hz = " + FormatNumber(p.LongestRun_s() * p.output_hz) + ")");
  }
  if (!(p.filter_hz < 0.5 * p.output_hz)) {
    const Resolved* filter = solver.Find("filter");
    throw InputError(
        filter ? filter->where : path + ": solver.filter_hz", FormatNumber(p.filter_hz),
        "a filter cut-off below half the output rate (" + FormatNumber(0.5 * p.output_hz) + " Hz)");
  }
  return p;
}

/// The [tires] values over the defaults (TireParams); a case (a scene with [evidence]) defaults to
/// the brush tires (docs/tires.md "Defaults").
TireParams TiresFrom(const ResolvedSection& tires, bool is_case) {
  TireParams t;
  if (is_case) t.model = TireParams::Model::kBrush;
  t.mu = tires.Number("mu", t.mu);
  if (const Resolved* model = tires.Find("model")) {
    t.model = model->text == "brush" ? TireParams::Model::kBrush : TireParams::Model::kCoulomb;
  }
  t.cornering_coefficient_per_rad =
      tires.Number("cornering_coefficient_per_rad", t.cornering_coefficient_per_rad);
  t.relaxation_length_m = tires.Number("relaxation_length", t.relaxation_length_m);
  t.standstill_damping_ratio = tires.Number("standstill_damping_ratio", t.standstill_damping_ratio);
  t.damping_fade_speed_mps = tires.Number("damping_fade_speed", t.damping_fade_speed_mps);
  t.rolling_resistance = tires.Number("rolling_resistance", t.rolling_resistance);
  return t;
}

/// The [effects] values over the defaults (each effect off by default).
EffectsParams EffectsFrom(const ResolvedSection& effects) {
  EffectsParams fx;
  fx.rolling_resistance_c_rr =
      effects.Number("rolling_resistance_c_rr", fx.rolling_resistance_c_rr);
  fx.contact_damping_N_s_per_m = effects.Number("contact_damping", fx.contact_damping_N_s_per_m);
  fx.progressive_k2_N_per_m2 = effects.Number("progressive_stiffness", fx.progressive_k2_N_per_m2);
  fx.hysteresis_ku_over_k = effects.Number("ku_over_k", fx.hysteresis_ku_over_k);
  if (fx.hysteresis_ku_over_k > 0.0 && fx.hysteresis_ku_over_k <= 1.0) {
    throw InputError(effects.Find("ku_over_k")->where, FormatNumber(fx.hysteresis_ku_over_k),
                     "an unloading slope ratio ku_over_k > 1 (0 turns hysteresis off)");
  }
  fx.sprung_frequency_hz = effects.Number("sprung_frequency", fx.sprung_frequency_hz);
  fx.sprung_damping_ratio = effects.Number("sprung_damping_ratio", fx.sprung_damping_ratio);
  if (const Resolved* roll = effects.Find("body_roll")) fx.body_roll = roll->boolean;
  for (int p = 0; p < kTermPlaceCount; ++p) {
    const auto place = static_cast<TermPlace>(p);
    const std::string key = PlaceKey(place);
    if (const Resolved* r = effects.Find(key)) {
      for (const GenericTerm& t : ParseTerms(place, r->text, r->where)) fx.terms.push_back(t);
    }
  }
  fx.braked_target_mu = effects.Number("braked_target_mu", fx.braked_target_mu);
  fx.cornering_coefficient_per_rad =
      effects.Number("cornering_coefficient_per_rad", fx.cornering_coefficient_per_rad);
  fx.friction_speed_slope_s_per_m =
      effects.Number("friction_speed_slope_s_per_m", fx.friction_speed_slope_s_per_m);
  return fx;
}

}  // namespace

VehicleParams LoadVehicle(const std::string& path) {
  const Section section = ReadVehicleFile(path);
  return VehicleFrom(ResolveSection(section, "vehicle", path, ""), path);
}

Scenario LoadScenario(const std::string& path, const std::vector<std::string>& overrides) {
  Sections sections = ReadScene(path);
  for (const std::string& override_text : overrides) ApplyOverride(sections, override_text);

  Scenario s;
  s.source_file = path;
  const ResolvedSection top = ResolveSection(sections.at(""), "", path, "");
  const Resolved& id = top.Require("id");
  RequireSceneId(id.where, id.text);  // the id names the output folder: a name, not a path
  s.id = id.text;
  s.title = top.Text("title", "");

  s.bullet = LoadVehicleOf(sections.at("bullet"), path);
  s.target = LoadVehicleOf(sections.at("target"), path);
  const ResolvedSection bullet = ResolveSection(sections.at("bullet"), "bullet", path, "bullet");
  if (const Resolved* offset = bullet.Find("corner_offset")) {
    s.bullet_corner_offset_m = {offset->si_array[0], offset->si_array[1]};
  }

  const ResolvedSection impact = ResolveSection(sections.at("impact"), "impact", path, "impact");
  s.impact.struck_side =
      impact.Require("struck_side").text == "left" ? StruckSide::kLeft : StruckSide::kRight;
  s.impact.bullet_corner =
      impact.Text("bullet_corner", "front") == "front" ? StrikingEnd::kFront : StrikingEnd::kRear;
  s.impact.contact_point_x_m = impact.Require("contact_point_x").si;
  s.impact.approach_angle_rad = impact.Require("approach_angle").si;
  s.impact.approach_speed_mps = impact.Require("approach_speed").si;
  s.impact.target_speed_mps = impact.Number("target_speed", 0.0);
  if (!(s.impact.ClosingSpeed_mps() <= kMaxClosingSpeed_mps)) {
    const Resolved& speed = impact.Require("approach_speed");
    throw InputError(speed.where, speed.repr,
                     "a closing speed between the cars of at most " +
                         FormatNumber(kMaxClosingSpeed_mps / units::kKph_mps) +
                         " km/h (this one is " +
                         FormatNumber(s.impact.ClosingSpeed_mps() / units::kKph_mps) +
                         " km/h with the target's speed and the approach angle); the models are "
                         "for low-speed sideswipes");
  }
  const Resolved& contact_x = impact.Require("contact_point_x");
  if (std::abs(s.impact.contact_point_x_m) > 0.5 * s.target.length_m) {
    throw InputError(
        contact_x.where, contact_x.repr,
        "a point on the target's side, |x| <= " + FormatNumber(0.5 * s.target.length_m) + " m");
  }

  const ResolvedSection contact =
      ResolveSection(sections.at("contact"), "contact", path, "contact");
  s.contact.law = ForceLawFrom(contact, path);
  s.contact.mu_slide = contact.Number("mu_slide", s.contact.mu_slide);

  const ResolvedSection tires = ResolveSection(sections.at("tires"), "tires", path, "tires");
  // A file with an [evidence] section is a case, whatever command runs it: its defaults are the
  // brush tires and a run to rest (docs/tires.md "Defaults").
  s.evidence = LoadEvidence(path);  // [evidence]: core/evidence_section.h
  const bool is_case = s.evidence.Any();
  s.tires = TiresFrom(tires, is_case);
  LoadDriverSections(path, overrides, s);  // [bullet.driver], [target.driver]: driver_section.h
  for (int v = 0; v < 2; ++v) {
    const DriverInputs& d = s.Driver(v);
    if (d.SteerOn() && !s.tires.Brush()) {
      throw InputError(d.source + ".steer_deg", "steering with tires.model = \"coulomb\"",
                       "tires.model = \"brush\": the paper's Coulomb tires grip with no slip "
                       "angle, so a steered wheel has no cornering force (docs/tires.md)");
    }
  }
  s.braking_question = LoadBrakingQuestion(path, s.tires.mu);  // braking_question_section.h

  const ResolvedSection measured =
      ResolveSection(sections.at("measured"), "measured", path, "measured");
  MeasuredValues& m = s.measured;
  m.damage_length_m = measured.Optional("damage_length");
  m.patch_width_m = measured.Optional("patch_width");
  m.duration_s = measured.Optional("duration");
  if (auto ax = measured.Optional("peak_ax")) m.peak_ax_g = *ax / units::kG_mps2;
  if (auto ay = measured.Optional("peak_ay")) m.peak_ay_g = *ay / units::kG_mps2;
  m.delta_v_mps = measured.Optional("delta_v");
  m.bullet_fx_N = measured.Optional("bullet_fx");
  m.bullet_fy_N = measured.Optional("bullet_fy");
  m.target_fx_N = measured.Optional("target_fx");
  m.target_fy_N = measured.Optional("target_fy");
  m.crush_depth_m = measured.Optional("crush_depth");

  const ResolvedSection solver = ResolveSection(sections.at("solver"), "solver", path, "solver");
  s.solver = SolverFrom(solver, path, is_case);
  RequireDriverTimesInRun(s);

  for (const Entry& e : sections.at("scene3d").entries) RejectMovedScene3dKey(e.key, e.Where());
  const ResolvedSection scene3d =
      ResolveSection(sections.at("scene3d"), "scene3d", path, "scene3d");
  Scene3dParams& q = s.scene3d;
  q.mode = scene3d.Text("mode", "rigid") == "suspension" ? Scene3dParams::Mode::kSuspension
                                                         : Scene3dParams::Mode::kRigid;
  q.rigid_frequency_hz = scene3d.Number("rigid_frequency", q.rigid_frequency_hz);
  q.rigid_damping_ratio = scene3d.Number("rigid_damping_ratio", q.rigid_damping_ratio);
  q.time_step_s = scene3d.Number("time_step", q.time_step_s);
  q.stick_frequency_hz = scene3d.Number("stick_frequency", q.stick_frequency_hz);
  q.stick_damping_ratio = scene3d.Number("stick_damping_ratio", q.stick_damping_ratio);
  // That the step divides the output interval is the 3-D scene's own requirement: checked when
  // that model runs (models::RequireCanRun), so a planar run may sample at any rate.
  if (!(s.solver.end_time_s / q.time_step_s <= kMaxScene3dSteps)) {
    const Resolved* step = scene3d.Find("time_step");
    throw InputError(step ? step->where : path + ": scene3d.time_step_s",
                     step ? step->repr : FormatNumber(q.time_step_s),
                     "at most " + FormatNumber(kMaxScene3dSteps) +
                         " steps of the 3-D scene, solver.end_time_s / scene3d.time_step_s (here " +
                         FormatNumber(s.solver.end_time_s) + " s / " + FormatNumber(q.time_step_s) +
                         " s = " + FormatNumber(s.solver.end_time_s / q.time_step_s) + ")");
  }

  const ResolvedSection suspension =  // [suspension]: core/suspension_section.h
      ResolveSection(sections.at("suspension"), "suspension", path, "suspension");
  s.suspension = SuspensionFrom([&](std::string_view base) { return suspension.Optional(base); });

  // [smac]: optional; once given, every key is required (its values live in data/, not in code):
  // the scene's own, then those of the defaults file it names (data/smac/edsmac_defaults.toml).
  MergeSmacDefaults(sections.at("smac"), path);
  const ResolvedSection smac = ResolveSection(sections.at("smac"), "smac", path, "smac");
  SmacParams& c = s.smac;
  c.given = !sections.at("smac").entries.empty();
  if (c.given) {
    c.ray_spacing_rad = smac.Require("ray_spacing").si;
    c.bullet_kv_N_per_m2 = smac.Require("bullet_kv").si;
    c.target_kv_N_per_m2 = smac.Require("target_kv").si;
    c.mu = smac.Require("mu").si;
    c.zetav_mps = smac.Require("zetav").si;
    c.restitution_c0 = smac.Require("restitution_c0").si;
    c.restitution_c1_per_m = smac.Require("restitution_c1_per_in").si / units::kInch_m;
    c.restitution_c2_per_m2 =
        smac.Require("restitution_c2_per_in2").si / (units::kInch_m * units::kInch_m);
    c.collision_step_s = smac.Require("collision_step").si;
    c.bullet_rays_sample_interface = smac.Require("interface_rays").text == "bullet";
  }

  // [effects]: model extensions (docs/measured-data.md "The effects"); each off by default.
  const ResolvedSection effects =
      ResolveSection(sections.at("effects"), "effects", path, "effects");
  s.effects = EffectsFrom(effects);
  s.uncertainty = LoadUncertainty(path);  // [uncertainty]: core/uncertainty_section.h

  // [impulse]: the impulse-momentum model's inputs (docs/impulse-model.md).
  const ResolvedSection impulse =
      ResolveSection(sections.at("impulse"), "impulse", path, "impulse");
  ImpulseParams& ip = s.impulse;
  ip.restitution = impulse.Number("restitution", ip.restitution);
  ip.ratio_mode = impulse.Text("ratio_mode", "sliding") == "sticking"
                      ? ImpulseParams::RatioMode::kSticking
                      : ImpulseParams::RatioMode::kSliding;
  ip.mu = impulse.Optional("mu");
  return s;
}

}  // namespace sideswipe::core
