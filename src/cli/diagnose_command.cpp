// The diagnose subcommand (see diagnose_command.h).
#include "cli/diagnose_command.h"

#include <chrono>
#include <filesystem>
#include <iostream>

#include "cli/output_request.h"
#include "cli/scene_run.h"
#include "core/errors.h"
#include "core/output_folder.h"
#include "diagnose/diagnosis.h"
#include "models/model_kind.h"
#include "report/diagnosis_files.h"

namespace sideswipe::cli {

int RunDiagnose(const DiagnoseCommandOptions& options) {
  if (options.max_rounds < 1) {
    throw core::InputError("--max-rounds", std::to_string(options.max_rounds), "at least 1");
  }
  const diagnose::MeasuredCase measured =
      diagnose::LoadMeasuredCase(options.scene, options.measured, options.sets);
  if (measured.series) {
    for (const std::string& w : measured.series->warnings) {
      std::cerr << "sideswipe: warning: " << w << "\n";
    }
  }
  diagnose::DiagnoseOptions o;
  o.max_rounds = options.max_rounds;
  o.parallel = !options.serial;
  o.model = models::ParseModelKind(options.model, "--model");
  o.discover = !options.no_discovery;
  const auto started = std::chrono::steady_clock::now();
  o.progress = [&](const std::string& stage, int model_runs) {
    const double elapsed_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    std::cerr << Format("diagnose %s: %s (%d model runs, %.1f s)\n", measured.scenario.id.c_str(),
                        stage.c_str(), model_runs, elapsed_s);
  };
  std::vector<diagnose::MeasuredCase> second;
  for (const std::string& pair : options.carry_over) {
    const std::size_t colon = pair.rfind(':');
    if (colon == std::string::npos || colon == 0 || colon + 1 == pair.size()) {
      throw core::InputError("--carry-over " + pair, "\"" + pair + "\"",
                             "SCENE:CSV, a scene and its measured time series");
    }
    second.push_back(
        diagnose::LoadMeasuredCase(pair.substr(0, colon), pair.substr(colon + 1), options.sets));
  }
  std::vector<std::filesystem::path> inputs = ScenarioInputs(measured.scenario);
  inputs.push_back(options.measured);
  for (const std::string& pair : options.carry_over) {
    const std::size_t colon = pair.rfind(':');
    inputs.push_back(pair.substr(0, colon));
    inputs.push_back(pair.substr(colon + 1));
  }
  const std::filesystem::path dir =
      options.out_dir.empty() ? std::filesystem::path("out") / measured.scenario.id / "diagnose"
                              : std::filesystem::path(options.out_dir);
  core::OutputFolder folder(dir, OutputRequestFor("diagnose", options.force, inputs));
  const diagnose::DiagnosisResult r = diagnose::Diagnose(measured, o, second);
  const std::string problems = report::WriteDiagnosis(r, folder.staging().string());
  folder.Commit();
  if (!problems.empty()) std::cerr << "sideswipe: warning: " << problems;
  std::cout << Format(
      "%s: effect %s, gap %.4f -> %.4f (library) -> %.4f (final) (%s, model %s; "
      "%d model runs, %.1f s)\n",
      r.case_id.c_str(), r.effect.c_str(), r.gap_before, r.gap_library, r.gap_after, r.mode.c_str(),
      r.model_kind.c_str(), r.model_runs, r.seconds);
  for (std::size_t i = 0; i < r.library_effects.size() && i < r.library_stand_ins.size(); ++i) {
    if (r.library_stand_ins[i].empty()) continue;
    std::cout << "  library effect " << r.library_effects[i] << ": " << r.library_stand_ins[i]
              << "\n";
  }
  std::cout << "  after the library: " << report::VerdictText(r.adequacy_library) << "\n";
  for (const diagnose::Discovered& d : r.discovered) {
    std::string terms;
    for (const diagnose::DiscoveredTerm& t : d.terms) {
      terms += Format("%s%+.4g %s * %s", terms.empty() ? "" : " ", t.coefficient, t.unit.c_str(),
                      t.name.c_str());
    }
    std::cout << Format("  discovered on the %s (%s): %s; gap %.4f -> %.4f\n    %s\n",
                        d.acts_on.c_str(), d.direction.c_str(), terms.c_str(), d.gap_before,
                        d.gap_after, d.interpretation.c_str());
  }
  if (r.discovery.tried && r.discovered.empty()) {
    std::cout << "  discovery: nothing accepted (" << r.discovery.reason << ")\n";
  }
  if (r.discovery.tried) std::cout << "  carry-over: " << r.discovery.carry_over << "\n";
  std::cout << "  final model: " << report::VerdictText(r.adequacy) << "\n";
  for (const std::string& w : r.warnings) std::cerr << "sideswipe: warning: " << w << "\n";
  const std::string shown = dir.string();
  std::cout << Format("  wrote %s/diagnosis.json, %s/REPORT.md and %s/final_scene.toml\n",
                      shown.c_str(), shown.c_str(), shown.c_str());
  return 0;
}

}  // namespace sideswipe::cli
