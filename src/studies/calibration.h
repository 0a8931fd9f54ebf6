// Simulation-based calibration of the posterior reconstruction (docs/reconstruction.md "Does a 90 %
// interval hold 90 %?"): each case draws a true approach speed from the prior and the inputs from
// their distributions (the same draws the posterior makes), runs a truth model, measures its
// damage length and adds a noise drawn as the likelihood assumes, then reconstructs the closing
// speed from that evidence alone and records whether the 5-95 % interval holds the truth.
// Calibrated: the truth is the reconstruction's own model. Misspecified: the truth comes from a
// model the reconstruction does not have (the 3-D scene in suspension mode, or the spring model
// with a hidden effect), so the coverage shows what an unknown effect does to the promise.
// Cases are seeded per index (bit-identical for any thread count); the cases run in parallel and
// each reconstruction on one thread.
//
// How to call it (report, casefile):
//   studies::CalibrationOptions c;  c.cases = 200;  c.samples_per_case = 48;
//   const studies::CalibrationResult cal = studies::RunCalibration(o4, c);
//   c.truth = studies::CalibrationTruth::kHiddenBrakedTarget;
//   const studies::CalibrationResult mis = studies::RunCalibration(o4, c);
//   cal.covered, cal.below, cal.above, cal.median_width_mps; studies::CalibrationMarkdown({cal,
//   mis}).
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/scenario.h"
#include "studies/posterior.h"

namespace sideswipe::studies {

/// Where the true damage comes from.
enum class CalibrationTruth {
  kSameModel,           ///< The reconstruction's own model (calibrated).
  kScene3dSuspension,   ///< The 3-D scene with car-like suspension (misspecified).
  kHiddenBrakedTarget,  ///< Spring model with the target braked at mu_b (misspecified).
};

/// "same model", "scene3d suspension", "hidden braked target".
std::string CalibrationTruthName(CalibrationTruth truth);

struct CalibrationOptions {
  int cases = 200;            ///< Synthetic cases, > 0.
  int samples_per_case = 48;  ///< Posterior samples of each reconstruction.
  std::uint64_t seed = 2026;  ///< Seed of the case streams.
  int threads = 2;            ///< Cases run in parallel.
  /// Prior on the approach speed of both the truths and the reconstructions [m/s].
  double prior_lo_mps = 4.0 / 3.6, prior_hi_mps = 9.0 / 3.6;
  double damage_sd_m = 0.02;  ///< Damage length noise, generator and likelihood [m].
  CalibrationTruth truth = CalibrationTruth::kSameModel;
  double hidden_braked_mu = 0.3;           ///< kHiddenBrakedTarget: the target's braking mu [-].
  PosteriorOptions posterior;              ///< Model, ranges and solve of each reconstruction.
  std::function<void(int, int)> progress;  ///< (cases done, cases), on the calling thread.
};

/// One synthetic case.
struct CalibrationCase {
  double truth_speed_mps = 0.0;    ///< True approach speed [m/s].
  double truth_closing_mps = 0.0;  ///< True closing speed [m/s].
  double damage_m = 0.0;           ///< Noisy damage length given as evidence [m].
  bool reconstructed = false;      ///< false: the reconstruction refused (note says why).
  double lo_mps = 0.0, median_mps = 0.0, hi_mps = 0.0;  ///< 5/50/95 % closing speed [m/s].
  double effective_samples = 0.0;
  bool covered = false, below = false, above = false;  ///< below: truth < lo.
  std::string note;
};

struct CalibrationResult {
  CalibrationOptions options;  ///< progress cleared.
  std::string scene_id;
  std::vector<CalibrationCase> cases;
  int reconstructed = 0;                  ///< Cases with an interval.
  int covered = 0, below = 0, above = 0;  ///< Over the reconstructed cases.
  double median_width_mps = 0.0;          ///< Median 5-95 % width [m/s].
  double mean_width_mps = 0.0;            ///< Mean width [m/s].
  double median_effective_samples = 0.0;
  int evaluations = 0;
};

/// Runs the calibration on base scene `scenario` (its inputs and [uncertainty]).
CalibrationResult RunCalibration(const core::Scenario& scenario, const CalibrationOptions& options);

/// The binomial band [lo, hi] that holds a Binomial(n, p) count with probability >= `mass`
/// (equal tails), e.g. (200, 0.9, 0.95) -> [172, 188] as the brief's band. Exact sums.
std::array<int, 2> BinomialBand(int n, double p, double mass);

/// Markdown table: truth, cases, coverage, misses below and above, widths, ESS.
std::string CalibrationMarkdown(const std::vector<CalibrationResult>& results);

}  // namespace sideswipe::studies
