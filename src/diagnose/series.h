// The series-wide diagnosis (issue 12 item 4; docs/series.md): several measured cases of one
// vehicle pair diagnosed together, so that what the tests share is fitted once.
//  - Shared by the series: the parameters of each added library effect (a vehicle's body-on-wheels
//    frequency and damping, the contact law's damping, k2 or k_u/k, the tires' rolling
//    resistance).
//  - Per bumper pair (the striking corner on the struck side; the paper's series M and O): the
//    contact stiffness k, unless the evidence asks for k per test (as the paper tuned it), and,
//    when the evidence asks for it, the inter-vehicle friction mu_slide (with a prior about the
//    scenes' value: Table 4 measured it in two tests).
//  - Per test, uncertain inputs: the closing speed, known only nominally, is fitted with a
//    Gaussian prior (nominal value, stated sigma), so that its prior term enters the chi2; the
//    contact-patch width (the paper gives only its range) widens the damage-length uncertainty.
// Each case scores the model with its time series (noise-weighted chi2 of gap.h) where it has
// one, else with its measured scalars (scalar_case.h). Terms are added greedily: a term is
// justified when the series dBIC is below -kScalarBicThreshold and the leave-one-test-out score
// (fit on the others, predict the held-out test at its nominal speed; its k from its pair, or
// tuned to its damage length when k is per test) improves. The verdict compares the final chi2
// with the 95 % point of chi2 for its degrees of freedom. Every fit and fold starts from several
// points, and ties (fits within chi2 1, candidates within dBIC kSeriesBicTie, held-out scores
// within 2) are broken by a fixed order rather than by round-off; the whole search is then re-run
// on kSeriesStabilityRuns perturbations, and a selection they do not all give is "undecided"
// (docs/diagnosis.md "A stable series selection").
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "core/scenario.h"
#include "diagnose/diagnosis.h"
#include "diagnose/discovery.h"
#include "diagnose/measured_case.h"
#include "diagnose/scalar_case.h"

