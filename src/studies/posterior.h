// The reconstruction as a posterior (docs/reconstruction.md): a stated prior on the bullet's
// approach speed (uniform on the speed range unless [evidence] names one), the uncertain inputs
// drawn from their [uncertainty] distributions (correlated through a Gaussian copula), and each
// [evidence] item a likelihood with its uncertainty. Two methods, the same posterior:
//  - kRootSolve (spring, scene3d): per sample, draw the inputs and a damage-length noise e from
//    its likelihood, solve the speed v* whose damage measure equals D + e, weight by
//    prior(v*) / |d damage / d v| at v* (central difference) times the likelihoods of the other
//    items. With no noise this is the exact root solve limit, a proper posterior where the old
//    `Reconstruct` (reconstruction.h) was the unweighted pushforward. It assumes the damage
//    measure rises with speed (one root, every root), true of the staged tests but not of a slower
//    striker at road speed; a sample whose derivative is not positive is refused as unsolved.
//  - kSpeedScan (spring, scene3d; the case's method): per draw of the inputs, the damage is scanned
//    against the approach speed over the prior's whole range (speed_scan.h: a base step,
//    refined where the damage changes by more than its sd between neighbours) and the integrand
//    prior(v) * L(damage(v)) integrated by the trapezoid rule; `speeds_per_draw` speeds are then
//    drawn (stratified) from the scan's piecewise-linear density and run as the scene says (to
//    rest), each weighted by the draw's integral over the speeds drawn, times the likelihood of
//    its own run's damage over the scan's interpolant there, times the other items' likelihoods.
//    No monotonicity is assumed: several roots, and folds where two roots merge and
//    d damage / d v = 0, are integrated like any other speed. Needs a damage sd or half range.
//  - kPriorSampling (any model; smac, whose crushed extent is a staircase in speed): draw the
//    speed from its prior and the inputs, run the model once, weight by every item's likelihood.
//    An exact damage length is refused here (it needs a noise to weigh by), except with smac,
//    whose exact damage length is matched within half a ray's width (a uniform likelihood), the
//    window tune and sweep use.
// Samples are one per (draw, root) or (draw, speed drawn from the scan); the effective sample size
// is over the draws, each draw's weight the sum of its samples'. Reported: weighted 5/50/95
// percentiles of closing speed, target delta-V and target peak a_x, and the effective sample size
// (sum w)^2 / sum w^2; below `min_effective_samples` the run is refused (ModelError, exit 3, naming
// the ESS and what to change). So is a run where no sample reproduces the damage ("no closing speed
// in 0.5-60 km/h reproduces 9 m of damage ..."). Samples are seeded per index as in
// reconstruction.h: bit-identical for any thread count.
//
// How to call it (casefile, cli):
//   const core::Scenario s = core::LoadScenario(path, {});      // reads [evidence] too
//   studies::PosteriorOptions o;                                 // defaults: 1000 samples, spring
//   o.solve.model = models::ModelKind::kSpring;                  // method kAuto picks per model
//   const studies::PosteriorResult r = studies::ReconstructPosterior(s, o);
//   r.closing_speed_mps.p5 / .p50 / .p95, r.target_delta_v_mps, r.effective_samples,
//   report::PosteriorMarkdown(r), report::PosteriorSamplesCsv(r) (report/posterior_tables.h).
// Calibration (SBC) and the misspecified set are in studies/calibration.h.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/errors.h"
#include "core/scenario.h"
#include "studies/reconstruction.h"
#include "studies/speed_for_angle.h"
#include "studies/uncertain_inputs.h"

