// The [evidence] section (see evidence_section.h).
#include "core/evidence_section.h"

#include <toml++/toml.h>

#include <cmath>
#include <sstream>

#include "core/errors.h"
#include "core/section_keys.h"
#include "core/toml_file.h"
#include "core/units.h"

namespace sideswipe::core {
namespace {

using units::QuantityKind;
using QK = QuantityKind;

constexpr double kMaxSpeed_mps = 250.0 * units::kKph_mps;         // each car's speed bound
constexpr double kMaxAcceleration_mps2 = 100.0 * units::kG_mps2;  // as measured.peak_ax
constexpr double kMaxRest_m = 1e4;  // a rest position within 10 km of the impact

// One row per EvidenceKind, in its order, and the speed prior last. Bounds [SI] as the [measured]
// keys of the same quantity (scene_schema.cpp); the rest positions are signed.
// clang-format off
const KeySpec kKeys[kEvidenceKinds + 1] = {
  {.section = "evidence", .base = "damage_length", .kind = QK::kLength,
   .range = Range::kLowerOpen, .lo = 0.0, .hi = 20.0},
  {.section = "evidence", .base = "patch_width", .kind = QK::kLength, .range = Range::kClosed,
   .lo = 0.0, .hi = 2.6},
  {.section = "evidence", .base = "crush_depth", .kind = QK::kLength, .range = Range::kClosed,
   .lo = 0.0, .hi = 2.6},
  {.section = "evidence", .base = "target_delta_v", .kind = QK::kSpeed, .range = Range::kClosed,
   .lo = 0.0, .hi = kMaxSpeed_mps},
  {.section = "evidence", .base = "bullet_delta_v", .kind = QK::kSpeed, .range = Range::kClosed,
   .lo = 0.0, .hi = kMaxSpeed_mps},
  {.section = "evidence", .base = "target_peak_ax", .kind = QK::kAcceleration,
   .range = Range::kClosed, .lo = 0.0, .hi = kMaxAcceleration_mps2},
  {.section = "evidence", .base = "target_peak_ay", .kind = QK::kAcceleration,
   .range = Range::kClosed, .lo = 0.0, .hi = kMaxAcceleration_mps2},
  {.section = "evidence", .base = "bullet_peak_ax", .kind = QK::kAcceleration,
   .range = Range::kClosed, .lo = 0.0, .hi = kMaxAcceleration_mps2},
  {.section = "evidence", .base = "bullet_peak_ay", .kind = QK::kAcceleration,
   .range = Range::kClosed, .lo = 0.0, .hi = kMaxAcceleration_mps2},
  {.section = "evidence", .base = "target_rest_x", .kind = QK::kLength, .range = Range::kClosed,
   .lo = -kMaxRest_m, .hi = kMaxRest_m},
  {.section = "evidence", .base = "target_rest_y", .kind = QK::kLength, .range = Range::kClosed,
   .lo = -kMaxRest_m, .hi = kMaxRest_m},
  {.section = "evidence", .base = "bullet_rest_x", .kind = QK::kLength, .range = Range::kClosed,
   .lo = -kMaxRest_m, .hi = kMaxRest_m},
  {.section = "evidence", .base = "bullet_rest_y", .kind = QK::kLength, .range = Range::kClosed,
   .lo = -kMaxRest_m, .hi = kMaxRest_m},
  {.section = "evidence", .base = "target_speed", .kind = QK::kSpeed, .range = Range::kClosed,
   .lo = 0.0, .hi = kMaxSpeed_mps, .doc = "the struck car's speed at first contact (EDR, GPS)"},
  {.section = "evidence", .base = "bullet_speed", .kind = QK::kSpeed, .range = Range::kLowerOpen,
   .lo = 0.0, .hi = kMaxSpeed_mps, .doc = "the striking car's speed at first contact (EDR)"},
  {.section = "evidence", .base = "approach_speed_prior", .kind = QK::kSpeed,
   .type = ValueType::kNumberArray, .range = Range::kClosed, .lo = 0.0, .hi = kMaxSpeed_mps,
   .array_size = 2, .doc = "[lo, hi], the prior on the bullet's approach speed"},
};
// clang-format on
constexpr std::size_t kPrior = kEvidenceKinds;  // index of the prior's row

std::string Number(double value) {
  std::ostringstream out;
  out.precision(6);
  out << value;
  return out.str();
}

std::string KeyList() {
  std::string list;
  for (const KeySpec& key : kKeys) list += (list.empty() ? "" : ", ") + std::string(key.base);
  return list + " (each with a unit suffix, e.g. damage_length_m)";
}

/// The row and unit of `key`: the longest base that `key` starts with and a known unit of its
/// kind after "_".
struct Match {
  std::size_t row = 0;  ///< Index into kKeys (kPrior: the prior).
  std::string suffix;
  double factor = 1.0;
};

Match Resolve(const std::string& key, const std::string& at) {
  std::optional<Match> found;
  for (std::size_t i = 0; i < std::size(kKeys); ++i) {
    const std::string_view base = kKeys[i].base;
    if (key.size() <= base.size() + 1 || key.compare(0, base.size(), base) != 0 ||
        key[base.size()] != '_') {
      continue;
    }
    if (found && kKeys[found->row].base.size() >= base.size()) continue;
    found = Match{i, key.substr(base.size() + 1), 1.0};
  }
  if (!found) throw InputError(at, "an unknown evidence item", "one of " + KeyList());
  const QuantityKind kind = kKeys[found->row].kind;
  const std::optional<double> factor = units::ToSiFactor(kind, found->suffix);
  if (!factor) {
    throw InputError(
        at, "unit '" + found->suffix + "'",
        "a " + std::string(units::KindName(kind)) + " unit (" + units::UnitList(kind) + ")");
  }
  found->factor = *factor;
  return *found;
}

std::string Written(const toml::node& node) {
  std::ostringstream text;
  node.visit([&text](auto&& n) { text << n; });
  return text.str();
}

/// The largest sd or half range of an item of `row` [SI]: the width of the value's range.
double MaxSpread(const KeySpec& row) { return row.hi - row.lo; }

EvidenceItem ReadItem(const toml::node& node, EvidenceKind kind, const Match& match,
                      const std::string& at, const std::string& key, const std::string& path) {
  const KeySpec& row = kKeys[static_cast<std::size_t>(kind)];
  const std::string written = Written(node);
  const std::string expected =
      "a number (exact; damage length only) or { value = x, sd = s } or { value = x, "
      "half_range = h } in the key's unit, with s > 0 or h > 0";
  EvidenceItem item;
  item.origin = path;
  item.written = key + " = " + written;
  if (const std::optional<double> exact = node.value<double>()) {
    if (kind != EvidenceKind::kDamageLength) {
      throw InputError(at, written,
                       "{ value = x, sd = s } or { value = x, half_range = h }: only the damage "
                       "length may be exact");
    }
    if (!std::isfinite(*exact)) throw InputError(at, written, expected);
    item.value = *exact * match.factor;
    item.form = EvidenceSpread::kExact;
  } else if (const toml::table* table = node.as_table()) {
    const std::optional<double> value = (*table)["value"].value<double>();
    const std::optional<double> sd = (*table)["sd"].value<double>();
    const std::optional<double> half = (*table)["half_range"].value<double>();
    if (!value || table->size() != 2 || (sd.has_value() == half.has_value())) {
      throw InputError(at, written, expected);
    }
    const double spread = sd ? *sd : *half;
    if (!std::isfinite(*value) || !std::isfinite(spread) || !(spread > 0.0)) {
      throw InputError(at, written, expected);
    }
    item.value = *value * match.factor;
    item.spread = spread * match.factor;
    item.form = sd ? EvidenceSpread::kStandardDeviation : EvidenceSpread::kHalfRange;
    // Checked in SI, after the conversion: a spread no wider than the value's whole range.
    if (!(item.spread <= MaxSpread(row))) {
      const double max = units::FromSi(MaxSpread(row), row.kind, match.suffix);
      throw InputError(at, written,
                       std::string(sd ? "an sd" : "a half_range") + " in (0, " + Number(max) +
                           "] " + match.suffix + " (the width of the item's range)");
    }
  } else {
    throw InputError(at, written, expected);
  }
  // Checked in SI, after the conversion (lengths, speed changes and peaks are magnitudes).
  if (!InSpecRange(row, item.value)) {
    throw InputError(at, written, "a value that is " + ExpectedRange(row, match.suffix));
  }
  return item;
}

}  // namespace

std::string_view EvidenceName(EvidenceKind kind) {
  return kKeys[static_cast<std::size_t>(kind)].base;
}

std::span<const KeySpec> EvidenceKeys() { return kKeys; }

EvidenceParams LoadEvidence(const std::string& scene_path) {
  EvidenceParams evidence;
  const toml::table root = ParseTomlFile(scene_path);
  const toml::node* node = root.get("evidence");
  if (node == nullptr) return evidence;
  const toml::table* table = node->as_table();
  if (table == nullptr) {
    throw InputError(scene_path + ": evidence", "not a table", "an [evidence] section");
  }
  for (const auto& [key_node, value] : *table) {
    const std::string key(key_node.str());
    const std::string at = scene_path + ": evidence." + key;
    const Match match = Resolve(key, at);
    if (match.row == kPrior) {
      const toml::array* array = value.as_array();
      const std::optional<double> lo =
          array && array->size() == 2 ? (*array)[0].value<double>() : std::nullopt;
      const std::optional<double> hi =
          array && array->size() == 2 ? (*array)[1].value<double>() : std::nullopt;
      const KeySpec& row = kKeys[kPrior];
      const double lo_si = lo ? *lo * match.factor : -1.0;  // -1: no number, out of range
      const double hi_si = hi ? *hi * match.factor : -1.0;
      if (!(lo_si < hi_si) || !InSpecRange(row, lo_si) || !InSpecRange(row, hi_si)) {
        std::string each = ExpectedRange(row, match.suffix);  // "a speed in [...] kph"
        each = each.substr(each.find(' ') + 1);
        throw InputError(at, Written(value), "[lo, hi] with lo < hi, each " + each);
      }
      evidence.approach_speed_prior_mps = std::array<double, 2>{lo_si, hi_si};
      evidence.prior_written = key + " = " + Written(value);
      continue;
    }
    const auto kind = static_cast<EvidenceKind>(match.row);
    std::optional<EvidenceItem>& slot = evidence[kind];
    if (slot) {
      throw InputError(at, Written(value),
                       "one key per item (" + slot->written + " is given already)");
    }
    slot = ReadItem(value, kind, match, at, key, scene_path);
  }
  return evidence;
}

}  // namespace sideswipe::core
