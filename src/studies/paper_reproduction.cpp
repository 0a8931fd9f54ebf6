// The paper-reproduction studies (see paper_reproduction.h).
#include "studies/paper_reproduction.h"

#include <algorithm>
#include <cmath>

#include "core/errors.h"
#include "models/model_run.h"
#include "studies/study_run.h"

namespace sideswipe::studies {

PeakFrameForces PeakBumperForces(const core::Trajectory& trajectory,
                                 const core::Scenario& scenario) {
  const double inward = scenario.impact.struck_side == core::StruckSide::kLeft ? 1.0 : -1.0;
  PeakFrameForces peak;
  for (const core::Sample& s : trajectory.samples) {
    const double fx_t = s.contact.tangent_force_N;
    const double fy_t = inward * s.contact.normal_force_N;
    const double a = s.target.psi_rad - s.bullet.psi_rad;
    const double fx_b = -(std::cos(a) * fx_t - std::sin(a) * fy_t);
    const double fy_b = -(std::sin(a) * fx_t + std::cos(a) * fy_t);
    peak.target_fx_N = std::max(peak.target_fx_N, std::abs(fx_t));
    peak.target_fy_N = std::max(peak.target_fy_N, std::abs(fy_t));
    peak.bullet_fx_N = std::max(peak.bullet_fx_N, std::abs(fx_b));
    peak.bullet_fy_N = std::max(peak.bullet_fy_N, std::abs(fy_b));
  }
  return peak;
}

double MomentumBoundDeltaV_mps(const core::Scenario& scenario) {
  const double mb = scenario.bullet.mass_kg;
  const double mt = scenario.target.mass_kg;
  return mb / (mb + mt) * std::abs(ClosingSpeedAlongTargetX_mps(scenario));
}

std::optional<double> RelativeError(double model, const std::optional<double>& measured) {
  if (!measured || std::abs(*measured) < 1e-12) return std::nullopt;
  return (model - *measured) / std::abs(*measured);
}

PaperReproduction RunPaperReproduction(const std::vector<core::Scenario>& scenarios,
                                       const PaperReproductionOptions& options) {
  KeepFreedHeapMemory();
  PaperReproduction out;
  out.options = options;
  out.options.progress = nullptr;
  out.options.reconstruction.progress = nullptr;
  auto progress = [&](const std::string& stage, int done, int total) {
    if (options.progress) options.progress(stage, done, total);
  };
  core::Trajectory scratch;
  const int n = static_cast<int>(scenarios.size());

  // Tuning and the full runs at the tuned k.
  for (int i = 0; i < n; ++i) {
    const core::Scenario& scenario = scenarios[static_cast<std::size_t>(i)];
    progress("tune " + scenario.id, i, n);
    TunedTest test;
    test.id = scenario.id;
    try {
      test.tune = TuneStiffness(scenario, TuneOptions{}, scratch);
      test.scenario = WithStiffness(scenario, test.tune.k_N_per_m);
      models::Run(test.scenario, models::ModelKind::kSpring, test.trajectory);
      test.summary = core::Summarize(test.trajectory, test.scenario);
      test.forces = PeakBumperForces(test.trajectory, test.scenario);
      test.momentum_bound_dv_mps = MomentumBoundDeltaV_mps(test.scenario);
      test.tuned = true;
    } catch (const core::ModelError& e) {
      test.error = e.what();
    } catch (const core::InputError& e) {
      test.error = e.what();
    }
    out.tests.push_back(std::move(test));
  }
  progress("tune", n, n);

  // Speed-angle families at the tuned k (the paper's Fig. 13).
  SweepOptions sweep;
  sweep.angles = options.angles;
  for (int i = 0; i < n; ++i) {
    const TunedTest& test = out.tests[static_cast<std::size_t>(i)];
    progress("speed-angle family " + test.id, i, n);
    if (!test.tuned) continue;
    try {
      out.families.push_back(SweepSpeedForAngle(test.scenario, sweep, scratch));
    } catch (const std::exception& e) {
      out.family_errors.push_back(test.id + ": " + e.what());
    }
  }
  progress("speed-angle families", n, n);

  // Sensitivity: the chosen test, and every test whose peak a_x misses.
  for (const core::Scenario& scenario : scenarios) {
    const auto it = std::find_if(out.tests.begin(), out.tests.end(),
                                 [&](const TunedTest& t) { return t.id == scenario.id; });
    if (it == out.tests.end() || !it->tuned) continue;
    const std::optional<double> error = RelativeError(
        it->summary.target.peak_ax_mps2 / core::units::kG_mps2, scenario.measured.peak_ax_g);
    const bool chosen = scenario.id == options.sensitivity_test;
    const bool misses = error && std::abs(*error) > options.miss_threshold;
    if (!chosen && !misses) continue;
    progress("sensitivity " + scenario.id, 0, 1);
    try {
      SensitivityStudy study = RunSensitivity(scenario);
      if (misses) out.miss_sensitivities.push_back(study);
      if (chosen) out.sensitivity = std::move(study);
    } catch (const std::exception& e) {
      out.sensitivity_errors.push_back(scenario.id + ": " + e.what());
    }
  }

  // Reconstruction example.
  const auto rec = std::find_if(scenarios.begin(), scenarios.end(), [&](const core::Scenario& s) {
    return s.id == options.reconstruction_test;
  });
  if (rec != scenarios.end()) {
    ReconstructOptions ro = options.reconstruction;
    ro.progress = [&](int done, int total) { progress("reconstruct " + rec->id, done, total); };
    try {
      out.reconstruction = Reconstruct(*rec, ro);
    } catch (const std::exception& e) {
      out.reconstruction_error = e.what();
    }
  } else {
    out.reconstruction_error = "no test " + options.reconstruction_test + " in the data";
  }

  // The speed at which smac reproduces the measured damage (at the scenes' own stiffnesses).
  if (options.edsmac_speed) {
    progress("EDSMAC speed", 0, 1);
    out.edsmac_speed = RunEdsmacSpeedStudy(scenarios, options.edsmac_speed_options);
    progress("EDSMAC speed", 1, 1);
  }
  return out;
}

}  // namespace sideswipe::studies
