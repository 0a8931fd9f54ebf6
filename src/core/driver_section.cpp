// The driver sections of a scene (see driver_section.h).
#include "core/driver_section.h"

#include <toml++/toml.h>

#include <cmath>
#include <list>
#include <optional>
#include <sstream>

#include "core/errors.h"
#include "core/scene_schema.h"
#include "core/units.h"

namespace sideswipe::core {
namespace {

constexpr std::string_view kTableSuffix = "_table";

std::string Number(double value) {
  std::ostringstream out;
  out.precision(10);
  out << value;
  return out.str();
}

/// One key as written, with where it came from.
struct DriverEntry {
  std::string key;
  toml::node_view<const toml::node> node;
  std::string where;  ///< "file: target.driver.brake_g" or "--set: ...".
};

std::string Repr(const toml::node& node) {
  std::ostringstream out;
  if (const auto* s = node.as_string()) {
    out << '"' << s->get() << '"';
  } else if (const auto* i = node.as_integer()) {
    out << i->get();
  } else if (const auto* f = node.as_floating_point()) {
    out << Number(f->get());
  } else if (const auto* b = node.as_boolean()) {
    out << (b->get() ? "true" : "false");
  } else if (const auto* a = node.as_array()) {
    out << '[';
    bool first = true;
    for (const toml::node& element : *a) {
      out << (first ? "" : ", ") << Repr(element);
      first = false;
    }
    out << ']';
  } else {
    out << "a table";
  }
  return out.str();
}

std::optional<double> AsNumber(const toml::node& node) {
  if (const auto* i = node.as_integer()) return static_cast<double>(i->get());
  if (const auto* f = node.as_floating_point()) return f->get();
  return std::nullopt;
}

/// The schema row of `key` (a table key without its `_table`), its unit factor and whether the key
/// is the table form; throws for an unknown key or unit.
struct DriverKey {
  const KeySpec* spec = nullptr;
  double factor = 1.0;
  bool table = false;
};

DriverKey Match(const DriverEntry& entry) {
  DriverKey k;
  std::string_view name = entry.key;
  if (name.ends_with(kTableSuffix)) {
    name.remove_suffix(kTableSuffix.size());
    k.table = true;
  }
  const KeyMatch match = MatchKey("driver", name);
  if (match.spec == nullptr || (k.table && match.spec->type != ValueType::kNumber)) {
    throw InputError(entry.where, "an unknown key",
                     "a key of a driver section: " + KeyList("driver") +
                         ", or a number key with _table after its unit");
  }
  if (match.unknown_unit) {
    throw InputError(entry.where, "unit '" + match.suffix + "'",
                     "a " + std::string(units::KindName(match.spec->kind)) + " unit (" +
                         units::UnitList(match.spec->kind) + ")");
  }
  k.spec = match.spec;
  k.factor = units::ToSiFactor(match.spec->kind, match.suffix).value_or(1.0);
  return k;
}

double CheckedNumber(const DriverEntry& entry, const KeySpec& spec, double value, double factor,
                     const std::string& shown) {
  const double si = value * factor;
  if (!std::isfinite(value) || !InSpecRange(spec, si)) {
    std::string suffix = entry.key.substr(spec.base.size());
    if (suffix.ends_with(kTableSuffix)) suffix.resize(suffix.size() - kTableSuffix.size());
    if (!suffix.empty()) suffix.erase(0, 1);
    throw InputError(entry.where, shown, ExpectedRange(spec, suffix));
  }
  return si;
}

/// A [[t_s, value], ...] table with strictly increasing times, values in SI.
std::vector<std::pair<double, double>> ReadTable(const DriverEntry& entry, const DriverKey& k) {
  const std::string repr = Repr(*entry.node.node());
  const toml::array* rows = entry.node.as_array();
  const std::string shape = "a table [[t_s, value], ...] of at least one row";
  if (rows == nullptr || rows->empty()) throw InputError(entry.where, repr, shape);
  // Row times within the window keys' own bounds (start_s's lower bound, before first contact, to
  // end_s's upper bound); solver.start_before_contact_s narrows the lower one (scenario_loader).
  const double t_min = MatchKey("driver", "start_s").spec->lo;
  const double t_max = MatchKey("driver", "end_s").spec->hi;
  std::vector<std::pair<double, double>> out;
  for (const toml::node& row : *rows) {
    const toml::array* pair = row.as_array();
    std::optional<double> t, v;
    if (pair != nullptr && pair->size() == 2) {
      t = AsNumber(*pair->get(0));
      v = AsNumber(*pair->get(1));
    }
    if (!t || !v || !(*t >= t_min && *t <= t_max)) {
      throw InputError(
          entry.where, repr,
          shape + ", each time a number in [" + Number(t_min) + ", " + Number(t_max) + "] s");
    }
    if (!out.empty() && !(*t > out.back().first)) {
      throw InputError(entry.where, repr,
                       "rows with strictly increasing times (row at t = " + Number(*t) +
                           " s follows t = " + Number(out.back().first) + " s)");
    }
    out.emplace_back(*t, CheckedNumber(entry, *k.spec, *v, k.factor, repr));
  }
  return out;
}

}  // namespace

bool IsDriverPath(std::string_view path) {
  return path.starts_with("bullet.driver.") || path.starts_with("target.driver.");
}

DriverInputs LoadDriverInputs(const std::string& scene_path, std::string_view vehicle,
                              const std::vector<std::string>& overrides, double tire_mu) {
  const std::string section = std::string(vehicle) + ".driver";
  const toml::table root = toml::parse_file(scene_path);  // the loader has checked its syntax
  std::vector<DriverEntry> entries;
  if (const toml::table* own = root[vehicle]["driver"].as_table()) {
    for (const auto& [key, node] : *own) {
      entries.push_back({std::string(key.str()), toml::node_view<const toml::node>(node),
                         scene_path + ": " + section + "." + std::string(key.str())});
    }
  } else if (root[vehicle]["driver"]) {
    throw InputError(scene_path + ": " + section, Repr(*root[vehicle]["driver"].node()),
                     "a table [" + section + "]");
  }
  std::list<toml::table> parsed;  // the --set values (a list: their nodes stay where they are)
  for (const std::string& text : overrides) {
    const std::size_t eq = text.find('=');
    if (eq == std::string::npos || !text.starts_with(section + ".")) continue;
    const std::string key = text.substr(section.size() + 1, eq - section.size() - 1);
    toml::table& value = parsed.emplace_back();
    try {
      value = toml::parse("v = " + text.substr(eq + 1));
    } catch (const toml::parse_error&) {
      value.insert("v", text.substr(eq + 1));  // a bare word: a string
    }
    DriverEntry entry{key, toml::node_view<const toml::node>(value.get("v")),
                      "--set: " + text.substr(0, eq)};
    // Replace what the file gave for this key (a plain key and its table form are one quantity).
    const DriverKey k = Match(entry);
    std::erase_if(entries, [&](const DriverEntry& e) { return Match(e).spec == k.spec; });
    entries.push_back(std::move(entry));
  }

  DriverInputs d;
  if (entries.empty()) return d;
  d.source = entries.front().where.substr(0, entries.front().where.rfind('.'));
  const DriverEntry* brake = nullptr;
  const DriverEntry* drive = nullptr;
  const DriverEntry* locked = nullptr;
  const DriverEntry* start = nullptr;
  const DriverEntry* end = nullptr;
  std::vector<const KeySpec*> seen;
  for (const DriverEntry& entry : entries) {
    const DriverKey k = Match(entry);
    for (const KeySpec* other : seen) {
      if (other == k.spec) {
        throw InputError(entry.where, Repr(*entry.node.node()),
                         "one key for this quantity (a value or a table, in one unit)");
      }
    }
    seen.push_back(k.spec);
    const toml::node& node = *entry.node.node();
    const std::string repr = Repr(node);
    const std::string_view base = k.spec->base;
    if (k.table) {
      (base == "brake"   ? d.brake_table_s_mps2
       : base == "steer" ? d.steer_table_s_rad
                         : d.drive_table_s_N) = ReadTable(entry, k);
    } else if (k.spec->type == ValueType::kNumber) {
      const std::optional<double> value = AsNumber(node);
      if (!value) throw InputError(entry.where, repr, "a number");
      const double si = CheckedNumber(entry, *k.spec, *value, k.factor, repr);
      if (base == "brake") d.brake_mps2 = si;
      if (base == "brake_front_share") d.brake_front_share = si;
      if (base == "drive_force") d.drive_force_N = si;
      if (base == "start") d.start_s = si;
      if (base == "end") d.end_s = si;
      if (base == "steer") d.steer_rad = si;
    } else if (k.spec->type == ValueType::kString) {
      const auto* text = node.as_string();
      if (text == nullptr || (text->get() != "front" && text->get() != "rear")) {
        throw InputError(entry.where, repr, "one of \"front|rear\"");
      }
      d.driven_axle =
          text->get() == "front" ? DriverInputs::Axle::kFront : DriverInputs::Axle::kRear;
    } else {
      const auto* flag = node.as_boolean();
      if (flag == nullptr) throw InputError(entry.where, repr, "true or false");
      d.brakes_locked = flag->get();
    }
    if (base == "brake") brake = &entry;
    if (base == "drive_force") drive = &entry;
    if (base == "brakes_locked") locked = &entry;
    if (base == "start") start = &entry;
    if (base == "end") end = &entry;
  }
  // Cross-key checks (docs/driver-inputs.md "Bad input").
  if (brake != nullptr && d.PeakBrake_mps2() > tire_mu * units::kG_mps2) {
    throw InputError(brake->where, Repr(*brake->node.node()),
                     "a braking demand of at most tires.mu = " + Number(tire_mu) +
                         " g (the tires cannot decelerate the car harder; brakes_locked = true "
                         "for wheels that slide)");
  }
  if (locked != nullptr && d.brakes_locked && d.DriveOn()) {
    throw InputError(drive->where, Repr(*drive->node.node()),
                     "no drive force with " + section +
                         ".brakes_locked = true (locked wheels "
                         "cannot drive)");
  }
  if (start != nullptr && end != nullptr && !(d.start_s < d.end_s)) {
    throw InputError(start->where, Repr(*start->node.node()),
                     "a start time before " + section + ".end (" + Number(d.end_s) + " s)");
  }
  if (end != nullptr && start == nullptr && !(d.end_s > d.start_s)) {
    throw InputError(end->where, Repr(*end->node.node()), "an end time after the start (0 s)");
  }
  return d;
}

void LoadDriverSections(const std::string& scene_path, const std::vector<std::string>& overrides,
                        Scenario& scenario) {
  scenario.bullet_driver = LoadDriverInputs(scene_path, "bullet", overrides, scenario.tires.mu);
  scenario.target_driver = LoadDriverInputs(scene_path, "target", overrides, scenario.tires.mu);
}

}  // namespace sideswipe::core
