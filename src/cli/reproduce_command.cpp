// The reproduce subcommand (see reproduce_command.h). All scenes are loaded and validated first,
// so a bad file stops the command before any output is written.
#include "cli/reproduce_command.h"

#include <algorithm>
#include <filesystem>
#include <iostream>

#include "cli/reproduce_report.h"
#include "cli/reproduce_studies.h"
#include "cli/scene_run.h"
#include "core/atomic_file.h"
#include "core/errors.h"
#include "core/scenario_loader.h"
#include "models/model_run.h"

namespace sideswipe::cli {

int RunReproduce(const ReproduceOptions& options) {
  namespace fs = std::filesystem;
  const fs::path tests_dir = fs::path(options.data_dir) / "tests";
  std::error_code ec;
  if (!fs::is_directory(tests_dir, ec)) {
    throw core::InputError("--data " + options.data_dir, "\"" + options.data_dir + "\"",
                           "a data folder with a tests/ folder of scene files");
  }
  std::vector<fs::path> scene_files;
  for (const fs::directory_entry& entry : fs::directory_iterator(tests_dir)) {
    if (entry.is_regular_file() && entry.path().extension() == ".toml") {
      scene_files.push_back(entry.path());
    }
  }
  std::sort(scene_files.begin(), scene_files.end());
  if (scene_files.empty()) {
    throw core::InputError(tests_dir.string() + ": no scene files (*.toml)");
  }
  std::vector<core::Scenario> scenarios;
  for (const fs::path& file : scene_files) {
    scenarios.push_back(core::LoadScenario(file.string(), options.sets));
  }

  if (!options.bench_dir.empty() && !fs::is_directory(options.bench_dir, ec)) {
    throw core::InputError("--bench-dir", "'" + options.bench_dir + "'",
                           "an existing build folder holding bench_* programs");
  }

  ReproduceResults results;
  results.version = Version();
  results.data_dir = options.data_dir;
  results.out_dir = options.out_dir;
  const fs::path out(options.out_dir);
  fs::create_directories(out, ec);
  if (ec) throw core::InputError(out.string() + ": cannot create folder (" + ec.message() + ")");
  for (std::size_t i = 0; i < scenarios.size(); ++i) {
    const core::Scenario& scenario = scenarios[i];
    std::cerr << "[" << i + 1 << "/" << scenarios.size() << "] " << scenario.id << " ("
              << scene_files[i].string() << ")\n";
    try {
      SceneRun run = RunScene(scenario, models::ModelKind::kSpring);
      // results/ keeps each test's summary; its 1 kHz time history (2 MB a test) comes from
      // `sideswipe simulate data/tests/<id>.toml`, and its plots from the report's sections.
      WriteRunOutputs(out / scenario.id, run, /*with_timeseries=*/false);
      results.runs.push_back(std::move(run));
    } catch (const core::ModelError& e) {
      std::cerr << "  " << scenario.id << " failed: " << e.what() << "\n";
      results.failures.emplace_back(scenario.id, e.what());
    }
  }
  RunReproduceStudies(scenarios, out, results);
  if (!options.bench_dir.empty()) {
    std::cerr << "benchmarks (" << options.bench_dir << ")\n";
    results.benchmarks = RunBenchmarks(options.bench_dir);
    std::string csv = "program,benchmark,real_time,cpu_time,time_unit,counters\n";
    for (const BenchmarkFigure& f : results.benchmarks) {
      csv += f.program + ",\"" + f.name + "\"," + Format("%.6g,%.6g,", f.real_time, f.cpu_time) +
             f.unit + ",\"" + f.counters + "\"\n";
    }
    core::WriteFileAtomically(out / "benchmarks.csv", csv);
  }
  core::WriteFileAtomically(out / "REPORT.md", BuildReport(results));
  core::WriteFileAtomically(out / "summary_table.csv", SummaryTableCsv(results));
  std::cerr << "wrote " << (out / "REPORT.md").string() << ", "
            << (out / "summary_table.csv").string() << "\n";
  return results.failures.empty() ? 0 : 3;
}

}  // namespace sideswipe::cli
