// Benchmark section of the reproduce report: see report_benchmarks.h.
#include "cli/report_benchmarks.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "cli/reproduce_report.h"
#include "cli/scene_run.h"
#include "core/errors.h"

namespace sideswipe::cli {
namespace {

namespace fs = std::filesystem;

/// Targets the issues set, by benchmark name prefix.
struct Target {
  const char* prefix;
  const char* text;
};
constexpr Target kTargets[] = {
    {"BM_PlanarO3To3s", "<= 250 us (planar model issue)"},
    {"BM_TuneO3", "<= 10 ms (studies issue)"},
    {"BM_Sweep26AnglesO3", "<= 0.3 s (studies issue)"},
    {"BM_Reconstruct10kSamples2Threads", "<= 20 s (studies issue)"},
    {"BM_ReproduceWithoutRenders", "<= 60 s (studies issue)"},
    {"BM_SmacO3", "<= 5 ms (crush model issue)"},
    {"BM_BulletSceneO3", "<= 50 ms (3-D scene issue)"},
    {"BM_RenderFrame1280x720", ">= 150 frames/s (renderer issue)"},
    {"BM_Mp4Of1p5sAt60fps", "<= 10 s (renderer issue)"},
};

std::string TargetOf(const std::string& name) {
  for (const Target& t : kTargets) {
    if (name.rfind(t.prefix, 0) == 0) return t.text;
  }
  return "-";
}

std::string Quote(const std::string& s) { return "'" + s + "'"; }

std::string LoadAverage() {
  std::ifstream in("/proc/loadavg");
  std::string one;
  in >> one;
  return one.empty() ? "unknown" : one;
}

}  // namespace

std::vector<BenchmarkFigure> RunBenchmarks(const std::string& bench_dir) {
  std::vector<fs::path> programs;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(bench_dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("bench_", 0) == 0 && entry.is_regular_file()) programs.push_back(entry.path());
  }
  if (ec || programs.empty()) {
    throw core::InputError("--bench-dir", Quote(bench_dir),
                           "a build folder holding bench_* programs (e.g. build/release)");
  }
  std::sort(programs.begin(), programs.end());
  std::vector<BenchmarkFigure> figures;
  const fs::path json_path = fs::temp_directory_path() / "sideswipe_benchmark.json";
  for (const fs::path& program : programs) {
    std::cerr << "  benchmark " << program.filename().string() << "\n";
    const std::string command = Quote(program.string()) +
                                " --benchmark_out=" + Quote(json_path.string()) +
                                " --benchmark_out_format=json >/dev/null 2>&1";
    if (std::system(command.c_str()) != 0) {
      figures.push_back({program.filename().string(), "(failed to run)", 0, 0, "", ""});
      continue;
    }
    std::ifstream in(json_path);
    const nlohmann::json report = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
    if (report.is_discarded() || !report.contains("benchmarks")) continue;
    // Repeated benchmarks: keep the median aggregate; others: their single entry.
    for (const auto& b : report["benchmarks"]) {
      const std::string run_type = b.value("run_type", "iteration");
      const bool has_aggregates = b.contains("repetitions") && b.value("repetitions", 1) > 1;
      if (has_aggregates && (run_type != "aggregate" || b.value("aggregate_name", "") != "median"))
        continue;
      BenchmarkFigure f;
      f.program = program.filename().string();
      f.name = b.value("run_name", b.value("name", std::string("?")));
      f.real_time = b.value("real_time", 0.0);
      f.cpu_time = b.value("cpu_time", 0.0);
      f.unit = b.value("time_unit", std::string("ns"));
      static const char* kStandard[] = {"name",
                                        "family_index",
                                        "per_family_instance_index",
                                        "run_name",
                                        "run_type",
                                        "repetitions",
                                        "repetition_index",
                                        "threads",
                                        "iterations",
                                        "real_time",
                                        "cpu_time",
                                        "time_unit",
                                        "aggregate_name",
                                        "aggregate_unit"};
      std::ostringstream counters;
      for (const auto& [key, value] : b.items()) {
        bool standard = false;
        for (const char* s : kStandard) standard = standard || key == s;
        if (standard || !value.is_number()) continue;
        if (counters.tellp() > 0) counters << ", ";
        counters << key << "=" << Format("%.4g", value.get<double>());
      }
      f.counters = counters.str();
      figures.push_back(std::move(f));
    }
  }
  fs::remove(json_path, ec);
  return figures;
}

void AppendBenchmarkSection(const ReproduceResults& results, std::string& md) {
  md += "## Benchmarks\n\n";
  if (results.benchmarks.empty()) {
    md +=
        "Not run in this report: `sideswipe reproduce --bench-dir build/release` (as `scripts/run` "
        "does) runs the Google Benchmark programs of `bench/` and tabulates them here.\n\n";
    return;
  }
  md += Format(
      "Measured while this report was written, on %u hardware threads, load average %s at the "
      "end (other work on the machine inflates wall times; CPU times are steadier). Median of the "
      "repetitions where a benchmark repeats.\n\n",
      std::thread::hardware_concurrency(), LoadAverage().c_str());
  md += "| program | benchmark | wall | CPU | target | counters |\n|---|---|---|---|---|---|\n";
  for (const BenchmarkFigure& f : results.benchmarks) {
    md += "| " + f.program + " | `" + f.name + "` | " +
          Format("%.4g %s", f.real_time, f.unit.c_str()) + " | " +
          Format("%.4g %s", f.cpu_time, f.unit.c_str()) + " | " + TargetOf(f.name) + " | " +
          (f.counters.empty() ? "-" : f.counters) + " |\n";
  }
  md += "\n";
}

}  // namespace sideswipe::cli
