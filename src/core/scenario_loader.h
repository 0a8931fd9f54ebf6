// Loads a scene TOML file (README "Scene format") and the two vehicle files it names into an
// immutable, validated Scenario in SI units. Keys are read through the schema of scene_schema.h;
// every error is an InputError naming the file, key, value and what was expected. The only file
// of the rig that includes toml++.
#pragma once

#include <string>
#include <vector>

#include "core/scenario.h"
#include "core/vehicle.h"

namespace sideswipe::core {

/// Loads the scene at `path`. Each of `overrides` is "section.key=value" (the `--set` option):
/// the value is read as a TOML value (number, bool, array, quoted or bare string) and replaces
/// that quantity whatever unit the file used; `bullet.mass_kg=1600` overrides the vehicle file.
/// Throws InputError on any invalid input.
Scenario LoadScenario(const std::string& path, const std::vector<std::string>& overrides = {});

/// Loads and validates one vehicle file on its own.
VehicleParams LoadVehicle(const std::string& path);

}  // namespace sideswipe::core
