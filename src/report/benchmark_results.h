// The benchmark figures of the report, read from the Google Benchmark programs' own JSON output
// (`bench_X --benchmark_out=FILE --benchmark_out_format=json`, which `scripts/run` writes to
// results/bench/<program>.json). The program's name is read from the file (its context's
// executable), never assumed. Repeated benchmarks: the median aggregate; others: their one entry.
#pragma once

#include <string>
#include <vector>

namespace sideswipe::report {

/// One measured benchmark.
struct BenchmarkFigure {
  std::string program;   ///< e.g. "bench_planar_model_bench".
  std::string name;      ///< Benchmark name as Google Benchmark reports it.
  double real_time = 0;  ///< Median (or single) wall time, in `unit`.
  double cpu_time = 0;   ///< Its CPU time, in `unit`.
  std::string unit;      ///< "us", "ms", "s", ...
  std::string counters;  ///< User counters, "name=value" joined by ", ".
};

struct BenchmarkResults {
  std::string source;                    ///< File or folder read ("" when none).
  std::vector<BenchmarkFigure> figures;  ///< In file order, programs sorted by file name.
  int num_cpus = 0;                      ///< From the files' context (largest seen).
  std::string load_avg;                  ///< 1-minute load average of the last file read.
  std::string date;                      ///< Date of the last file read.
};

/// Reads one JSON file, or every *.json file of a folder (sorted). Throws InputError naming the
/// file when it is missing, holds no JSON, or has no "benchmarks" array.
BenchmarkResults LoadBenchmarkResults(const std::string& file_or_dir);

/// benchmarks.csv: program, benchmark, real_time, cpu_time, time_unit, counters.
std::string BenchmarksCsv(const BenchmarkResults& results);

}  // namespace sideswipe::report
