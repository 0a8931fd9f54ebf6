// `sideswipe synth SCENE [--effect NAME] [--param name=value ...] [--model KIND] [--seed N]
// [--noise-scale X] [--no-offset] [--set path=value ...] --out FILE.csv`: measured-like data from
// a model (spring, smac or scene3d) with an effect switched on (a library effect, or a truth
// effect outside the library: braked_target, cornering_tires, speed_friction), noise, a constant
// offset and the 40 Hz filter, in the docs/measured-data.md CSV format (diagnose/synthetic_data.h).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace sideswipe::cli {

struct SynthCommandOptions {
  std::string scene;                ///< Scene TOML file.
  std::string effect = "none";      ///< Effect name or "none".
  std::vector<std::string> params;  ///< name=value, docs/measured-data.md names.
  std::uint64_t seed = 1;           ///< Noise and offset seed.
  double noise_scale = 1.0;         ///< Multiplies the default noise [-].
  bool no_offset = false;           ///< Leave the offsets out.
  std::vector<std::string> sets;    ///< --set overrides.
  std::string out;                  ///< Output CSV.
  bool force = false;  ///< --force: replace what sideswipe did not write (docs/outputs.md).
  std::string model = "spring";  ///< Model that makes the data: spring, smac, scene3d.
};

/// Runs the subcommand; returns 0. Throws InputError for a bad effect or parameter.
int RunSynth(const SynthCommandOptions& options);

}  // namespace sideswipe::cli
