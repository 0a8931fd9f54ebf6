// The models the rig can run one collision with, by the names the user types (`--model`,
// `--models`, `compare`): the paper's planar spring contact, the EDSMAC-style crush contact on the
// same planar dynamics, the Bullet 3-D scene, and an instantaneous impulse (the comparison model)
// (docs/architecture.md "The one entry point").
#pragma once

#include <string>
#include <vector>

namespace sideswipe::models {

enum class ModelKind {
  kSpring,   ///< Paper's planar model, spring contact (analytic/planar_model.h).
  kSmac,     ///< Planar dynamics, EDSMAC-style crush contact (analytic/smac_contact.h).
  kScene3d,  ///< Bullet 3-D scene of two box vehicles on suspensions (scenes/).
  kImpulse,  ///< One impulse at first contact, then the tires (analytic/impulse_model.h).
};

/// Every kind, in the order the report and `compare` list them.
const std::vector<ModelKind>& AllModelKinds();

/// The user's name of `kind`: "spring", "smac", "scene3d", "impulse" (also Trajectory::model).
std::string ModelName(ModelKind kind);

/// Parses a user's model name. Throws core::InputError naming `where` (the option or key), the
/// value and the accepted names; "bullet" gets a message that suggests "scene3d" (the striking
/// vehicle is the bullet, the engine's model is scene3d).
ModelKind ParseModelKind(const std::string& name, const std::string& where = "--model");

/// Parses a comma-separated list ("spring,smac,scene3d"), each name as ParseModelKind.
std::vector<ModelKind> ParseModelKinds(const std::string& names,
                                       const std::string& where = "--models");

}  // namespace sideswipe::models
