// `sideswipe vehicle new --mass-kg M --length-m L --width-m W --wheelbase-m WB [--height-m H]
// [--front-weight-fraction F] [--cg-height-m Z] [--track-m T] [--front-overhang-m O]
// [--wheel-radius-m R] [--name TEXT] [--source TEXT] [--rules FILE] --out FILE.toml`: a vehicle
// file from a spec sheet, every value not given estimated by the rules of
// data/vehicles/estimation_rules.toml and marked `estimate` with its rule (docs/case.md).
#pragma once

#include <optional>
#include <string>

namespace sideswipe::cli {

struct VehicleNewOptions {
  std::string name = "unnamed vehicle";
  std::string source = "given on the command line";  ///< Source of the given values.
  double mass_kg = 0.0, length_m = 0.0, width_m = 0.0, wheelbase_m = 0.0;  ///< Required.
  std::optional<double> height_m, front_weight_fraction, cg_height_m, track_m, front_overhang_m,
      wheel_radius_m;
  std::string rules = "data/vehicles/estimation_rules.toml";
  std::string out;
  bool force = false;  ///< --force: replace what sideswipe did not write (docs/outputs.md).
};

/// The vehicle file's text (throws InputError naming the flag for a value out of range).
std::string VehicleFileText(const VehicleNewOptions& options);

/// Runs the subcommand; returns the exit code.
int RunVehicleNew(const VehicleNewOptions& options);

}  // namespace sideswipe::cli
