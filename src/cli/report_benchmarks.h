// The benchmark section of the reproduce report: runs the Google Benchmark programs of a build
// (bench_*) on the machine that writes the report, and tabulates each benchmark's time against the
// target its issue set. Figures are measured then and there, never copied in.
#pragma once

#include <string>
#include <vector>

namespace sideswipe::cli {

struct ReproduceResults;

/// One measured benchmark.
struct BenchmarkFigure {
  std::string program;   ///< e.g. "bench_planar_model_bench".
  std::string name;      ///< Benchmark name as Google Benchmark reports it.
  double real_time = 0;  ///< Median (or single) wall time, in `unit`.
  double cpu_time = 0;   ///< Its CPU time, in `unit`.
  std::string unit;      ///< "us", "ms", "s", ...
  std::string counters;  ///< User counters, "name=value" joined by ", ".
};

/// Runs every bench_* program in `bench_dir` (JSON output), returns their figures; progress on
/// stderr. Throws InputError when the folder holds no benchmark program.
std::vector<BenchmarkFigure> RunBenchmarks(const std::string& bench_dir);

/// Appends the section (a note when benchmarks were not run).
void AppendBenchmarkSection(const ReproduceResults& results, std::string& markdown);

}  // namespace sideswipe::cli