namespace sideswipe::diagnose {

inline constexpr double kSeriesSpeedSigma_kph = 0.5;  ///< Nominal closing speed, 1 sigma (est.).
inline constexpr double kSeriesPatchSigma_m = 0.03;   ///< Patch width 0.10-0.20 m, 1 sigma (est.).
/// Prior sigma of a bumper pair's fitted mu_slide about the scenes' value (Table 4 fitted 0.40 and
/// 0.52 for the instrumented pair; the paper assumed 0.5) [-] (estimate).
inline constexpr double kSeriesMuSlideSigma = 0.1;
inline constexpr const char* kPerTestStiffness = "k_per_test";  ///< Name of that term.
/// Term: the inter-vehicle friction fitted per bumper pair (the paper assumed 0.5 from the two
/// instrumented tests' 0.40 and 0.52).
inline constexpr const char* kPerPairFriction = "mu_slide_per_pair";
/// Term family: the generic terms of core::TermFeatures() at every core::TermPlace, each with one
/// coefficient shared by the series, screened by the series' linearised chi2 (docs/series.md).
inline constexpr const char* kDiscoveryTerms = "discovery";
/// Screened generic terms fitted in full per round (the best by linearised chi2 drop).
inline constexpr int kSeriesScreenedCandidates = 3;
/// |cosine| between two screened terms' columns (nuisance parameters projected out) above which
/// the series' scalars cannot tell the two apart.
inline constexpr double kDegenerateCosine = 0.95;
/// Candidates whose dBIC differ by less than this are ties, broken by fewer free parameters, then
/// by the order of the term list (library order, then screening rank): below 2 the evidence is
/// "not worth more than a bare mention" on the Kass-Raftery scale, while a candidate fit's own
/// spread under round-off stays below the fit tie of 1 in chi2 (docs/diagnosis.md) [-].
inline constexpr double kSeriesBicTie = 2.0;
/// Stability re-runs of the whole search (docs/diagnosis.md "A stable series selection"): two other
/// seeds of the extra starts, the inputs perturbed at kStabilityInputRelative with two seeds, and
/// the other order of the optimiser's local runs.
inline constexpr int kSeriesStabilityRuns = 5;
/// Relative size of the stability runs' input perturbation: far below any measurement's
/// uncertainty (1e-2 and more) and far above double round-off (1e-16), so a selection it changes
/// rests on the path of the fit, not on the data [-].
inline constexpr double kStabilityInputRelative = 1e-9;

struct SeriesOptions {
  double speed_sigma_kph = kSeriesSpeedSigma_kph;
  double patch_sigma_m = kSeriesPatchSigma_m;
  double mu_slide_sigma = kSeriesMuSlideSigma;
  /// Terms the search may add: kPerTestStiffness, kPerPairFriction, library effect names and
  /// kDiscoveryTerms (default: all).
  std::vector<std::string> terms;
  int max_rounds = 3;             ///< Terms added at most.
  int fit_evaluations = 800;      ///< Series evaluations (one run of every case) per fit.
  int heldout_evaluations = 160;  ///< Per leave-one-out refit.
  int screened_candidates = kSeriesScreenedCandidates;
  bool parallel = true;  ///< Candidates and folds on several threads.
  /// Re-runs of the whole search on perturbations (0 to kSeriesStabilityRuns; 0: not checked).
  int stability_runs = kSeriesStabilityRuns;
  /// Seed of the extra starts of every fit (jittered copies of its own start).
  unsigned start_seed = 0;
  /// Seed of a relative perturbation of every input (measured values, nominal speeds, time-series
  /// samples) by up to input_relative; 0: the inputs as given.
  unsigned input_seed = 0;
  double input_relative = kStabilityInputRelative;  ///< [-]
  /// Refine a fit's starts from the worst of the chosen ones to the best instead of best first.
  bool reverse_start_order = false;
  /// Called as each phase of the search ends (phase, round, model runs so far); may be empty.
  std::function<void(const std::string& phase, int round, long model_runs)> progress;
};

/// One fitted parameter of the series model.
struct SeriesParameter {
  std::string name;   ///< e.g. "fs_hz", "k_N_per_m", "closing_speed_kph".
  std::string scope;  ///< "series", "pair <key>" or "test <id>".
  double value = 0.0;
  double nominal = 0.0;    ///< Prior mean (closing speeds) or starting value.
  double sigma = 0.0;      ///< Prior sigma (0: no prior).
  bool at_bound = false;   ///< The fit ended at a bound of its range.
  double std_error = 0.0;  ///< Linearised 1-sigma error (final model only; 0: not computed).
};

/// A generic term with one coefficient shared by the series, and its fit range [-bound, bound].
struct SeriesGenericTerm {
  core::GenericTerm term;  ///< Place, feature and starting coefficient.
  double bound = 1.0;      ///< [coefficient unit]
};

/// The series' name of a generic term, e.g. "term_target_x:fn*vs".
std::string GenericTermName(const core::GenericTerm& term);

/// A model of the series: which terms are on.
struct SeriesModel {
  std::vector<std::string> effects;        ///< Library effects, shared by the series.
  std::vector<SeriesGenericTerm> generic;  ///< Discovered terms, shared by the series.
  bool k_per_test = false;                 ///< Stiffness per test instead of per bumper pair.
  bool mu_per_pair = false;                ///< Friction mu_slide fitted per bumper pair.
};

struct SeriesCandidate {
  int round = 1;
  std::string term;  ///< kPerTestStiffness, kPerPairFriction, an effect or a generic term.
  double chi2 = 0.0;
  int free_parameters = 0;
  double delta_bic = 0.0;
  double loo_current = 0.0;  ///< Leave-one-out score of the current model.
  double loo = 0.0;          ///< With the term (a lower bound when loo_folds < the tests).
  int loo_folds = 0;         ///< Folds computed before the score passed loo_current.
  bool justified = false;
  std::string verdict;
  std::vector<SeriesParameter> shared;  ///< The fitted shared parameters.
  double screen_delta_chi2 = 0.0;       ///< Generic terms: linearised chi2 drop of the screening.
  /// Why the model refuses the term with the current model (e.g. two models of the body's give
  /// on its wheels): not fitted, chi2 and dBIC are not set. "" when the term was fitted.
  std::string refused;
  bool failed = false;  ///< No run of the series finished anywhere in the fit.
};

/// A generic term of the screening: its linearised effect on the series chi2, the nuisance
/// parameters (every fitted parameter of the current model) projected out.
struct SeriesScreenedTerm {
  int round = 1;
  std::string term;          ///< GenericTermName.
  double delta_chi2 = 0.0;   ///< Linearised chi2 drop on its own [-].
  double coefficient = 0.0;  ///< Linear estimate [coefficient unit].
  std::string unit;
  /// Screened terms of the same round whose columns it cannot be told apart from
  /// (|cosine| > kDegenerateCosine), best first.
  std::vector<std::string> degenerate_with;
};

/// Two final parameters the scalars hardly separate (|linearised correlation| > 0.9).
struct SeriesCorrelation {
  std::string a, b;  ///< "name (scope)".
  double correlation = 0.0;
};

/// One quantity of one test: measured, the paper's model, the series model, its prediction.
struct SeriesQuantityRow {
  ScalarQuantity quantity;      ///< Measured value and uncertainty [SI].
  double paper = 0.0;           ///< Paper's model: k tuned to the damage, nominal speed [SI].
  double fitted = 0.0;          ///< Final series model with this test in the fit [SI].
  double predicted = 0.0;       ///< Final model fitted without this test [SI].
  bool predicted_valid = true;  ///< False when the quantity fixed the prediction (damage, k/test).
};

struct SeriesTestResult {
  std::string id;
  std::string pair;              ///< Bumper pair key.
  std::string mode;              ///< "time series" or "scalars".
  double k_paper_N_per_m = 0.0;  ///< k tuned to the damage length (paper's procedure).
  double k_N_per_m = 0.0;        ///< Final model.
  double speed_nominal_kph = 0.0;
  double speed_fitted_kph = 0.0;
  double chi2_paper = 0.0, chi2_fitted = 0.0, chi2_predicted = 0.0;
  double gap_paper = 0.0, gap_fitted = 0.0, gap_predicted = 0.0;  ///< Mean |z| (scalars).
  std::vector<SeriesQuantityRow> rows;  ///< Scalars (time-series cases: their scene's scalars).
  /// Momentum bound of the target's delta-V along its x, m_b / (m_b + m_t) * V cos(angle), at
  /// the nominal and the fitted closing speed [m/s].
  double bound_nominal_mps = 0.0, bound_fitted_mps = 0.0;
  /// The largest |delta-V| of the target over the run (an integrated accelerometer's reading),
  /// paper's model and final model [m/s].
  double delta_v_peak_paper_mps = 0.0, delta_v_peak_fitted_mps = 0.0;
  double target_peak_roll_rad = 0.0;  ///< Final model: target body roll (0: flat model).
  bool separated = false;             ///< Final model: contact opened before the end.
  double bullet_final_u_mps = 0.0;    ///< Final model: bullet forward speed at the end.
};

/// The smallest mean absolute error a model whose response scales with the closing speed can
/// reach on the measurements (series_limits.h).
struct SeriesLimit {
  std::string quantity;    ///< "peak_ax", "delta_v", "duration", "peak_ax+delta_v".
  std::string model;       ///< The scaling assumed, in words.
  double floor_mae = 0.0;  ///< Smallest mean absolute relative error over the tests [-].
};

/// One run of the search in the stability check: the reported run or a perturbation of it.
struct SeriesStabilityRun {
  std::string perturbation;  ///< "as given", "start seed 1", ...
  std::vector<std::string> terms;
  double chi2_final = 0.0;
  double loo_final = 0.0;
  long model_runs = 0;
  double seconds = 0.0;
  std::vector<SeriesCandidate> candidates;  ///< Every round's candidates of that run.
};

/// A selection some of the stability runs gave: its terms and which runs gave it.
struct SeriesSelectionCandidate {
  std::vector<std::string> terms;
  std::vector<std::string> runs;  ///< Perturbations that gave it.
  double chi2_final = 0.0;        ///< Of the first run that gave it.
  double loo_final = 0.0;
};

/// Model runs and wall time of one phase of the search (round 0: before or after the rounds).
struct SeriesPhase {
  std::string name;
  int round = 0;
  long runs = 0;
  double seconds = 0.0;
};

struct SeriesResult {
  std::vector<std::string> pairs;           ///< Bumper pair keys.
  SeriesModel model;                        ///< Final.
  std::vector<std::string> terms;           ///< Terms added, in order.
  std::vector<SeriesParameter> parameters;  ///< Final: shared, per pair, per test.
  std::vector<SeriesCandidate> candidates;
  std::vector<SeriesScreenedTerm> screened;     ///< Best screened generic terms of each round.
  std::vector<Discovered> discovered;           ///< Generic terms of the final model, per place.
  std::vector<SeriesCorrelation> correlations;  ///< Final parameters the data hardly separate.
  std::vector<SeriesTestResult> tests;
  double chi2_base = 0.0;  ///< Series base: k per pair, speeds fitted, no effect.
  double chi2_final = 0.0;
  double data_count = 0.0;                 ///< Scalars + effective time-series samples + priors.
  int free_parameters = 0;                 ///< Final.
  double chi2_limit = 0.0;                 ///< 95 % point of chi2 for data_count - free_parameters.
  std::string verdict;                     ///< "explained" or "unexplained".
  double loo_base = 0.0, loo_final = 0.0;  ///< Sum of held-out chi2.
  double speed_sigma_kph = 0.0, patch_sigma_m = 0.0;
  double seconds = 0.0;
  long model_runs = 0;
  std::vector<SeriesPhase> phases;  ///< In order; their runs add up to model_runs.
  std::vector<SeriesLimit> limits;  ///< Floors of the mean absolute errors under speed scaling.
  /// "stable" (every stability run gave `terms`), "undecided" (they differ: see
  /// selection_candidates) or "not checked" (stability_runs 0).
  std::string selection = "not checked";
  std::vector<SeriesStabilityRun> stability;  ///< The reported run first, then the perturbations.
  std::vector<SeriesSelectionCandidate> selection_candidates;  ///< Distinct selections, by runs.
  /// The terms every stability run added first, in order (all of `terms` when stable).
  std::vector<std::string> selection_common_terms;
  double stability_seconds = 0.0;  ///< Wall time of the perturbation runs (not in `seconds`).
  long stability_model_runs = 0;   ///< Their model runs (not in `model_runs`).
};

/// Diagnoses `cases` together, then (options.stability_runs > 0) runs the search again on that
/// many perturbations and reports whether they all give the same terms (`selection`). Throws
/// InputError for fewer than two cases, a case with neither time series nor scalars, an unknown
/// term or a stability run count outside 0..kSeriesStabilityRuns.
SeriesResult DiagnoseSeries(const std::vector<MeasuredCase>& cases,
                            const SeriesOptions& options = {});

/// Fills `r.selection`, `r.selection_candidates` and `r.selection_common_terms` from
/// `r.stability` (the reported run first): "stable" when every run gave the same terms,
/// "undecided" otherwise, with each distinct selection once, in the order of the first run that
/// gave it, with every run that gave it; "not checked" when `r.stability` holds at most the
/// reported run.
void SummariseStability(SeriesResult& r);

/// The order in which a round's leave-one-test-out check takes `candidates` (given in the term
/// list's order; only the fitted ones with dBIC below -kScalarBicThreshold): repeatedly, of those
/// within kSeriesBicTie of the lowest remaining dBIC, the one of fewest free parameters, the
/// earliest in the list among equals. Returns indices into `candidates`.
std::vector<std::size_t> SeriesCheckOrder(const std::vector<SeriesCandidate>& candidates);

/// The bumper-pair key of a scene: the bullet's striking corner (with its offset) and the struck
/// side of the target, e.g. "front corner +0.20/+0.20 m on the right side".
std::string BumperPairKey(const core::Scenario& scenario);

/// The 95 % point of chi2 with `dof` degrees of freedom (Wilson-Hilferty).
double Chi2Quantile95(double dof);

}  // namespace sideswipe::diagnose
