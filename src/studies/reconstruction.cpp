// Monte Carlo reconstruction (see reconstruction.h).
#include "studies/reconstruction.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <limits>
#include <mutex>
#include <random>
#include <thread>

#include "core/csv_table.h"
#include "core/errors.h"
#include "core/trajectory.h"
#include "core/trajectory_summary.h"
#include "studies/study_run.h"

namespace sideswipe::studies {
namespace {

using core::units::kDeg_rad;
using core::units::kG_mps2;
using core::units::kKph_mps;
using core::units::kLbfPerIn_N_per_m;

/// SplitMix64 finaliser (Steele, Lea & Flood 2014): a bijective 64-bit mix.
std::uint64_t SplitMix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

/// Uniform in [lo, hi) from the top 53 bits: the same on every standard library.
double Uniform(std::mt19937_64& rng, double lo, double hi) {
  const double u = static_cast<double>(rng() >> 11) * 0x1.0p-53;
  return lo + (hi - lo) * u;
}

std::string Text(const char* format, double value) {
  char text[64];
  std::snprintf(text, sizeof text, format, value);
  return text;
}

ReconstructSample RunSample(const core::Scenario& scenario, const ReconstructOptions& o,
                            double damage_length_m, std::uint64_t index,
                            core::Trajectory& scratch) {
  std::mt19937_64 rng(SplitMix64(SplitMix64(o.seed) ^ index));
  ReconstructSample s;
  s.k_N_per_m = Uniform(rng, o.k_N_per_m.lo, o.k_N_per_m.hi);
  s.angle_rad = Uniform(rng, o.angle_rad.lo, o.angle_rad.hi);
  s.mu_slide = std::max(0.0, Uniform(rng, scenario.contact.mu_slide - o.mu_slide_half_range,
                                     scenario.contact.mu_slide + o.mu_slide_half_range));
  s.mu_tire = std::max(0.0, Uniform(rng, scenario.tires.mu - o.mu_tire_half_range,
                                    scenario.tires.mu + o.mu_tire_half_range));
  s.bullet_mass_kg =
      scenario.bullet.mass_kg * Uniform(rng, 1.0 - o.mass_fraction, 1.0 + o.mass_fraction);
  s.target_mass_kg =
      scenario.target.mass_kg * Uniform(rng, 1.0 - o.mass_fraction, 1.0 + o.mass_fraction);
  s.bullet_yaw_inertia_kgm2 =
      scenario.bullet.yaw_inertia_kgm2 *
      Uniform(rng, 1.0 - o.yaw_inertia_fraction, 1.0 + o.yaw_inertia_fraction);
  s.target_yaw_inertia_kgm2 =
      scenario.target.yaw_inertia_kgm2 *
      Uniform(rng, 1.0 - o.yaw_inertia_fraction, 1.0 + o.yaw_inertia_fraction);
  s.contact_point_x_m = scenario.impact.contact_point_x_m +
                        Uniform(rng, -o.contact_point_half_range_m, o.contact_point_half_range_m);
  s.patch_width_m = Uniform(rng, o.patch_width_m.lo, o.patch_width_m.hi);

  core::Scenario trial = scenario;
  trial.contact.law.stiffness_N_per_m = s.k_N_per_m;
  trial.impact.approach_angle_rad = s.angle_rad;
  trial.contact.mu_slide = s.mu_slide;
  trial.tires.mu = s.mu_tire;
  trial.bullet.mass_kg = s.bullet_mass_kg;
  trial.target.mass_kg = s.target_mass_kg;
  trial.bullet.yaw_inertia_kgm2 = s.bullet_yaw_inertia_kgm2;
  trial.target.yaw_inertia_kgm2 = s.target_yaw_inertia_kgm2;
  trial.impact.contact_point_x_m = s.contact_point_x_m;
  trial.measured.patch_width_m = s.patch_width_m;
  const double target_sliding_m = damage_length_m - s.patch_width_m;
  if (!(target_sliding_m > 0.0)) return s;
  const SpeedSolution solution =
      SolveSpeedForSlidingDistance(trial, target_sliding_m, o.solve, scratch);
  s.evaluations = solution.evaluations;
  if (!solution.solved) return s;
  // The solver's last run is the converged one: `scratch` holds it.
  trial.impact.approach_speed_mps = solution.approach_speed_mps;
  const core::Summary summary = core::Summarize(scratch, trial);
  s.solved = true;
  s.approach_speed_mps = solution.approach_speed_mps;
  s.closing_speed_mps = solution.closing_speed_mps;
  s.target_delta_v_mps = summary.target.delta_v_mps;
  s.peak_target_ax_mps2 = summary.target.peak_ax_mps2;
  return s;
}

Percentiles PercentilesOf(const std::vector<ReconstructSample>& samples,
                          double ReconstructSample::*field) {
  std::vector<double> values;
  for (const ReconstructSample& s : samples) {
    if (s.solved) values.push_back(s.*field);
  }
  return {Percentile(values, 0.05), Percentile(values, 0.50), Percentile(values, 0.95)};
}

}  // namespace

void ReconstructOptions::Validate() const {
  auto range = [](const UniformRange& r, const std::string& flag, double lo_limit,
                  const std::string& unit) {
    if (!(r.lo >= lo_limit) || !(r.hi >= r.lo) || !std::isfinite(r.hi)) {
      throw core::InputError(flag, Text("%g", r.lo) + ":" + Text("%g", r.hi),
                             "lo:hi with " + Text("%g", lo_limit) + " <= lo <= hi " + unit);
    }
  };
  if (samples < 1) throw core::InputError("--samples", std::to_string(samples), "at least 1");
  if (threads < 1) throw core::InputError("--threads", std::to_string(threads), "at least 1");
  range(k_N_per_m, "--k-lbf-per-in", 1e-9, "(stiffness)");
  range(angle_rad, "--angle-deg", 1e-9, "(degrees, below 180)");
  if (!(angle_rad.hi < 180.0 * kDeg_rad)) {
    throw core::InputError("--angle-deg", Text("%g", angle_rad.hi / kDeg_rad), "below 180 deg");
  }
  range(patch_width_m, "--patch-width-m", 0.0, "(m)");
  for (const auto& [value, flag] :
       {std::pair{mu_slide_half_range, "--mu-slide-half-range"},
        std::pair{mu_tire_half_range, "--mu-tire-half-range"},
        std::pair{contact_point_half_range_m, "--contact-half-range-m"}}) {
    if (!(value >= 0.0)) throw core::InputError(flag, Text("%g", value), "a non-negative value");
  }
  for (const auto& [value, flag] : {std::pair{mass_fraction, "--mass-fraction"},
                                    std::pair{yaw_inertia_fraction, "--yaw-inertia-fraction"}}) {
    if (!(value >= 0.0 && value < 1.0)) {
      throw core::InputError(flag, Text("%g", value), "a fraction in [0, 1)");
    }
  }
}

double Percentile(std::vector<double> values, double q) {
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(values.begin(), values.end());
  const double h = q * static_cast<double>(values.size() - 1);
  const std::size_t i = static_cast<std::size_t>(std::floor(h));
  if (i + 1 >= values.size()) return values.back();
  return values[i] + (h - static_cast<double>(i)) * (values[i + 1] - values[i]);
}

ReconstructResult Reconstruct(const core::Scenario& scenario, const ReconstructOptions& options) {
  options.Validate();
  RequireTunableLaw(scenario, "reconstruct");
  KeepFreedHeapMemory();
  if (!scenario.measured.damage_length_m) {
    throw core::InputError(scenario.source_file + ": measured.damage_length", "nothing",
                           "the measured damage length on the target, the evidence that "
                           "`reconstruct` matches");
  }
  ReconstructResult result;
  result.scene_id = scenario.id;
  result.options = options;
  result.options.progress = nullptr;
  result.damage_length_m = *scenario.measured.damage_length_m;
  const int n = options.samples;
  result.samples.resize(static_cast<std::size_t>(n));

  std::atomic<int> next{0};
  std::atomic<int> done{0};
  std::atomic<bool> failed{false};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  auto worker = [&]() {
    core::Trajectory scratch;
    while (true) {
      const int i = next.fetch_add(1);
      if (i >= n) break;
      try {
        result.samples[static_cast<std::size_t>(i)] = RunSample(
            scenario, options, result.damage_length_m, static_cast<std::uint64_t>(i), scratch);
      } catch (...) {
        std::lock_guard<std::mutex> lock(failure_mutex);
        if (!failure) failure = std::current_exception();
        failed.store(true);
        next.store(n);
      }
      done.fetch_add(1);
    }
  };
  const int threads = std::min(options.threads, n);
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) pool.emplace_back(worker);
  if (options.progress) {
    while (done.load() < n && !failed.load()) {
      options.progress(done.load(), n);
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
  }
  for (std::thread& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
  if (options.progress) options.progress(n, n);

  for (const ReconstructSample& s : result.samples) {
    result.evaluations += s.evaluations;
    if (s.solved) ++result.solved;
  }
  result.closing_speed_mps = PercentilesOf(result.samples, &ReconstructSample::closing_speed_mps);
  result.target_delta_v_mps = PercentilesOf(result.samples, &ReconstructSample::target_delta_v_mps);
  result.peak_target_ax_mps2 =
      PercentilesOf(result.samples, &ReconstructSample::peak_target_ax_mps2);
  return result;
}

std::string ReconstructSamplesCsv(const ReconstructResult& r) {
  // Samples in full precision, so that a run can be re-made from its row.
  using Row = std::pair<std::size_t, const ReconstructSample*>;
  auto number = [](double ReconstructSample::*field) {
    return [field](const Row& row) { return core::CsvNumber(row.second->*field, "%.17g"); };
  };
  const core::CsvTable<Row> table({
      {"sample", [](const Row& row) { return std::to_string(row.first); }},
      {"solved", [](const Row& row) { return core::CsvBool(row.second->solved); }},
      {"k_N_per_m", number(&ReconstructSample::k_N_per_m)},
      {"angle_rad", number(&ReconstructSample::angle_rad)},
      {"mu_slide", number(&ReconstructSample::mu_slide)},
      {"mu_tire", number(&ReconstructSample::mu_tire)},
      {"bullet_mass_kg", number(&ReconstructSample::bullet_mass_kg)},
      {"target_mass_kg", number(&ReconstructSample::target_mass_kg)},
      {"bullet_yaw_inertia_kgm2", number(&ReconstructSample::bullet_yaw_inertia_kgm2)},
      {"target_yaw_inertia_kgm2", number(&ReconstructSample::target_yaw_inertia_kgm2)},
      {"contact_point_x_m", number(&ReconstructSample::contact_point_x_m)},
      {"patch_width_m", number(&ReconstructSample::patch_width_m)},
      {"approach_speed_mps", number(&ReconstructSample::approach_speed_mps)},
      {"closing_speed_mps", number(&ReconstructSample::closing_speed_mps)},
      {"target_delta_v_mps", number(&ReconstructSample::target_delta_v_mps)},
      {"peak_target_ax_mps2", number(&ReconstructSample::peak_target_ax_mps2)},
      {"evaluations", [](const Row& row) { return std::to_string(row.second->evaluations); }},
  });
  std::vector<Row> rows;
  for (std::size_t i = 0; i < r.samples.size(); ++i) rows.emplace_back(i, &r.samples[i]);
  return table.Text(rows);
}

std::string ReconstructMarkdown(const ReconstructResult& r) {
  const ReconstructOptions& o = r.options;
  std::string md =
      "Evidence: damage length " + Text("%.2f m", r.damage_length_m) + " on " + r.scene_id + ". " +
      std::to_string(o.samples) + " samples, seed " + std::to_string(o.seed) +
      "; inputs uniform: k " + Text("%.0f", o.k_N_per_m.lo / kLbfPerIn_N_per_m) + "-" +
      Text("%.0f lbf/in", o.k_N_per_m.hi / kLbfPerIn_N_per_m) + ", approach angle " +
      Text("%.1f", o.angle_rad.lo / kDeg_rad) + "-" + Text("%.1f deg", o.angle_rad.hi / kDeg_rad) +
      ", mu_slide and mu_tire " + Text("+/- %.2f", o.mu_slide_half_range) + " / " +
      Text("+/- %.2f", o.mu_tire_half_range) + ", masses " +
      Text("+/- %.0f %%", 100 * o.mass_fraction) + ", yaw inertias " +
      Text("+/- %.0f %%", 100 * o.yaw_inertia_fraction) + ", contact point " +
      Text("+/- %.2f m", o.contact_point_half_range_m) + ", patch width " +
      Text("%.2f", o.patch_width_m.lo) + "-" + Text("%.2f m", o.patch_width_m.hi) + ". Solved " +
      std::to_string(r.solved) + " of " + std::to_string(o.samples) + " (speed range " +
      Text("%.1f", o.solve.speed_min_mps / kKph_mps) + "-" +
      Text("%.1f km/h", o.solve.speed_max_mps / kKph_mps) + ").\n\n";
  md += "| quantity | 5 % | 50 % | 95 % |\n|---|---|---|---|\n";
  md += Text("| closing speed km/h | %.2f", r.closing_speed_mps.p5 / kKph_mps) +
        Text(" | %.2f", r.closing_speed_mps.p50 / kKph_mps) +
        Text(" | %.2f |\n", r.closing_speed_mps.p95 / kKph_mps);
  md += Text("| target delta-V km/h | %.2f", r.target_delta_v_mps.p5 / kKph_mps) +
        Text(" | %.2f", r.target_delta_v_mps.p50 / kKph_mps) +
        Text(" | %.2f |\n", r.target_delta_v_mps.p95 / kKph_mps);
  md += Text("| target peak a_x g | %.3f", r.peak_target_ax_mps2.p5 / kG_mps2) +
        Text(" | %.3f", r.peak_target_ax_mps2.p50 / kG_mps2) +
        Text(" | %.3f |\n\n", r.peak_target_ax_mps2.p95 / kG_mps2);
  return md;
}

}  // namespace sideswipe::studies
