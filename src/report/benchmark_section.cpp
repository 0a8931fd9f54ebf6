// The benchmark section (see benchmark_section.h).
#include "report/benchmark_section.h"

#include "core/atomic_file.h"
#include "core/text_format.h"

namespace sideswipe::report {
namespace {

using core::Format;

/// Targets the issues set, by benchmark name prefix (the only benchmark names written here).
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
    {"BM_Scene3dO3", "<= 50 ms (3-D scene issue)"},
    {"BM_RenderFrame1280x720", ">= 150 frames/s (renderer issue)"},
    {"BM_Mp4Of1p5sAt60fps", "<= 10 s (renderer issue)"},
};

}  // namespace

std::string BenchmarkTarget(const std::string& name) {
  for (const Target& t : kTargets) {
    if (name.rfind(t.prefix, 0) == 0) return t.text;
  }
  return "-";
}

void AppendBenchmarkSection(const ReportInput& input, std::string& md) {
  md += "## Benchmarks\n\n";
  const BenchmarkResults& b = input.benchmarks;
  if (b.figures.empty()) {
    md +=
        "Not in this report: `scripts/run` runs the Google Benchmark programs of `bench/` with "
        "their JSON output into `results/bench/` and passes it as `sideswipe reproduce "
        "--benchmarks results/bench`, which tabulates it here.\n\n";
    return;
  }
  md += "Measured by the benchmark programs themselves (Google Benchmark JSON, `" + b.source +
        "`)" + (b.date.empty() ? std::string() : ", " + b.date) +
        Format(", on %d CPUs, load average %s when the last program started", b.num_cpus,
               b.load_avg.empty() ? "unknown" : b.load_avg.c_str()) +
        " (other work on the machine inflates wall times; CPU times are steadier). Median of the "
        "repetitions where a benchmark repeats.\n\n";
  md += "| program | benchmark | wall | CPU | target | counters |\n|---|---|---|---|---|---|\n";
  for (const BenchmarkFigure& f : b.figures) {
    md += "| " + f.program + " | `" + f.name + "` | " +
          Format("%.4g %s", f.real_time, f.unit.c_str()) + " | " +
          Format("%.4g %s", f.cpu_time, f.unit.c_str()) + " | " + BenchmarkTarget(f.name) + " | " +
          (f.counters.empty() ? "-" : f.counters) + " |\n";
  }
  md += "\n";
}

std::vector<std::string> WriteBenchmarkFiles(const ReportInput& input,
                                             const std::filesystem::path& out) {
  if (!input.benchmarks.figures.empty()) {
    core::WriteFileAtomically(out / "benchmarks.csv", BenchmarksCsv(input.benchmarks));
  }
  return {};
}

}  // namespace sideswipe::report
