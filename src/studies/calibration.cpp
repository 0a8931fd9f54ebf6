// Simulation-based calibration (see calibration.h; docs/reconstruction.md).
#include "studies/calibration.h"

#include <algorithm>
#include <cmath>

#include "core/errors.h"
#include "core/text_format.h"
#include "core/units.h"
#include "models/model_run.h"
#include "studies/damage_match.h"
#include "studies/indexed_workers.h"
#include "studies/input_draws.h"
#include "studies/study_run.h"

namespace sideswipe::studies {
namespace {

using core::units::kKph_mps;

/// Mixed into the seed so that the truths' streams differ from the reconstructions'.
constexpr std::uint64_t kTruthStream = 0x7275746873ULL;
/// Largest share of a reconstruction's samples the ESS floor may ask for [-]: a truth near the
/// prior's edge leaves many roots outside it, and refusing those cases would bias the coverage.
constexpr double kMaxEssShare = 0.05;

double Median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/// The truth's model kind and scene for case drawn into `truth`.
models::ModelKind TruthModel(const CalibrationOptions& o, core::Scenario& truth) {
  switch (o.truth) {
    case CalibrationTruth::kSameModel:
      return o.posterior.solve.model;
    case CalibrationTruth::kScene3dSuspension:
      truth.scene3d.mode = core::Scene3dParams::Mode::kSuspension;
      return models::ModelKind::kScene3d;
    case CalibrationTruth::kHiddenBrakedTarget:
      truth.effects.braked_target_mu = o.hidden_braked_mu;
      return models::ModelKind::kSpring;
  }
  return o.posterior.solve.model;
}

CalibrationCase RunCase(const core::Scenario& scenario, const CalibrationOptions& o,
                        const std::vector<StudyInput>& inputs, const InputSampler& sampler,
                        int index, core::Trajectory& scratch, int& evaluations) {
  std::mt19937_64 rng = SampleStream(o.seed ^ kTruthStream, static_cast<std::uint64_t>(index));
  core::Scenario truth = scenario;
  const std::vector<double> x = sampler.Draw(rng);
  for (std::size_t i = 0; i < inputs.size(); ++i) SetInput(truth, inputs[i].path, x[i]);
  CalibrationCase c;
  c.truth_speed_mps = o.prior_lo_mps + (o.prior_hi_mps - o.prior_lo_mps) * Uniform01(rng);
  truth.impact.approach_speed_mps = c.truth_speed_mps;
  c.truth_closing_mps = ClosingSpeed_mps(truth);
  const models::ModelKind truth_model = TruthModel(o, truth);
  const bool extent = MeasureOf(o.posterior.solve.model) == DamageMeasure::kCrushedExtent;
  const double patch_m = extent ? 0.0 : truth.measured.patch_width_m.value_or(0.0);
  c.damage_m =
      SimulateDamage_m(truth, truth_model, scratch) + patch_m + o.damage_sd_m * StandardNormal(rng);
  evaluations += 1;

  PosteriorOptions po = o.posterior;
  po.threads = 1;
  po.seed = SplitMix64(o.seed) ^ static_cast<std::uint64_t>(index);
  po.progress = nullptr;
  core::EvidenceParams evidence;
  core::EvidenceItem damage;
  damage.value = c.damage_m;
  damage.spread = o.damage_sd_m;
  damage.form =
      o.damage_sd_m > 0.0 ? core::EvidenceSpread::kStandardDeviation : core::EvidenceSpread::kExact;
  damage.origin = "calibration case " + std::to_string(index);
  damage.written =
      core::Format("damage_length_m = { value = %.4f, sd = %.4f }", c.damage_m, o.damage_sd_m);
  evidence[core::EvidenceKind::kDamageLength] = damage;
  evidence.approach_speed_prior_mps = std::array<double, 2>{o.prior_lo_mps, o.prior_hi_mps};
  po.evidence = evidence;
  if (!(c.damage_m > 0.0)) {
    c.note = "no damage";
    return c;
  }
  try {
    const PosteriorResult r = ReconstructPosterior(scenario, po);
    evaluations += r.evaluations;
    c.reconstructed = true;
    c.lo_mps = r.closing_speed_mps.p5;
    c.median_mps = r.closing_speed_mps.p50;
    c.hi_mps = r.closing_speed_mps.p95;
    c.effective_samples = r.effective_samples;
    c.below = c.truth_closing_mps < c.lo_mps;
    c.above = c.truth_closing_mps > c.hi_mps;
    c.covered = !c.below && !c.above;
  } catch (const core::ModelError& e) {
    c.note = e.what();
  }
  return c;
}

}  // namespace

std::string CalibrationTruthName(CalibrationTruth truth) {
  switch (truth) {
    case CalibrationTruth::kSameModel:
      return "same model";
    case CalibrationTruth::kScene3dSuspension:
      return "scene3d suspension";
    case CalibrationTruth::kHiddenBrakedTarget:
      return "hidden braked target";
  }
  return "";
}

CalibrationResult RunCalibration(const core::Scenario& scenario,
                                 const CalibrationOptions& options) {
  if (options.cases < 1) {
    throw core::InputError("calibration cases", std::to_string(options.cases), "at least 1");
  }
  if (!(options.prior_hi_mps > options.prior_lo_mps) || !(options.prior_lo_mps > 0.0)) {
    throw core::InputError("calibration prior",
                           core::Format("%g-%g m/s", options.prior_lo_mps, options.prior_hi_mps),
                           "0 < lo < hi");
  }
  CalibrationResult result;
  result.options = options;
  result.options.progress = nullptr;
  result.scene_id = scenario.id;
  CalibrationOptions& o = result.options;
  o.posterior.samples = options.samples_per_case;
  o.posterior.min_effective_samples =
      std::min(o.posterior.min_effective_samples, kMaxEssShare * options.samples_per_case);
  o.posterior.Validate();
  const models::ModelKind model = o.posterior.solve.model;
  const std::vector<StudyInput> inputs =
      StudyInputs(scenario, o.posterior.ranges, model, "calibration");
  std::vector<double> values;
  for (const StudyInput& input : inputs) values.push_back(InputValue(scenario, input.path));
  const InputSampler sampler(inputs, values, scenario.uncertainty.correlations,
                             models::ModelName(model));

  const int n = options.cases;
  result.cases.resize(static_cast<std::size_t>(n));
  std::vector<int> evaluations(static_cast<std::size_t>(n), 0);
  RunIndexed(
      n, options.threads,
      [&](int i, core::Trajectory& scratch) {
        const auto slot = static_cast<std::size_t>(i);
        result.cases[slot] = RunCase(scenario, o, inputs, sampler, i, scratch, evaluations[slot]);
      },
      options.progress);

  std::vector<double> widths, ess;
  for (std::size_t i = 0; i < result.cases.size(); ++i) {
    const CalibrationCase& c = result.cases[i];
    result.evaluations += evaluations[i];
    if (!c.reconstructed) continue;
    ++result.reconstructed;
    result.covered += c.covered;
    result.below += c.below;
    result.above += c.above;
    widths.push_back(c.hi_mps - c.lo_mps);
    ess.push_back(c.effective_samples);
  }
  result.median_width_mps = Median(widths);
  double sum = 0.0;
  for (double w : widths) sum += w;
  result.mean_width_mps = widths.empty() ? 0.0 : sum / static_cast<double>(widths.size());
  result.median_effective_samples = Median(ess);
  return result;
}

std::array<int, 2> BinomialBand(int n, double p, double mass) {
  // Probabilities by the recurrence P(k+1) = P(k) (n-k)/(k+1) p/(1-p), in logs from P(0).
  std::vector<double> pmf(static_cast<std::size_t>(n) + 1);
  double log_p = n * std::log1p(-p);
  for (int k = 0; k <= n; ++k) {
    pmf[static_cast<std::size_t>(k)] = std::exp(log_p);
    log_p += std::log(static_cast<double>(n - k) / (k + 1)) + std::log(p) - std::log1p(-p);
  }
  const double tail = 0.5 * (1.0 - mass);
  int lo = 0, hi = n;
  double below = 0.0, above = 0.0;
  while (lo < n && below + pmf[static_cast<std::size_t>(lo)] <= tail) {
    below += pmf[static_cast<std::size_t>(lo)];
    ++lo;
  }
  while (hi > 0 && above + pmf[static_cast<std::size_t>(hi)] <= tail) {
    above += pmf[static_cast<std::size_t>(hi)];
    --hi;
  }
  return {lo, hi};
}

std::string CalibrationMarkdown(const std::vector<CalibrationResult>& results) {
  std::string md =
      "| truth | cases | 90 % interval holds | misses below | misses above | binomial band "
      "(95 %) | median width km/h | mean width km/h | median ESS |\n"
      "|---|---|---|---|---|---|---|---|---|\n";
  for (const CalibrationResult& r : results) {
    const std::array<int, 2> band = BinomialBand(r.reconstructed, 0.9, 0.95);
    md += core::Format("| %s | %d of %d | %d | %d | %d | %d-%d | %.2f | %.2f | %.1f |\n",
                       CalibrationTruthName(r.options.truth).c_str(), r.reconstructed,
                       static_cast<int>(r.cases.size()), r.covered, r.below, r.above, band[0],
                       band[1], r.median_width_mps / kKph_mps, r.mean_width_mps / kKph_mps,
                       r.median_effective_samples);
  }
  return md;
}

}  // namespace sideswipe::studies
