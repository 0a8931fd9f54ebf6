// The synth subcommand (see synth_command.h).
#include "cli/synth_command.h"

#include <iostream>

#include "cli/output_request.h"
#include "cli/scene_run.h"
#include "core/errors.h"
#include "core/output_file.h"
#include "core/scenario_loader.h"
#include "diagnose/synthetic_data.h"
#include "models/model_kind.h"

namespace sideswipe::cli {

int RunSynth(const SynthCommandOptions& options) {
  const core::Scenario scenario = core::LoadScenario(options.scene, options.sets);
  diagnose::SynthOptions o;
  o.effect = options.effect;
  o.seed = options.seed;
  o.noise_scale = options.noise_scale;
  o.offset = !options.no_offset;
  o.model = models::ParseModelKind(options.model, "--model");
  for (const std::string& p : options.params) {
    const std::size_t eq = p.find('=');
    double value = 0.0;
    std::size_t used = 0;
    try {
      if (eq != std::string::npos) value = std::stod(p.substr(eq + 1), &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (eq == std::string::npos || eq == 0 || used == 0 || eq + 1 + used != p.size()) {
      throw core::InputError("--param " + p, "\"" + p + "\"", "name=number, e.g. fs_hz=2");
    }
    o.params.push_back({p.substr(0, eq), value});
  }
  if (!(o.noise_scale >= 0.0)) {
    throw core::InputError("--noise-scale", std::to_string(o.noise_scale), "a value >= 0");
  }
  core::OutputFile file(options.out,
                        OutputRequestFor("synth", options.force, ScenarioInputs(scenario)));
  file.Write(diagnose::MakeSyntheticCsv(scenario, o));
  file.Commit();
  std::cout << Format("%s: wrote %s (effect %s, seed %llu)\n", scenario.id.c_str(),
                      options.out.c_str(), options.effect.c_str(),
                      static_cast<unsigned long long>(options.seed));
  return 0;
}

}  // namespace sideswipe::cli
