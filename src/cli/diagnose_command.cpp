// The diagnose subcommand (see diagnose_command.h).
#include "cli/diagnose_command.h"

#include <iostream>

#include "cli/scene_run.h"
#include "core/errors.h"
#include "diagnose/diagnosis.h"
#include "diagnose/diagnosis_report.h"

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
  const diagnose::DiagnosisResult r = diagnose::Diagnose(measured, o);
  const std::string problems = diagnose::WriteDiagnosis(r, options.out_dir);
  if (!problems.empty()) std::cerr << "sideswipe: warning: " << problems;
  std::cout << Format("%s: effect %s, gap %.4f -> %.4f (%s; %d model runs, %.1f s)\n",
                      r.case_id.c_str(), r.effect.c_str(), r.gap_before, r.gap_after,
                      r.mode.c_str(), r.model_runs, r.seconds);
  std::cout << Format("  wrote %s/diagnosis.json and %s/REPORT.md\n", options.out_dir.c_str(),
                      options.out_dir.c_str());
  return 0;
}

}  // namespace sideswipe::cli
