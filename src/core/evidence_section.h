// The [evidence] section of a case file (docs/reconstruction.md "Evidence"): what was measured on
// the vehicles and the scene after the collision, each item a value with its uncertainty in the
// unit its key names, which the posterior reconstruction (studies/posterior.h) turns into a
// likelihood:
//   [evidence]
//   damage_length_m = { value = 0.99, sd = 0.02 }          a normal likelihood, sd in the key's
//   unit patch_width_m = { value = 0.15, half_range = 0.05 }    a uniform likelihood over value +/-
//   h target_delta_v_kph = { value = 3.4, sd = 0.5 } target_peak_ax_g = { value = 0.18, sd = 0.03 }
//   peaks compare magnitudes target_rest_x_m = { value = 0.8, sd = 0.3 }            rest position,
//   time-history frame damage_length_cm = 99                                  a bare number: exact
//   (no noise) approach_speed_prior_kph = [0.5, 60.0]                 the prior on the bullet's
//   speed
// Only the damage length may be exact (the root solve's limit); every other item needs sd > 0 or
// half_range > 0. Every value is checked in SI against its row of EvidenceKeys() (section_keys.h,
// docs/input-bounds.md), every sd and half range against the width of that range. This header
// holds the structs (no other core header needed) and the loader.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>

namespace sideswipe::core {

/// The items [evidence] may hold, one slot each in EvidenceParams::items.
enum class EvidenceKind {
  kDamageLength,  ///< Damage length on the target's struck side [m].
  kPatchWidth,    ///< Contact-patch width on the bullet's bumper [m] (sets that input's prior).
  kCrushDepth,    ///< Largest residual crush depth on the target [m] (crush model only).
  kTargetDeltaV,  ///< Target |delta-V| at first common velocity [m/s].
  kBulletDeltaV,  ///< Bullet |delta-V| at first common velocity [m/s].
  kTargetPeakAx,  ///< |Target filtered peak a_x| [m/s^2].
  kTargetPeakAy,  ///< |Target filtered peak a_y| [m/s^2].
  kBulletPeakAx,  ///< |Bullet filtered peak a_x| [m/s^2].
  kBulletPeakAy,  ///< |Bullet filtered peak a_y| [m/s^2].
  kTargetRestX,   ///< Target CG x at rest, time-history frame [m].
  kTargetRestY,   ///< Target CG y at rest [m].
  kBulletRestX,   ///< Bullet CG x at rest [m].
  kBulletRestY,   ///< Bullet CG y at rest [m].
  /// The struck car's speed at first contact (its EDR or GPS) [m/s]: the distribution the
  /// reconstruction draws that input from (as the patch width's).
  kTargetSpeed,
  /// The striking car's speed at first contact, when a record gives it [m/s]: a likelihood on the
  /// solved approach speed.
  kBulletSpeed,
};
inline constexpr std::size_t kEvidenceKinds = 15;

/// How an item's uncertainty is written: a standard deviation (normal likelihood) or a half range
/// (uniform likelihood: 1 within value +/- h, 0 outside).
enum class EvidenceSpread { kExact, kStandardDeviation, kHalfRange };

/// One measured item [SI].
struct EvidenceItem {
  double value = 0.0;   ///< Measured value [SI].
  double spread = 0.0;  ///< Standard deviation or half range [SI]; 0 with kExact.
  EvidenceSpread form = EvidenceSpread::kExact;
  std::string written;  ///< The key and value as written, for messages and reports.
  std::string origin;   ///< File the item came from.
};

/// The [evidence] section; every slot empty when the scene has none.
struct EvidenceParams {
  std::array<std::optional<EvidenceItem>, kEvidenceKinds> items;
  /// The prior on the bullet's approach speed, uniform in [lo, hi] [m/s]; unset: the
  /// reconstruction's speed range.
  std::optional<std::array<double, 2>> approach_speed_prior_mps;
  std::string prior_written;  ///< The prior's key and value as written ("" when unset).

  const std::optional<EvidenceItem>& operator[](EvidenceKind kind) const {
    return items[static_cast<std::size_t>(kind)];
  }
  std::optional<EvidenceItem>& operator[](EvidenceKind kind) {
    return items[static_cast<std::size_t>(kind)];
  }
  bool Any() const {
    for (const auto& item : items) {
      if (item) return true;
    }
    return approach_speed_prior_mps.has_value();
  }
};

/// The key base of `kind` ("damage_length", "target_peak_ax", ...).
std::string_view EvidenceName(EvidenceKind kind);

/// Reads the [evidence] section of scene `scene_path` (empty when it has none). Throws InputError
/// naming the file, the key, the value and what was expected for an unknown key or unit, a
/// malformed item, a negative or zero uncertainty where one is needed, or a prior with lo >= hi.
EvidenceParams LoadEvidence(const std::string& scene_path);

}  // namespace sideswipe::core
