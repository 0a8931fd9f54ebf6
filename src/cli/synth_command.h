// `sideswipe synth SCENE [--effect NAME] [--param name=value ...] [--seed N] [--noise-scale X]
// [--no-offset] [--set path=value ...] --out FILE.csv`: measured-like data from the model with
// an effect switched on, noise, a constant offset and the 40 Hz filter, in the measured-data.md
// CSV format (diagnose/synthetic_data.h).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace sideswipe::cli {

struct SynthCommandOptions {
  std::string scene;                ///< Scene TOML file.
  std::string effect = "none";      ///< Effect name or "none".
  std::vector<std::string> params;  ///< name=value, measured-data.md names.
  std::uint64_t seed = 1;           ///< Noise and offset seed.
  double noise_scale = 1.0;         ///< Multiplies the default noise [-].
  bool no_offset = false;           ///< Leave the offsets out.
  std::vector<std::string> sets;    ///< --set overrides.
  std::string out;                  ///< Output CSV.
};

/// Runs the subcommand; returns 0. Throws InputError for a bad effect or parameter.
int RunSynth(const SynthCommandOptions& options);

}  // namespace sideswipe::cli
