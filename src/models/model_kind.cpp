// Model names (see model_kind.h).
#include "models/model_kind.h"

#include <sstream>

#include "core/errors.h"

namespace sideswipe::models {

const std::vector<ModelKind>& AllModelKinds() {
  static const std::vector<ModelKind> kinds = {ModelKind::kSpring, ModelKind::kSmac,
                                               ModelKind::kScene3d, ModelKind::kImpulse};
  return kinds;
}

std::string ModelName(ModelKind kind) {
  switch (kind) {
    case ModelKind::kSpring:
      return "spring";
    case ModelKind::kSmac:
      return "smac";
    case ModelKind::kScene3d:
      return "scene3d";
    case ModelKind::kImpulse:
      return "impulse";
  }
  return "unknown";
}

ModelKind ParseModelKind(const std::string& name, const std::string& where) {
  for (ModelKind kind : AllModelKinds()) {
    if (ModelName(kind) == name) return kind;
  }
  if (name == "bullet") {
    throw core::InputError(where, "\"bullet\"",
                           "spring, smac, scene3d or impulse (the Bullet 3-D scene is `scene3d`; "
                           "\"bullet\" is the striking vehicle)");
  }
  throw core::InputError(where, "\"" + name + "\"", "spring, smac, scene3d or impulse");
}

std::vector<ModelKind> ParseModelKinds(const std::string& names, const std::string& where) {
  std::vector<ModelKind> kinds;
  std::stringstream in(names);
  std::string name;
  while (std::getline(in, name, ',')) {
    if (name.empty()) continue;
    kinds.push_back(ParseModelKind(name, where));
  }
  if (kinds.empty()) {
    throw core::InputError(where, "\"" + names + "\"",
                           "a comma-separated list of spring, smac, "
                           "scene3d, impulse");
  }
  return kinds;
}

}  // namespace sideswipe::models
