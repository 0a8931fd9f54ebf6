// The [evidence] section (see evidence_section.h).
#include "core/evidence_section.h"

#include <toml++/toml.h>

#include <cmath>
#include <sstream>

#include "core/errors.h"
#include "core/toml_file.h"
#include "core/units.h"

namespace sideswipe::core {
namespace {

using units::QuantityKind;

struct ItemSpec {
  EvidenceKind kind;
  std::string_view base;
  QuantityKind quantity;
};

constexpr std::array<ItemSpec, kEvidenceKinds> kItems{{
    {EvidenceKind::kDamageLength, "damage_length", QuantityKind::kLength},
    {EvidenceKind::kPatchWidth, "patch_width", QuantityKind::kLength},
    {EvidenceKind::kCrushDepth, "crush_depth", QuantityKind::kLength},
    {EvidenceKind::kTargetDeltaV, "target_delta_v", QuantityKind::kSpeed},
    {EvidenceKind::kBulletDeltaV, "bullet_delta_v", QuantityKind::kSpeed},
    {EvidenceKind::kTargetPeakAx, "target_peak_ax", QuantityKind::kAcceleration},
    {EvidenceKind::kTargetPeakAy, "target_peak_ay", QuantityKind::kAcceleration},
    {EvidenceKind::kBulletPeakAx, "bullet_peak_ax", QuantityKind::kAcceleration},
    {EvidenceKind::kBulletPeakAy, "bullet_peak_ay", QuantityKind::kAcceleration},
    {EvidenceKind::kTargetRestX, "target_rest_x", QuantityKind::kLength},
    {EvidenceKind::kTargetRestY, "target_rest_y", QuantityKind::kLength},
    {EvidenceKind::kBulletRestX, "bullet_rest_x", QuantityKind::kLength},
    {EvidenceKind::kBulletRestY, "bullet_rest_y", QuantityKind::kLength},
}};
constexpr std::string_view kPrior = "approach_speed_prior";

std::string KeyList() {
  std::string list;
  for (const ItemSpec& item : kItems) list += std::string(item.base) + ", ";
  return list + std::string(kPrior) + " (each with a unit suffix, e.g. damage_length_m)";
}

/// The base and unit factor of `key`: the longest base that `key` starts with and a known unit of
/// its kind after "_".
struct Match {
  const ItemSpec* item = nullptr;  ///< nullptr: the prior.
  double factor = 1.0;
};

Match Resolve(const std::string& key, const std::string& at) {
  auto split = [&](std::string_view base, QuantityKind kind) -> std::optional<double> {
    if (key.size() <= base.size() + 1 || key.compare(0, base.size(), base) != 0 ||
        key[base.size()] != '_') {
      return std::nullopt;
    }
    const std::string suffix = key.substr(base.size() + 1);
    const std::optional<double> factor = units::ToSiFactor(kind, suffix);
    if (!factor) {
      throw InputError(
          at, "unit '" + suffix + "'",
          "a " + std::string(units::KindName(kind)) + " unit (" + units::UnitList(kind) + ")");
    }
    return factor;
  };
  if (const auto factor = split(kPrior, QuantityKind::kSpeed)) return {nullptr, *factor};
  for (const ItemSpec& item : kItems) {
    if (const auto factor = split(item.base, item.quantity)) return {&item, *factor};
  }
  throw InputError(at, "an unknown evidence item", "one of " + KeyList());
}

std::string Written(const toml::node& node) {
  std::ostringstream text;
  node.visit([&text](auto&& n) { text << n; });
  return text.str();
}

EvidenceItem ReadItem(const toml::node& node, const ItemSpec& spec, double factor,
                      const std::string& at, const std::string& key, const std::string& path) {
  const std::string written = Written(node);
  const std::string expected =
      "a number (exact; damage length only) or { value = x, sd = s } or { value = x, "
      "half_range = h } in the key's unit, with s > 0 or h > 0";
  EvidenceItem item;
  item.origin = path;
  item.written = key + " = " + written;
  if (const std::optional<double> exact = node.value<double>()) {
    if (spec.kind != EvidenceKind::kDamageLength) {
      throw InputError(at, written,
                       "{ value = x, sd = s } or { value = x, half_range = h }: only the damage "
                       "length may be exact");
    }
    item.value = *exact * factor;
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
    item.value = *value * factor;
    item.spread = spread * factor;
    item.form = sd ? EvidenceSpread::kStandardDeviation : EvidenceSpread::kHalfRange;
  } else {
    throw InputError(at, written, expected);
  }
  if (!std::isfinite(item.value)) throw InputError(at, written, expected);
  const bool signed_item =
      spec.kind == EvidenceKind::kTargetRestX || spec.kind == EvidenceKind::kTargetRestY ||
      spec.kind == EvidenceKind::kBulletRestX || spec.kind == EvidenceKind::kBulletRestY;
  if (!signed_item && !(item.value >= 0.0)) {
    throw InputError(at, written, "a value >= 0 (lengths, speed changes and peaks are magnitudes)");
  }
  if (spec.kind == EvidenceKind::kDamageLength && !(item.value > 0.0)) {
    throw InputError(at, written, "a damage length > 0");
  }
  return item;
}

}  // namespace

std::string_view EvidenceName(EvidenceKind kind) {
  return kItems[static_cast<std::size_t>(kind)].base;
}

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
    if (match.item == nullptr) {
      const toml::array* array = value.as_array();
      const std::optional<double> lo =
          array && array->size() == 2 ? (*array)[0].value<double>() : std::nullopt;
      const std::optional<double> hi =
          array && array->size() == 2 ? (*array)[1].value<double>() : std::nullopt;
      if (!lo || !hi || !(*lo >= 0.0) || !(*hi > *lo) || !std::isfinite(*hi)) {
        throw InputError(at, Written(value), "[lo, hi] with 0 <= lo < hi in the key's unit");
      }
      evidence.approach_speed_prior_mps =
          std::array<double, 2>{*lo * match.factor, *hi * match.factor};
      evidence.prior_written = key + " = " + Written(value);
      continue;
    }
    std::optional<EvidenceItem>& slot = evidence[match.item->kind];
    if (slot) {
      throw InputError(at, Written(value),
                       "one key per item (" + slot->written + " is given already)");
    }
    slot = ReadItem(value, *match.item, match.factor, at, key, scene_path);
  }
  return evidence;
}

}  // namespace sideswipe::core
