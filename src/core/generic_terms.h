// Generic force terms: the scene format of the force terms the diagnosis discovers (docs/
// diagnosis.md "The term library"). A term is `coefficient * feature`, where the feature is a
// function of the state and the contact from a fixed library, acting on one vehicle (a body-frame
// x force, y force or yaw moment), on the contact (a normal or a tangential force on the target,
// its reaction on the bullet), or modifying a law: the inter-vehicle friction coefficient
// (mu times 1 + the sum of the terms) or a vehicle's tire lateral law (each axle's force is the sum
// of the terms of its slip, capped at mu times the axle load, in place of the grip constraint).
// In a scene they are [effects] strings, one per place they act:
//   [effects]
//   term_target_x = "-2800*sgn_u + 0.05*ft"
//   term_target_tires = "-8*alpha*load"
// The coefficient's SI unit is the place's unit (N, N m for yaw, - for the friction scale) over the
// feature's unit (CoefficientUnit). The features are evaluated in analytic/generic_force_terms.h.
#pragma once

#include <array>
#include <string>
#include <string_view>
#include <vector>

namespace sideswipe::core {

/// Where a term acts.
enum class TermPlace : int {
  kBulletX = 0,
  kBulletY,
  kBulletYaw,
  kTargetX,
  kTargetY,
  kTargetYaw,
  kContactNormal,
  kContactTangential,
  kContactFriction,  ///< The sliding friction coefficient times (1 + terms) [-].
  kBulletTires,      ///< The bullet's tire lateral law, per axle [N].
  kTargetTires,      ///< The target's tire lateral law, per axle [N].
  kBulletRoll,       ///< A roll moment on the bullet's body (a model with body roll) [N m].
  kTargetRoll,       ///< A roll moment on the target's body (a model with body roll) [N m].
};
inline constexpr int kTermPlaceCount = 13;

/// What a feature is a function of.
enum class TermDomain {
  kVehicle,  ///< The state of the vehicle the term acts on (body places only).
  kContact,  ///< The contact (any place but the tire laws).
  kAxle,     ///< The slip of one axle and its load (tire-law places only).
};

/// "bullet", "target" or "contact".
std::string_view PlaceBody(TermPlace place);
/// "x", "y", "yaw", "normal", "tangential", "friction", "tires" or "roll".
std::string_view PlaceDirection(TermPlace place);
/// The [effects] key, e.g. "term_target_x".
std::string PlaceKey(TermPlace place);
/// "N", "N m", or "-" for the friction scale.
std::string_view PlaceUnit(TermPlace place);
/// True for the places whose terms modify a law (the friction coefficient, the tires).
bool IsLawPlace(TermPlace place);
/// The tire-law place of vehicle 0 (bullet) or 1 (target).
TermPlace TirePlace(int vehicle);
/// True for the roll-moment places (they act only in a model with body roll).
bool IsRollPlace(TermPlace place);

/// One feature of the library.
struct TermFeature {
  std::string_view name;  ///< As written in a scene, e.g. "fn*vs".
  std::string_view unit;  ///< SI unit of the feature, "-" for none.
  TermDomain domain;
  std::string_view meaning;
};

/// The feature library, in a fixed order (the index is the feature's id).
const std::vector<TermFeature>& TermFeatures();
/// Index of `name` in TermFeatures(), or -1.
int FindTermFeature(std::string_view name);
/// True when `feature` may act at `place` (its domain fits the place).
bool FeatureAllowed(TermPlace place, int feature);
/// Unit of a coefficient on `feature` at `place`, e.g. "N/(m/s)".
std::string CoefficientUnit(TermPlace place, int feature);

struct GenericTerm {
  TermPlace place = TermPlace::kTargetX;
  int feature = 0;           ///< Index into TermFeatures().
  double coefficient = 0.0;  ///< [CoefficientUnit]
};

/// Parses the text of one [effects] term key ("c*feature + c*feature ..."; an empty string has no
/// terms). Throws InputError naming `where`, the text and what was expected.
std::vector<GenericTerm> ParseTerms(TermPlace place, const std::string& text,
                                    const std::string& where);
/// The text of the terms of one place (the inverse of ParseTerms).
std::string FormatTerms(const std::vector<GenericTerm>& terms, TermPlace place);

}  // namespace sideswipe::core
