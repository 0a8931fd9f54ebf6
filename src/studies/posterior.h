// The reconstruction as a posterior (docs/reconstruction.md): a stated prior on the bullet's
// approach speed (uniform on the speed range unless [evidence] names one), the uncertain inputs
// drawn from their [uncertainty] distributions (correlated through a Gaussian copula), and each
// [evidence] item a likelihood with its uncertainty. Two methods, the same posterior:
//  - kRootSolve (spring, scene3d): per sample, draw the inputs and a damage-length noise e from
//    its likelihood, solve the speed v* whose damage measure equals D + e, weight by
//    prior(v*) / |d damage / d v| at v* (central difference) times the likelihoods of the other
//    items. With no noise this is the exact root solve limit, a proper posterior where the old
//    `Reconstruct` (reconstruction.h) was the unweighted pushforward. The damage measure rises
//    monotonically with speed in these models, so the one root is every root; a sample whose
//    derivative is not positive is refused as unsolved.
//  - kPriorSampling (any model; smac, whose crushed extent is a staircase in speed): draw the
//    speed from its prior and the inputs, run the model once, weight by every item's likelihood.
//    An exact damage length is refused here (it needs a noise to weigh by), except with smac,
//    whose exact damage length is matched within half a ray's width (a uniform likelihood), the
//    window tune and sweep use.
// Reported: weighted 5/50/95 percentiles of closing speed, target delta-V and target peak a_x,
// and the effective sample size (sum w)^2 / sum w^2; below `min_effective_samples` the run is
// refused (ModelError, exit 3, naming the ESS and what to change). So is a run where no sample
// reproduces the damage ("no closing speed in 0.5-60 km/h reproduces 9 m of damage ...").
// Samples are seeded per index as in reconstruction.h: bit-identical for any thread count.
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
};

/// "auto", "root-solve", "prior-sampling".
std::string PosteriorMethodName(PosteriorMethod method);
/// Parses a method name for option `flag`; throws InputError naming it.
PosteriorMethod ParsePosteriorMethod(const std::string& text, const std::string& flag);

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
  ReconstructSample run;       ///< Inputs, solved speed and outputs; run.solved: weight defined.
  double damage_noise_m = 0;   ///< Noise drawn on the damage length (kRootSolve) [m].
  double ddamage_dv_s = 0.0;   ///< d damage / d approach speed at the sample (kRootSolve) [s].
  double crush_depth_m = 0.0;  ///< Largest residual crush of the target (smac) [m].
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
  PosteriorOptions options;              ///< method resolved (never kAuto), progress cleared.
  core::EvidenceParams evidence;         ///< The evidence used [SI].
  std::array<double, 2> prior_mps{};     ///< Uniform prior on the approach speed [m/s].
  std::vector<StudyInput> inputs;        ///< The inputs drawn and their distributions.
  std::vector<double> scene_values;      ///< The scene's value of each input [SI].
  std::vector<PosteriorSample> samples;  ///< In sample order.
  int solved = 0;                        ///< Samples with a positive weight.
  int failures = 0;                      ///< Samples dropped because their run failed twice.
  std::string first_failure;             ///< The lowest-index failed sample's reason (or "").
  double effective_samples = 0.0;        ///< (sum w)^2 / sum w^2 over the samples.
  Percentiles closing_speed_mps;         ///< Weighted [m/s].
  Percentiles bullet_speed_mps;          ///< The striking car's approach speed, weighted [m/s].
  Percentiles target_speed_mps;          ///< The struck car's speed, weighted [m/s].
  Percentiles target_delta_v_mps;        ///< Weighted [m/s].
  Percentiles peak_target_ax_mps2;       ///< Weighted, signed as the summary's [m/s^2].
  int evaluations = 0;                   ///< Simulations run in total.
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
