// The [bullet.driver] and [target.driver] sections of a scene (docs/driver-inputs.md): the keys of
// the "driver" rows of scene_schema.cpp, each number key also as a table when `_table` follows its
// unit (`brake_g_table = [[0.0, 0.1], [0.5, 0.3]]`: time in s, then the value in that unit), and
// the --set overrides `bullet.driver.<key>=<value>`.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "core/driver_inputs.h"
#include "core/scenario.h"

namespace sideswipe::core {

/// True for a --set path of a driver section ("bullet.driver.brake_g"): the scene loader leaves
/// those to LoadDriverInputs.
bool IsDriverPath(std::string_view path);

/// Reads the driver section of `vehicle` ("bullet" or "target") from scene `scene_path` with the
/// --set `overrides` that address it. `tire_mu` bounds the braking demand. Throws InputError
/// naming the file (or --set), the key, the value and what was expected.
DriverInputs LoadDriverInputs(const std::string& scene_path, std::string_view vehicle,
                              const std::vector<std::string>& overrides, double tire_mu);

/// Both vehicles' driver sections into `scenario` (its tires.mu already read).
void LoadDriverSections(const std::string& scene_path, const std::vector<std::string>& overrides,
                        Scenario& scenario);

}  // namespace sideswipe::core
