// Benchmark figures from Google Benchmark JSON (see benchmark_results.h).
#include "report/benchmark_results.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/csv_table.h"
#include "core/errors.h"
#include "core/text_format.h"

namespace sideswipe::report {
namespace {

namespace fs = std::filesystem;
using core::CsvNumber;
using core::CsvQuoted;

/// Keys of a benchmark entry that are not user counters.
constexpr const char* kStandardKeys[] = {"name",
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

void ReadFile(const fs::path& path, BenchmarkResults& out) {
  std::ifstream in(path);
  if (!in) throw core::InputError(path.string() + ": cannot open the benchmark results file");
  const nlohmann::json report = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
  if (report.is_discarded() || !report.is_object() || !report.contains("benchmarks") ||
      !report["benchmarks"].is_array()) {
    throw core::InputError(path.string(), "its contents",
                           "Google Benchmark JSON output with a \"benchmarks\" array "
                           "(--benchmark_out_format=json)");
  }
  std::string program = path.stem().string();
  if (report.contains("context") && report["context"].is_object()) {
    const nlohmann::json& c = report["context"];
    const std::string executable = c.value("executable", std::string());
    if (!executable.empty()) program = fs::path(executable).filename().string();
    out.num_cpus = std::max(out.num_cpus, c.value("num_cpus", 0));
    if (c.contains("load_avg") && c["load_avg"].is_array() && !c["load_avg"].empty() &&
        c["load_avg"][0].is_number()) {
      out.load_avg = core::Format("%.2f", c["load_avg"][0].get<double>());
    }
    out.date = c.value("date", out.date);
  }
  for (const auto& b : report["benchmarks"]) {
    const std::string run_type = b.value("run_type", "iteration");
    const bool has_aggregates = b.contains("repetitions") && b.value("repetitions", 1) > 1;
    if (has_aggregates && (run_type != "aggregate" || b.value("aggregate_name", "") != "median")) {
      continue;
    }
    BenchmarkFigure f;
    f.program = program;
    f.name = b.value("run_name", b.value("name", std::string("?")));
    f.real_time = b.value("real_time", 0.0);
    f.cpu_time = b.value("cpu_time", 0.0);
    f.unit = b.value("time_unit", std::string("ns"));
    std::ostringstream counters;
    for (const auto& item : b.items()) {
      // Not a structured binding: clang 14 (the fuzz preset) cannot capture one in the lambda.
      const std::string key = item.key();
      const auto& value = item.value();
      const bool standard =
          std::find_if(std::begin(kStandardKeys), std::end(kStandardKeys),
                       [&](const char* k) { return key == k; }) != std::end(kStandardKeys);
      if (standard || !value.is_number()) continue;
      if (counters.tellp() > 0) counters << ", ";
      counters << key << "=" << core::Format("%.4g", value.get<double>());
    }
    f.counters = counters.str();
    out.figures.push_back(std::move(f));
  }
}

}  // namespace

BenchmarkResults LoadBenchmarkResults(const std::string& file_or_dir) {
  BenchmarkResults out;
  out.source = file_or_dir;
  std::error_code ec;
  if (fs::is_directory(file_or_dir, ec)) {
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(file_or_dir, ec)) {
      if (entry.is_regular_file() && entry.path().extension() == ".json") {
        files.push_back(entry.path());
      }
    }
    if (files.empty()) {
      throw core::InputError("--benchmarks", "'" + file_or_dir + "'",
                             "a Google Benchmark JSON file or a folder of them (*.json)");
    }
    std::sort(files.begin(), files.end());
    for (const fs::path& f : files) ReadFile(f, out);
  } else if (fs::is_regular_file(file_or_dir, ec)) {
    ReadFile(file_or_dir, out);
  } else {
    throw core::InputError("--benchmarks", "'" + file_or_dir + "'",
                           "an existing Google Benchmark JSON file or folder of them");
  }
  return out;
}

std::string BenchmarksCsv(const BenchmarkResults& results) {
  const core::CsvTable<BenchmarkFigure> table({
      {"program", [](const BenchmarkFigure& f) { return f.program; }},
      {"benchmark", [](const BenchmarkFigure& f) { return CsvQuoted(f.name); }},
      {"real_time", [](const BenchmarkFigure& f) { return CsvNumber(f.real_time); }},
      {"cpu_time", [](const BenchmarkFigure& f) { return CsvNumber(f.cpu_time); }},
      {"time_unit", [](const BenchmarkFigure& f) { return f.unit; }},
      {"counters", [](const BenchmarkFigure& f) { return CsvQuoted(f.counters); }},
  });
  return table.Text(results.figures);
}

}  // namespace sideswipe::report