namespace sideswipe::studies {

enum class PosteriorMethod {
  kAuto,           ///< kRootSolve for spring and scene3d, kPriorSampling for smac.
  kRootSolve,      ///< Solve each sample's speed, weight by prior / |d damage / d v|.
  kPriorSampling,  ///< Draw the speed from the prior, weight by the likelihoods.
  kSpeedScan,      ///< Quadrature on a scan of the damage against speed (no root assumed).
};

/// "auto", "root-solve", "prior-sampling", "speed-scan".
std::string PosteriorMethodName(PosteriorMethod method);
/// Parses a method name for option `flag`; throws InputError naming it.
PosteriorMethod ParsePosteriorMethod(const std::string& text, const std::string& flag);

/// Largest base step of the damage scan of kSpeedScan: 4 km/h (the prior's range in an even
/// number of steps no longer than it), refined where the damage changes by more than its sd
/// (docs/reconstruction.md "Quadrature on a speed scan") [m/s].
inline constexpr double kDefaultScanStep_mps = 4.0 * core::units::kKph_mps;
/// An interval of the scan is halved when its damage changes by more than this many sd of the
/// damage evidence (one half range for a half-range item) [-].
inline constexpr double kScanRefineSd = 1.0;

struct PosteriorOptions {
  int samples = 1000;       ///< Prior samples, > 0.
  std::uint64_t seed = 1;   ///< Seed of the sample streams.
  int threads = 2;          ///< Worker threads, >= 1.
  RangeOverrides ranges;    ///< Ranges that replace the scene's, by input path.
  SpeedSolveOptions solve;  ///< Speed range (the default prior), solve settings, the model.
  PosteriorMethod method = PosteriorMethod::kAuto;
  /// Smallest effective sample size accepted; below it the run is refused (exit 3).
  double min_effective_samples = 30.0;
  /// Largest share of samples whose model run may fail (twice: once as drawn, once retried with a
  /// tenth of the step) and be dropped; above it the posterior is not given (RunFailure, exit 3).
  double max_failed_share = 0.05;
  /// kSpeedScan: base step of the damage scan over the speed prior [m/s] (speed_scan.h).
  double scan_step_mps = kDefaultScanStep_mps;
  /// kSpeedScan: approach speeds drawn from each draw's scan and run in full, >= 1.
  int speeds_per_draw = 1;
  /// kSpeedScan: also the half-resolution check (half_resolution in the result): the same draws
  /// with the scan's base step, refinement threshold and smallest step doubled. Its scan's points
  /// are a subset of the full one's, so it costs only its speeds' full runs.
  bool half_resolution_check = false;
  /// Replaces the evidence (empty: the scene's [evidence], else its [measured] damage length,
  /// exact, and its patch width range from [uncertainty]).
  std::optional<core::EvidenceParams> evidence;
  /// Called on the calling thread about every 0.1 s with (samples done, samples in total).
  std::function<void(int, int)> progress;
  /// Throws InputError naming the option when a value is out of range.
  void Validate() const;
};

/// One prior sample: its inputs and results (as the pushforward's) and its weight.
struct PosteriorSample {
  int draw = 0;                  ///< Index of the draw of the inputs this sample belongs to.
  bool half_resolution = false;  ///< kSpeedScan: a sample of the half-resolution check.
  int scan_points = 0;           ///< kSpeedScan: runs of this draw's damage scan.
  ReconstructSample run;         ///< Inputs, solved speed and outputs; run.solved: weight defined.
  double damage_noise_m = 0;     ///< Noise drawn on the damage length (kRootSolve) [m].
  double ddamage_dv_s = 0.0;     ///< d damage / d approach speed at the sample (kRootSolve) [s].
  double crush_depth_m = 0.0;    ///< Largest residual crush of the target (smac) [m].
  double bullet_delta_v_mps = 0.0, bullet_peak_ax_mps2 = 0.0, bullet_peak_ay_mps2 = 0.0;
  double target_peak_ay_mps2 = 0.0;
  double target_rest_x_m = 0.0, target_rest_y_m = 0.0;
  double bullet_rest_x_m = 0.0, bullet_rest_y_m = 0.0;
  double damage_m = 0.0;       ///< The model's damage length (measure + patch, or extent) [m].
  double log_weight = -1e300;  ///< Natural log of the unnormalised weight (-1e300: zero).
  double weight = 0.0;         ///< Normalised weight (sums to 1 over the samples).
  /// The model run failed as drawn and again with a tenth of the step: the sample is dropped
  /// (weight 0, its inputs not kept) and `failure` says why.
  bool failed = false;
  std::string failure;
};

struct PosteriorResult {
  std::string scene_id;
  PosteriorOptions options;           ///< method resolved (never kAuto), progress cleared.
  core::EvidenceParams evidence;      ///< The evidence used [SI].
  std::array<double, 2> prior_mps{};  ///< Uniform prior on the approach speed [m/s].
  std::vector<StudyInput> inputs;     ///< The inputs drawn and their distributions.
  std::vector<double> scene_values;   ///< The scene's value of each input [SI].
  /// In draw order; one per draw, or per (draw, speed) with kSpeedScan.
  std::vector<PosteriorSample> samples;
  int draws = 0;                  ///< Draws of the inputs (options.samples).
  double mean_scan_points = 0.0;  ///< kSpeedScan: runs per damage scan, mean over draws.
  /// kSpeedScan with half_resolution_check: the same posterior at half the scan's resolution.
  struct ScanCheck {
    bool ran = false;
    double base_step_mps = 0.0;      ///< Its base step [m/s].
    double mean_scan_points = 0.0;   ///< Its scan's points per draw, mean over draws.
    double effective_samples = 0.0;  ///< Its effective sample size over the draws.
    Percentiles bullet_speed_mps;    ///< [m/s].
    Percentiles closing_speed_mps;   ///< [m/s].
  } half_resolution;
  double scan_base_step_mps = 0.0;  ///< kSpeedScan: the base step used [m/s].
  int solved = 0;                   ///< Samples with a positive weight.
  int failures = 0;                 ///< Samples dropped because their run failed twice.
  std::string first_failure;        ///< The lowest-index failed sample's reason (or "").
  /// (sum W)^2 / sum W^2 over the draws, W a draw's total weight.
  double effective_samples = 0.0;
  Percentiles closing_speed_mps;    ///< Weighted [m/s].
  Percentiles bullet_speed_mps;     ///< The striking car's approach speed, weighted [m/s].
  Percentiles target_speed_mps;     ///< The struck car's speed, weighted [m/s].
  Percentiles target_delta_v_mps;   ///< Weighted [m/s].
  Percentiles peak_target_ax_mps2;  ///< Weighted, signed as the summary's [m/s^2].
  int evaluations = 0;              ///< Simulations run in total.
  /// Natural log of the mean unnormalised weight over all samples: the marginal likelihood of
  /// the evidence under the scene's model and prior, up to a constant that is the same for any
  /// scene given the same evidence, so two scenes' difference is the log Bayes factor.
  double log_evidence = 0.0;
  /// Monte Carlo standard error of log_evidence (of the mean weight, relative to it) [-].
  double log_evidence_se = 0.0;
};

/// Thrown when no sample reproduces the damage (a ModelError: `reconstruct` exits 3; the case
/// study states it as its answer).
class NoPosteriorSolution : public core::ModelError {
 public:
  using core::ModelError::ModelError;
};

/// Thrown when more than PosteriorOptions::max_failed_share of the samples' runs failed: a fact
/// about the computation, not the evidence (`reconstruct` and `case` exit 3 with it).
class RunFailure : public core::ModelError {
 public:
  using core::ModelError::ModelError;
};

/// The posterior reconstruction of `scenario` (see the top of this file). Throws InputError for a
/// bad option, a missing damage length, evidence the model cannot compute (crush depth without
/// the crush model) or an exact damage length with kPriorSampling on spring or scene3d; ModelError
/// when no sample reproduces the damage (NoPosteriorSolution), the effective sample size is below
/// the minimum, or too many samples' runs failed (RunFailure).
PosteriorResult ReconstructPosterior(const core::Scenario& scenario,
                                     const PosteriorOptions& options);

/// The model's value of evidence item `kind` in sample `s` [SI] (peaks as magnitudes; the damage
/// length for kDamageLength and kPatchWidth).
double EvidenceValue(const PosteriorSample& s, core::EvidenceKind kind);

/// Weighted percentile `q` in [0, 1]: the inverse of the weighted empirical CDF with linear
/// interpolation between the mid-points of the sorted samples' weights (equal weights give
/// Hyndman-Fan type 5). nan when no weight is positive.
double WeightedPercentile(const std::vector<double>& values, const std::vector<double>& weights,
                          double q);

/// The evidence `scenario` gives when none is passed: its [evidence], else its [measured] damage
/// length as an exact item. Throws InputError when neither has a damage length.
core::EvidenceParams EvidenceOf(const core::Scenario& scenario);

}  // namespace sideswipe::studies
