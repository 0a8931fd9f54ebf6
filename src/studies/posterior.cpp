// The posterior reconstruction (see posterior.h; docs/reconstruction.md).
#include "studies/posterior.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "core/csv_table.h"
#include "core/errors.h"
#include "core/text_format.h"
#include "core/trajectory_summary.h"
#include "core/units.h"
#include "models/model_run.h"
#include "studies/damage_match.h"
#include "studies/indexed_workers.h"
#include "studies/input_draws.h"
#include "studies/speed_scan.h"
#include "studies/study_run.h"

namespace sideswipe::studies {
namespace {

using core::EvidenceItem;
using core::EvidenceKind;
using core::EvidenceSpread;
using core::units::kG_mps2;
using core::units::kKph_mps;

/// Log weight of a sample that the evidence rules out.
constexpr double kZeroLogWeight = -1e300;
/// Relative step of the central difference d damage / d v [-], and its floor [m/s].
constexpr double kSlopeStepFraction = 5e-3;
constexpr double kSlopeStepFloor_mps = 1e-3;
/// The damage scan (kSpeedScan): an interval is refined (kScanRefineSd, posterior.h) where the
/// measured value lies within this many sd of it. Beyond 2 sd the likelihood is below 0.14 of its
/// peak, and the coarser interpolant there only makes the draws' weights vary a little more:
/// each speed drawn is weighed by its own run, not by the interpolant [-].
constexpr double kScanReachSd = 2.0;
/// kSpeedScan: a damage further than this many sd from the measured value does not reproduce it
/// (its likelihood, below 4e-6 of the peak, is taken as zero), so that a draw whose damage never
/// comes near the measured value weighs nothing and a case whose draws all miss says so [-].
constexpr double kReproduceSd = 5.0;
/// The scan's refinement stops at intervals of 0.02 km/h: a likelihood narrower than that in
/// speed needs a damage sd below 2 mm at the steepest slopes seen (0.1 m per km/h) [m/s].
constexpr double kScanMinStep_mps = 0.02 * kKph_mps;
/// Normal patch-width evidence becomes a normal truncated to value +/- this many sd [-].
constexpr double kPatchTruncationSd = 4.0;

bool IsRest(EvidenceKind kind) {
  return kind == EvidenceKind::kTargetRestX || kind == EvidenceKind::kTargetRestY ||
         kind == EvidenceKind::kBulletRestX || kind == EvidenceKind::kBulletRestY;
}

/// Log-likelihood of `model` under `item` (constants dropped; they cancel in the weights).
double LogLikelihood(const EvidenceItem& item, double model) {
  const double r = model - item.value;
  if (item.form == EvidenceSpread::kHalfRange) {
    return std::abs(r) <= item.spread ? 0.0 : kZeroLogWeight;
  }
  return -0.5 * (r / item.spread) * (r / item.spread);
}

/// A noise drawn as the damage item's likelihood assumes (0 when exact).
double DrawNoise(const EvidenceItem& item, std::mt19937_64& rng) {
  switch (item.form) {
    case EvidenceSpread::kExact:
      return 0.0;
    case EvidenceSpread::kStandardDeviation:
      return item.spread * StandardNormal(rng);
    case EvidenceSpread::kHalfRange:
      return item.spread * (2.0 * Uniform01(rng) - 1.0);
  }
  return 0.0;
}

/// The distribution of an input that evidence item `item` measures: normal with its sd truncated
/// at kPatchTruncationSd sd (and at 0), or uniform on its half range.
core::UncertainRange RangeOfEvidence(const EvidenceItem& item) {
  core::UncertainRange r;
  const bool normal = item.form == EvidenceSpread::kStandardDeviation;
  const double half = normal ? kPatchTruncationSd * item.spread : item.spread;
  r.form = core::UncertainRange::Form::kInterval;
  r.lo = std::max(0.0, item.value - half);
  r.hi = item.value + half;
  r.written = item.written;
  r.origin = item.origin;
  if (normal) {
    r.distribution = core::UncertainRange::Distribution::kNormal;
    r.mean = item.value;
    r.sd = item.spread;
  }
  return r;
}

/// The items other than the damage length, the patch width and the struck car's speed (those
/// three set distributions), which enter as likelihoods.
std::vector<EvidenceKind> LikelihoodItems(const core::EvidenceParams& e) {
  std::vector<EvidenceKind> kinds;
  for (std::size_t i = 0; i < core::kEvidenceKinds; ++i) {
    const auto kind = static_cast<EvidenceKind>(i);
    if (kind == EvidenceKind::kDamageLength || kind == EvidenceKind::kPatchWidth ||
        kind == EvidenceKind::kTargetSpeed) {
      continue;
    }
    if (e[kind]) kinds.push_back(kind);
  }
  return kinds;
}

/// Copies the outputs of the run in `scratch` (of `trial`) into `s`.
void Record(const core::Trajectory& scratch, const core::Scenario& trial, bool need_rest,
            PosteriorSample& s) {
  const core::Summary summary = core::Summarize(scratch, trial);
  s.run.target_delta_v_mps = summary.target.delta_v_mps;
  s.run.peak_target_ax_mps2 = summary.target.peak_ax_mps2;
  s.target_peak_ay_mps2 = summary.target.peak_ay_mps2;
  s.bullet_delta_v_mps = summary.bullet.delta_v_mps;
  s.bullet_peak_ax_mps2 = summary.bullet.peak_ax_mps2;
  s.bullet_peak_ay_mps2 = summary.bullet.peak_ay_mps2;
  s.crush_depth_m = summary.contact.max_crush_m;
  s.target_rest_x_m = summary.target.final_x_m;
  s.target_rest_y_m = summary.target.final_y_m;
  s.bullet_rest_x_m = summary.bullet.final_x_m;
  s.bullet_rest_y_m = summary.bullet.final_y_m;
  if (need_rest) {
    const char* names[2] = {"target", "bullet"};
    int i = 0;
    for (const auto* v : {&summary.target, &summary.bullet}) {
      if (!v->rest) {
        throw core::ModelError(
            trial.id + ": the " + names[i] + " still moves at " +
            core::Format("%.2f m/s", v->final_speed_mps) + " " +
            core::Format("%.0f s", trial.solver.rest_time_limit_s) +
            " after separation (solver.rest_time_limit_s), so the run gives no rest position to "
            "weigh the [evidence] rest positions by; give its driver brakes ([" +
            names[i] + ".driver], docs/driver-inputs.md), raise the limit, or drop them");
      }
      ++i;
    }
  }
}

struct Setup {
  const core::Scenario* scenario = nullptr;
  PosteriorResult* result = nullptr;
  const InputSampler* sampler = nullptr;
  std::vector<EvidenceKind> likelihoods;
  bool need_rest = false;
};

/// Step factor of the one retry of a sample whose run failed (a step-size underflow, a state that
/// became non-finite, a car that never came to rest): a tenth of the largest step.
constexpr double kRetryStepScale = 0.1;

/// One sample as drawn, its runs' largest step scaled by `step_scale` (1, or the retry's).
PosteriorSample EvaluateSample(const Setup& setup, std::uint64_t index, double step_scale,
                               core::Trajectory& scratch) {
  const PosteriorResult& r = *setup.result;
  const PosteriorOptions& o = r.options;
  std::mt19937_64 rng = SampleStream(o.seed, index);
  core::Scenario trial = *setup.scenario;
  trial.solver.max_step_s *= step_scale;
  if (setup.need_rest) trial.solver.run_to_rest = true;  // rest positions need the run-out
  const std::vector<double> x = setup.sampler->Draw(rng);
  for (std::size_t i = 0; i < r.inputs.size(); ++i) SetInput(trial, r.inputs[i].path, x[i]);
  PosteriorSample s;
  s.run = SampleInputs(trial);
  const EvidenceItem& damage = *r.evidence[EvidenceKind::kDamageLength];
  const bool extent = MeasureOf(o.solve.model) == DamageMeasure::kCrushedExtent;
  const double patch_m = extent ? 0.0 : s.run.patch_width_m;
  double log_w = 0.0;

  if (o.method == PosteriorMethod::kRootSolve) {
    s.damage_noise_m = DrawNoise(damage, rng);
    const double target_m = damage.value + s.damage_noise_m - patch_m;
    if (!(target_m > 0.0)) return s;
    SpeedSolveOptions solve = o.solve;
    solve.speed_min_mps = r.prior_mps[0];
    solve.speed_max_mps = r.prior_mps[1];
    const SpeedSolution solution = SolveSpeedForSlidingDistance(trial, target_m, solve, scratch);
    s.run.evaluations = solution.evaluations;
    if (!solution.solved) return s;
    const double v = solution.approach_speed_mps;
    const double h = std::max(kSlopeStepFraction * v, kSlopeStepFloor_mps);
    trial.impact.approach_speed_mps = v + h;
    const double up_m = SimulateDamage_m(trial, o.solve.model, scratch);
    trial.impact.approach_speed_mps = std::max(0.5 * v, v - h);
    const double down_m = SimulateDamage_m(trial, o.solve.model, scratch);
    s.ddamage_dv_s = (up_m - down_m) / (v + h - trial.impact.approach_speed_mps);
    trial.impact.approach_speed_mps = v;
    s.damage_m =
        SimulateDamage_m(trial, o.solve.model, scratch, core::Recording::kSummary) + patch_m;
    s.run.evaluations += 3;
    if (!(s.ddamage_dv_s > 0.0)) return s;
    s.run.approach_speed_mps = v;
    s.run.closing_speed_mps = solution.closing_speed_mps;
    // Uniform prior density 1 / (hi - lo) at v, over the slope: the change of variables from
    // the damage noise to the speed (docs/reconstruction.md "Weights").
    log_w = -std::log(r.prior_mps[1] - r.prior_mps[0]) - std::log(s.ddamage_dv_s);
  } else {
    const double v = r.prior_mps[0] + (r.prior_mps[1] - r.prior_mps[0]) * Uniform01(rng);
    trial.impact.approach_speed_mps = v;
    s.damage_m =
        SimulateDamage_m(trial, o.solve.model, scratch, core::Recording::kSummary) + patch_m;
    s.run.evaluations = 1;
    s.run.approach_speed_mps = v;
    s.run.closing_speed_mps = ClosingSpeed_mps(trial);
    log_w = LogLikelihood(damage, s.damage_m);
  }
  Record(scratch, trial, setup.need_rest, s);
  for (const EvidenceKind kind : setup.likelihoods) {
    log_w += LogLikelihood(*r.evidence[kind], EvidenceValue(s, kind));
  }
  if (!(log_w > kZeroLogWeight / 2)) return s;
  s.run.solved = true;
  s.log_weight = log_w;
  return s;
}

/// The speeds the scan covers: the prior's, from the slowest speed a solve searches (a prior from
/// 0 km/h starts where a collision still happens; below it the likelihood is nil) [m/s].
std::array<double, 2> ScanRange_mps(const PosteriorResult& r) {
  return {std::max(r.prior_mps[0], kSlowestSearchedSpeed_mps), r.prior_mps[1]};
}

/// The scan's settings for damage evidence `damage` at `coarsening` (1, or 2 for the
/// half-resolution check: half the intervals, twice the threshold and the smallest step).
SpeedScanSettings ScanSettingsOf(const PosteriorResult& r, const EvidenceItem& damage,
                                 int coarsening) {
  const std::array<double, 2> range = ScanRange_mps(r);
  const double range_mps = range[1] - range[0];
  const int half_intervals =
      std::max(1, static_cast<int>(std::ceil(range_mps / (2.0 * r.options.scan_step_mps))));
  SpeedScanSettings s;
  const bool normal = damage.form == EvidenceSpread::kStandardDeviation;
  s.intervals = coarsening == 1 ? 2 * half_intervals : half_intervals;
  s.min_step_mps = kScanMinStep_mps * coarsening;
  s.refine_m = (normal ? kScanRefineSd : 1.0) * damage.spread * coarsening;
  s.reach_m = (normal ? kScanReachSd : 1.0) * damage.spread;
  s.max_points = std::max(s.max_points, s.intervals + 1);
  return s;
}

/// One draw's samples at one resolution from its `scan`: the options' number of speeds drawn
/// (stratified by `u0`) from the scan's density of prior * L, each run as `trial` says and
/// weighed by the draw's integral over the speeds drawn, times its own run's likelihood over the
/// scan's interpolant there, times the other items' likelihoods.
void SamplesFromScan(const Setup& setup, const std::vector<ScanPoint>& scan,
                     const PosteriorSample& base, double u0, core::Scenario& trial,
                     core::Trajectory& scratch, std::vector<PosteriorSample>& out) {
  const PosteriorResult& r = *setup.result;
  const PosteriorOptions& o = r.options;
  const EvidenceItem& damage = *r.evidence[EvidenceKind::kDamageLength];
  std::vector<double> speeds_mps, log_l;
  for (const ScanPoint& p : scan) {
    speeds_mps.push_back(p.speed_mps);
    log_l.push_back(LogLikelihood(damage, p.damage_m));
  }
  const double log_max = *std::max_element(log_l.begin(), log_l.end());
  // No speed of the prior comes near the damage with these inputs: the draw weighs nothing.
  const double log_floor = -0.5 * kReproduceSd * kReproduceSd;
  if (!(log_max > kZeroLogWeight / 2) || !(log_max >= log_floor)) {
    out.push_back(base);
    return;
  }
  std::vector<double> f;
  for (const double l : log_l) f.push_back(std::exp(l - log_max));
  const ScanDensity density(speeds_mps, f);
  const int k = o.speeds_per_draw;
  const double log_share = log_max + std::log(density.Integral()) -
                           std::log(r.prior_mps[1] - r.prior_mps[0]) - std::log(k);
  for (int j = 0; j < k; ++j) {
    PosteriorSample s = base;
    if (j > 0) s.run.evaluations = s.scan_points = 0;  // the scan is the first sample's
    const double v_mps = density.Draw((j + u0) / k);
    trial.impact.approach_speed_mps = v_mps;
    s.damage_m = SimulateDamage_m(trial, o.solve.model, scratch, core::Recording::kSummary) +
                 base.run.patch_width_m;
    ++s.run.evaluations;
    s.run.approach_speed_mps = v_mps;
    s.run.closing_speed_mps = ClosingSpeed_mps(trial);
    Record(scratch, trial, setup.need_rest, s);
    const double f_v = density.At(v_mps);
    double log_w = kZeroLogWeight;
    const double log_l_run = LogLikelihood(damage, s.damage_m);
    if (f_v > 0.0 && log_l_run >= log_floor) {
      log_w = log_share + log_l_run - log_max - std::log(f_v);
      for (const EvidenceKind kind : setup.likelihoods) {
        log_w += LogLikelihood(*r.evidence[kind], EvidenceValue(s, kind));
      }
    }
    if (log_w > kZeroLogWeight / 2) {
      s.run.solved = true;
      s.log_weight = log_w;
    }
    out.push_back(s);
  }
}

/// Two speeds within this of each other are the same point of a scan [m/s].
constexpr double kSameScanSpeed_mps = 1e-9;

/// One draw by quadrature on a scan of the damage against speed (kSpeedScan; posterior.h, and
/// docs/reconstruction.md "Quadrature on a speed scan"), its runs' largest step scaled by
/// `step_scale`. The scan's runs end shortly after separation (the damage is made in the
/// contact); each speed drawn from the scan is run as the scene says, and weighed by its own run's
/// damage, so a scan that misjudges the damage costs variance, not bias. With the half-resolution
/// check, its samples follow, from the coarser scan (whose points the first scan already ran).
std::vector<PosteriorSample> EvaluateScanDraw(const Setup& setup, std::uint64_t index,
                                              double step_scale, core::Trajectory& scratch) {
  const PosteriorResult& r = *setup.result;
  const PosteriorOptions& o = r.options;
  std::mt19937_64 rng = SampleStream(o.seed, index);
  core::Scenario trial = *setup.scenario;
  trial.solver.max_step_s *= step_scale;
  if (setup.need_rest) trial.solver.run_to_rest = true;
  const std::vector<double> x = setup.sampler->Draw(rng);
  for (std::size_t i = 0; i < r.inputs.size(); ++i) SetInput(trial, r.inputs[i].path, x[i]);
  PosteriorSample base;
  base.draw = static_cast<int>(index);
  base.run = SampleInputs(trial);
  const EvidenceItem& damage = *r.evidence[EvidenceKind::kDamageLength];
  const double u0 = Uniform01(rng);

  core::Scenario scan_trial = trial;
  scan_trial.solver.run_to_rest = false;
  std::vector<ScanPoint> ran;  // every point run, for the half-resolution scan
  auto damage_at = [&](double v_mps) {
    for (const ScanPoint& p : ran) {
      if (std::abs(p.speed_mps - v_mps) <= kSameScanSpeed_mps) return p.damage_m;
    }
    scan_trial.impact.approach_speed_mps = v_mps;
    const double d_m =
        SimulateDamage_m(scan_trial, o.solve.model, scratch) + base.run.patch_width_m;
    ran.push_back({v_mps, d_m});
    return d_m;
  };
  std::vector<PosteriorSample> out;
  for (int coarsening = 1; coarsening <= (o.half_resolution_check ? 2 : 1); ++coarsening) {
    const std::size_t runs_before = ran.size();
    const std::vector<ScanPoint> scan =
        ScanDamage(damage_at, ScanRange_mps(r)[0], r.prior_mps[1], damage.value,
                   ScanSettingsOf(r, damage, coarsening));
    PosteriorSample first = base;
    first.half_resolution = coarsening == 2;
    first.scan_points = static_cast<int>(scan.size());
    first.run.evaluations = static_cast<int>(ran.size() - runs_before);
    SamplesFromScan(setup, scan, first, u0, trial, scratch, out);
  }
  return out;
}

/// One draw's samples by the options' method.
std::vector<PosteriorSample> EvaluateDraw(const Setup& setup, std::uint64_t index,
                                          double step_scale, core::Trajectory& scratch) {
  if (setup.result->options.method == PosteriorMethod::kSpeedScan) {
    return EvaluateScanDraw(setup, index, step_scale, scratch);
  }
  PosteriorSample s = EvaluateSample(setup, index, step_scale, scratch);
  s.draw = static_cast<int>(index);
  return {s};
}

/// One draw: as drawn, and once more with a smaller step if a run fails; a draw that fails twice
/// is dropped (one sample, failed) and says why (the same draws both times: the stream is the
/// index's).
std::vector<PosteriorSample> RunSample(const Setup& setup, std::uint64_t index,
                                       core::Trajectory& scratch) {
  try {
    return EvaluateDraw(setup, index, 1.0, scratch);
  } catch (const core::ModelError&) {
  }
  try {
    return EvaluateDraw(setup, index, kRetryStepScale, scratch);
  } catch (const core::ModelError& e) {
    PosteriorSample s;
    s.draw = static_cast<int>(index);
    s.failed = true;
    s.failure = e.what();
    return {s};
  }
}

/// Counts the dropped samples into `result` (failures, first_failure); throws RunFailure when
/// more than the options' share of them, or all, failed.
void CountFailures(const std::string& scene_id, const std::string& model, PosteriorResult& result) {
  const int n = result.draws;
  for (const PosteriorSample& s : result.samples) {
    if (!s.failed) continue;
    if (result.failures++ == 0) result.first_failure = s.failure;
  }
  const double share = result.options.max_failed_share;
  if (result.failures == 0 || (result.failures <= share * n && result.failures < n)) return;
  const auto first = std::find_if(result.samples.begin(), result.samples.end(),
                                  [](const PosteriorSample& s) { return s.failed; });
  throw RunFailure(core::Format(
      "%s: a model run failed in %d of %d samples (%.1f %%, more than the %.0f %% a posterior "
      "may drop), each also retried with a tenth of the step; the first, sample %d (model %s): %s",
      scene_id.c_str(), result.failures, n, 100.0 * result.failures / n, 100.0 * share, first->draw,
      model.c_str(), result.first_failure.c_str()));
}

/// Normalises the samples' weights (sum 1), and sets the evidence, its error, the effective
/// sample size over the draws and the count of weighted samples.
void WeighSamples(PosteriorResult& result) {
  const int n = result.draws;
  double max_log = kZeroLogWeight;
  for (const PosteriorSample& s : result.samples) {
    result.evaluations += s.run.evaluations;
    if (s.run.solved) max_log = std::max(max_log, s.log_weight);
  }
  // Each draw's weight W, the sum of its samples' (samples come in draw order).
  std::vector<double> draw_w(static_cast<std::size_t>(n), 0.0);
  double sum = 0.0;
  for (PosteriorSample& s : result.samples) {
    s.weight = s.run.solved ? std::exp(s.log_weight - max_log) : 0.0;
    draw_w[static_cast<std::size_t>(s.draw)] += s.weight;
    sum += s.weight;
  }
  double sum2 = 0.0;
  for (const double w : draw_w) sum2 += w * w;
  // Mean weight and its standard error over the draws, both scaled by exp(-max_log) (see
  // log_evidence).
  const double mean_w = sum / n;
  const double var_w = std::max(0.0, sum2 / n - mean_w * mean_w);
  result.log_evidence = sum > 0.0 ? max_log + std::log(mean_w) : kZeroLogWeight;
  result.log_evidence_se = sum > 0.0 ? std::sqrt(var_w / n) / mean_w : 0.0;
  for (PosteriorSample& s : result.samples) {
    if (sum > 0.0) s.weight /= sum;
    if (s.weight > 0.0) ++result.solved;
  }
  result.effective_samples = sum > 0.0 ? sum * sum / sum2 : 0.0;
}

Percentiles WeightedPercentilesOf(const std::vector<PosteriorSample>& samples,
                                  double (*value)(const PosteriorSample&)) {
  std::vector<double> values, weights;
  for (const PosteriorSample& s : samples) {
    if (!(s.weight > 0.0)) continue;
    values.push_back(value(s));
    weights.push_back(s.weight);
  }
  return {WeightedPercentile(values, weights, 0.05), WeightedPercentile(values, weights, 0.50),
          WeightedPercentile(values, weights, 0.95)};
}

/// Runs every draw of `setup`, returning each draw's samples in draw order.
std::vector<std::vector<PosteriorSample>> RunDraws(const Setup& setup,
                                                   const std::function<void(int, int)>& progress) {
  const PosteriorOptions& o = setup.result->options;
  std::vector<std::vector<PosteriorSample>> per_draw(static_cast<std::size_t>(o.samples));
  RunIndexed(
      o.samples, o.threads,
      [&](int i, core::Trajectory& scratch) {
        per_draw[static_cast<std::size_t>(i)] =
            RunSample(setup, static_cast<std::uint64_t>(i), scratch);
      },
      progress);
  return per_draw;
}

/// Moves the draws' samples into `result`, and those of the half-resolution check into the
/// result returned (its samples only, with its draws and mean scan points).
PosteriorResult GatherSamples(const std::vector<std::vector<PosteriorSample>>& per_draw,
                              PosteriorResult& result) {
  PosteriorResult half;
  half.draws = result.draws;
  for (const std::vector<PosteriorSample>& draw : per_draw) {
    for (const PosteriorSample& s : draw) {
      PosteriorResult& into = s.half_resolution ? half : result;
      into.mean_scan_points += s.scan_points / static_cast<double>(result.draws);
      into.samples.push_back(s);
    }
  }
  return half;
}

/// Weighs the half-resolution check's samples in `half` and summarises them into `result`.
void SummariseHalfResolution(PosteriorResult& half, PosteriorResult& result) {
  WeighSamples(half);
  result.evaluations += half.evaluations;
  PosteriorResult::ScanCheck& check = result.half_resolution;
  check.ran = half.solved > 0;
  check.base_step_mps = 2.0 * result.scan_base_step_mps;
  check.mean_scan_points = half.mean_scan_points;
  check.effective_samples = half.effective_samples;
  check.bullet_speed_mps = WeightedPercentilesOf(
      half.samples, [](const PosteriorSample& s) { return s.run.approach_speed_mps; });
  check.closing_speed_mps = WeightedPercentilesOf(
      half.samples, [](const PosteriorSample& s) { return s.run.closing_speed_mps; });
}

}  // namespace

double EvidenceValue(const PosteriorSample& s, EvidenceKind kind) {
  switch (kind) {
    case EvidenceKind::kCrushDepth:
      return s.crush_depth_m;
    case EvidenceKind::kTargetDeltaV:
      return s.run.target_delta_v_mps;
    case EvidenceKind::kBulletDeltaV:
      return s.bullet_delta_v_mps;
    case EvidenceKind::kTargetPeakAx:
      return std::abs(s.run.peak_target_ax_mps2);
    case EvidenceKind::kTargetPeakAy:
      return std::abs(s.target_peak_ay_mps2);
    case EvidenceKind::kBulletPeakAx:
      return std::abs(s.bullet_peak_ax_mps2);
    case EvidenceKind::kBulletPeakAy:
      return std::abs(s.bullet_peak_ay_mps2);
    case EvidenceKind::kTargetRestX:
      return s.target_rest_x_m;
    case EvidenceKind::kTargetRestY:
      return s.target_rest_y_m;
    case EvidenceKind::kBulletRestX:
      return s.bullet_rest_x_m;
    case EvidenceKind::kBulletRestY:
      return s.bullet_rest_y_m;
    case EvidenceKind::kTargetSpeed:
      return s.run.target_speed_mps;
    case EvidenceKind::kBulletSpeed:
      return s.run.approach_speed_mps;
    default:
      return s.damage_m;
  }
}

std::string PosteriorMethodName(PosteriorMethod method) {
  switch (method) {
    case PosteriorMethod::kAuto:
      return "auto";
    case PosteriorMethod::kRootSolve:
      return "root-solve";
    case PosteriorMethod::kPriorSampling:
      return "prior-sampling";
    case PosteriorMethod::kSpeedScan:
      return "speed-scan";
  }
  return "";
}

PosteriorMethod ParsePosteriorMethod(const std::string& text, const std::string& flag) {
  for (PosteriorMethod m : {PosteriorMethod::kAuto, PosteriorMethod::kRootSolve,
                            PosteriorMethod::kPriorSampling, PosteriorMethod::kSpeedScan}) {
    if (text == PosteriorMethodName(m)) return m;
  }
  throw core::InputError(flag, "\"" + text + "\"",
                         "auto, root-solve, prior-sampling or speed-scan");
}

void PosteriorOptions::Validate() const {
  RequireSampleCount(samples);
  if (threads < 1) throw core::InputError("--threads", std::to_string(threads), "at least 1");
  if (!(min_effective_samples >= 1.0) || !(min_effective_samples <= samples)) {
    throw core::InputError("--min-ess", core::Format("%g", min_effective_samples),
                           "at least 1 and at most --samples (" + std::to_string(samples) + ")");
  }
  if (!(scan_step_mps > 0.0) || speeds_per_draw < 1) {
    throw core::InputError(
        "speed scan", core::Format("step %g m/s, %d speeds a draw", scan_step_mps, speeds_per_draw),
        "a positive step and at least 1 speed a draw");
  }
  if (!(max_failed_share >= 0.0 && max_failed_share <= 1.0)) {
    throw core::InputError("max_failed_share", core::Format("%g", max_failed_share),
                           "a share in [0, 1] of the samples whose failed runs may be dropped");
  }
}

double WeightedPercentile(const std::vector<double>& values, const std::vector<double>& weights,
                          double q) {
  std::vector<std::size_t> order;
  double total = 0.0;
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (weights[i] > 0.0) {
      order.push_back(i);
      total += weights[i];
    }
  }
  if (order.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(order.begin(), order.end(),
            [&values](std::size_t a, std::size_t b) { return values[a] < values[b]; });
  // Mid-point of each sample's share of the weight: p_k = (C_k - w_k / 2) / W.
  double cumulative = 0.0;
  double previous_p = 0.0, previous_x = values[order.front()];
  for (std::size_t k = 0; k < order.size(); ++k) {
    const double w = weights[order[k]];
    const double p = (cumulative + 0.5 * w) / total;
    const double x = values[order[k]];
    if (q <= p) {
      if (k == 0) return x;
      return previous_x + (x - previous_x) * (q - previous_p) / (p - previous_p);
    }
    cumulative += w;
    previous_p = p;
    previous_x = x;
  }
  return values[order.back()];
}

core::EvidenceParams EvidenceOf(const core::Scenario& scenario) {
  core::EvidenceParams e = scenario.evidence;
  if (!e[EvidenceKind::kDamageLength] && scenario.measured.damage_length_m) {
    EvidenceItem item;
    item.value = *scenario.measured.damage_length_m;
    item.form = EvidenceSpread::kExact;
    item.origin = scenario.source_file;
    item.written = core::Format("measured.damage_length = %.3f m", item.value);
    e[EvidenceKind::kDamageLength] = item;
  }
  if (!e[EvidenceKind::kDamageLength]) {
    throw core::InputError(scenario.source_file + ": evidence.damage_length", "nothing",
                           "the measured damage length on the target, e.g. damage_length_m = "
                           "{ value = 0.99, sd = 0.02 } in [evidence] or damage_length_cm = 99 in "
                           "[measured]");
  }
  return e;
}

PosteriorResult ReconstructPosterior(const core::Scenario& scenario,
                                     const PosteriorOptions& options) {
  options.Validate();
  const models::ModelKind model = options.solve.model;
  if (model != models::ModelKind::kSmac) RequireTunableLaw(scenario, "reconstruct");
  models::RequireCanRun(scenario, model);
  KeepFreedHeapMemory();
  PosteriorResult result;
  result.scene_id = scenario.id;
  result.options = options;
  result.options.progress = nullptr;
  result.options.solve.find_bracket = false;
  PosteriorOptions& o = result.options;
  if (o.method == PosteriorMethod::kAuto) {
    o.method = model == models::ModelKind::kSmac ? PosteriorMethod::kPriorSampling
                                                 : PosteriorMethod::kRootSolve;
  }
  result.evidence = options.evidence ? *options.evidence : EvidenceOf(scenario);
  const core::EvidenceParams& e = result.evidence;
  if (!e[EvidenceKind::kDamageLength]) {
    throw core::InputError(scenario.source_file + ": evidence.damage_length", "nothing",
                           "the measured damage length, the evidence `reconstruct` matches");
  }
  if (o.method == PosteriorMethod::kPriorSampling && model == models::ModelKind::kSmac &&
      e[EvidenceKind::kDamageLength]->form == EvidenceSpread::kExact) {
    // The crushed extent steps by one ray's width: an exact damage length is matched within half
    // of it, the window tune and sweep use (damage_match.h), read as a uniform likelihood.
    core::Trajectory scratch;
    SimulateDamage_m(scenario, model, scratch);
    EvidenceItem& exact = *result.evidence[EvidenceKind::kDamageLength];
    exact.form = EvidenceSpread::kHalfRange;
    exact.spread = HalfRayWidth_m(scratch, scenario);
    exact.written += core::Format(" (exact: within half a ray's width, %.3f m)", exact.spread);
  }
  const EvidenceItem& damage = *e[EvidenceKind::kDamageLength];
  if (o.method == PosteriorMethod::kRootSolve && model == models::ModelKind::kSmac) {
    throw core::InputError("--method", "root-solve with --model smac",
                           "prior-sampling (the crushed extent is a staircase in speed: it has "
                           "no slope to weigh a root by)");
  }
  if (o.method == PosteriorMethod::kSpeedScan && model == models::ModelKind::kSmac) {
    throw core::InputError("--method", "speed-scan with --model smac",
                           "prior-sampling (the crushed extent is a staircase in speed, which "
                           "prior sampling weighs within half a ray's width)");
  }
  if (o.method == PosteriorMethod::kSpeedScan && damage.form == EvidenceSpread::kExact) {
    throw core::InputError(damage.origin + ": " + damage.written, "an exact damage length",
                           "{ value = x, sd = s } or { value = x, half_range = h } in [evidence]: "
                           "the speed scan integrates the damage's likelihood over the speeds "
                           "(or --method root-solve)");
  }
  if (o.method == PosteriorMethod::kPriorSampling && damage.form == EvidenceSpread::kExact) {
    throw core::InputError(damage.origin + ": " + damage.written, "an exact damage length",
                           "{ value = x, sd = s } or { value = x, half_range = h } in [evidence]: "
                           "prior sampling weighs each run by the damage's likelihood (or "
                           "--method root-solve)");
  }
  if (e[EvidenceKind::kCrushDepth] && model != models::ModelKind::kSmac) {
    throw core::InputError(e[EvidenceKind::kCrushDepth]->origin + ": evidence." +
                               e[EvidenceKind::kCrushDepth]->written,
                           "with --model " + models::ModelName(model),
                           "--model smac: only the crush model leaves a residual crush depth; "
                           "drop the crush depth or reconstruct with smac");
  }
  result.prior_mps = e.approach_speed_prior_mps
                         ? *e.approach_speed_prior_mps
                         : std::array<double, 2>{o.solve.speed_min_mps, o.solve.speed_max_mps};
  // Patch-width and struck-car-speed evidence are those inputs' distributions (unless a flag
  // replaces them).
  RangeOverrides ranges = o.ranges;
  const std::pair<EvidenceKind, const char*> drawn[] = {
      {EvidenceKind::kPatchWidth, "measured.patch_width"},
      {EvidenceKind::kTargetSpeed, "impact.target_speed"}};
  for (const auto& [kind, path] : drawn) {
    const auto& item = e[kind];
    if (!item || !CanVary(model, path) || ranges.contains(path)) continue;
    if (item->form == EvidenceSpread::kExact) {
      throw core::InputError(item->origin + ": evidence." + item->written, "an exact value",
                             "{ value = x, sd = s } or { value = x, half_range = h }: the "
                             "reconstruction draws this input from its uncertainty");
    }
    ranges[path] = RangeOfEvidence(*item);
  }
  result.inputs = StudyInputs(scenario, ranges, model, "reconstruct");
  for (const StudyInput& input : result.inputs) {
    result.scene_values.push_back(InputValue(scenario, input.path));
  }
  const InputSampler sampler(result.inputs, result.scene_values, scenario.uncertainty.correlations,
                             models::ModelName(model));
  Setup setup;
  setup.scenario = &scenario;
  setup.result = &result;
  setup.sampler = &sampler;
  setup.likelihoods = LikelihoodItems(e);
  setup.need_rest = std::any_of(setup.likelihoods.begin(), setup.likelihoods.end(), IsRest);

  const int n = options.samples;
  result.draws = n;
  const std::vector<std::vector<PosteriorSample>> per_draw = RunDraws(setup, options.progress);
  PosteriorResult half = GatherSamples(per_draw, result);
  if (o.method == PosteriorMethod::kSpeedScan) {
    const std::array<double, 2> range = ScanRange_mps(result);
    result.scan_base_step_mps = (range[1] - range[0]) / ScanSettingsOf(result, damage, 1).intervals;
  }
  CountFailures(scenario.id, models::ModelName(model), result);
  WeighSamples(result);
  if (!half.samples.empty()) SummariseHalfResolution(half, result);
  if (result.solved == 0) {
    throw NoPosteriorSolution(core::Format(
        "%s: no approach speed in %.1f-%.1f km/h (the prior) reproduces %.2f m of damage with "
        "these inputs (%d samples, model %s%s)",
        scenario.id.c_str(), result.prior_mps[0] / kKph_mps, result.prior_mps[1] / kKph_mps,
        damage.value, n, models::ModelName(model).c_str(),
        result.failures > 0
            ? core::Format("; %d dropped after a failed run", result.failures).c_str()
            : ""));
  }
  if (result.effective_samples < o.min_effective_samples) {
    throw core::ModelError(core::Format(
        "%s: the effective sample size is %.1f of %d samples, below the %.0f needed: the evidence "
        "is much narrower than the prior (%s); raise --samples, narrow the prior "
        "(approach_speed_prior_kph in [evidence]) or use --method root-solve",
        scenario.id.c_str(), result.effective_samples, n, o.min_effective_samples,
        PosteriorMethodName(o.method).c_str()));
  }
  result.closing_speed_mps = WeightedPercentilesOf(
      result.samples, [](const PosteriorSample& s) { return s.run.closing_speed_mps; });
  result.bullet_speed_mps = WeightedPercentilesOf(
      result.samples, [](const PosteriorSample& s) { return s.run.approach_speed_mps; });
  result.target_speed_mps = WeightedPercentilesOf(
      result.samples, [](const PosteriorSample& s) { return s.run.target_speed_mps; });
  result.target_delta_v_mps = WeightedPercentilesOf(
      result.samples, [](const PosteriorSample& s) { return s.run.target_delta_v_mps; });
  result.peak_target_ax_mps2 = WeightedPercentilesOf(
      result.samples, [](const PosteriorSample& s) { return s.run.peak_target_ax_mps2; });
  return result;
}

}  // namespace sideswipe::studies
