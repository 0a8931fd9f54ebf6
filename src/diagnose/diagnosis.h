// The discrepancy workflow (issue 7; docs/measured-data.md): find where model and data disagree,
// name the missing effect, add it, show the gap shrink.
//  1. Offsets and noise from the pre-contact samples (noise_estimate.h).
//  2. Base calibration. Time series: least squares of the contact stiffness k on the channels
//     (chi2 of gap.h). Scalars only: k tuned to the damage length as the paper did
//     (studies/stiffness_tuning), falling back to least squares on the scalars without one.
//  3. The gap, per channel peak error and timing, and the windows above the noise (gap.h).
//  4. Per candidate effect (effect_library.h): its parameters fitted together with k
//  (effect_fit.h).
//  5. Evidence, per candidate against the current model: BIC = chi2 + p*ln(n_eff) (and AIC =
//     chi2 + 2p) on the Gaussian likelihood with the estimated noise and the effective sample
//     count of the filtered data; and a held-out check: time series: fit on the even 0.1 s
//     blocks, score on the odd ones; scalars: leave-one-quantity-out.
//     A candidate is justified when dBIC < -threshold (kSeriesBicThreshold, kScalarBicThreshold),
//     its held-out score improves on the current model's, and it shrinks the gap by at least
//     kMinGapReduction of the current gap. The justified candidate of lowest BIC wins, is added
//     with its fitted parameters, and the search repeats until none is justified.
//  6. The adequacy verdict on the library's final model (adequacy.h): "explained" when its
//     noise-normalised residual is what noise alone gives, else "unexplained".
//  7. Time series left unexplained: discovery of the missing force as generic terms
//     (discovery.h), accepted by the same evidence plus the carry-over to the second cases given;
//     then the verdict again on the final model. Every model run goes through models::Run with
//     DiagnoseOptions::model (effects and terms that model refuses are not tried).
#pragma once

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "core/scenario.h"
#include "diagnose/adequacy.h"
#include "diagnose/discovery.h"
#include "diagnose/gap.h"
#include "diagnose/measured_case.h"
#include "diagnose/model_channels.h"
#include "diagnose/scalar_case.h"
#include "models/model_kind.h"

namespace sideswipe::diagnose {

inline constexpr double kSeriesBicThreshold = 10.0;  ///< "very strong" on the Kass-Raftery scale.
inline constexpr double kScalarBicThreshold = 6.0;   ///< "strong" for a handful of scalars.
inline constexpr double kMinGapReduction = 0.05;     ///< Share of the current gap [-].

struct DiagnoseOptions {
  int max_rounds = 3;            ///< Effects added at most.
  int fit_evaluations = 420;     ///< Model runs per candidate fit.
  int local_runs = 4;            ///< Local optimisations from the best grid starts.
  int heldout_evaluations = 40;  ///< Model runs per held-out refit.
  bool parallel = true;          ///< Fit the candidates on separate threads.
  bool discover = true;          ///< Look for missing terms when the library leaves it unexplained.
  models::ModelKind model = models::ModelKind::kSpring;  ///< The base model.
  DiscoveryOptions discovery;
  /// Called as each stage starts (stage name, model runs so far); may be empty.
  std::function<void(const std::string& stage, int model_runs)> progress;
};

using NamedValues = std::vector<std::pair<std::string, double>>;

struct Candidate {
  int round = 1;
  std::string effect;
  NamedValues parameters;  ///< k_N_per_m and the effect's own.
  int free_parameters = 0;
  double chi2 = 0.0;
  double gap_after = 0.0;
  double delta_aic = 0.0;  ///< Against the current model.
  double delta_bic = 0.0;
  double heldout_current = 0.0;  ///< Held-out score of the current model.
  double heldout = 0.0;          ///< Held-out score with the candidate.
  int evaluations = 0;
  bool justified = false;
  std::string verdict;  ///< Why (not) justified.
};

struct ScalarRow {
  ScalarQuantity quantity;
  double before = 0.0, after = 0.0;  ///< Model values [SI].
};

struct DiagnosisResult {
  std::string case_id;
  std::string mode;                          ///< "time series" or "scalars".
  std::string calibration;                   ///< How the base was calibrated.
  std::string effect = "none";               ///< First effect added, or "none".
  std::vector<std::string> effects;          ///< In the order added (final model).
  std::vector<std::string> library_effects;  ///< Named by the library stage.
  /// Per library effect: why it is a stand-in (StandInReason, "stand-in (parameter at bound):
  /// ..."), "" when its parameters are inside their typical ranges. A case whose library effects
  /// are all stand-ins is "unexplained" after the library, and discovery runs on top of them.
  std::vector<std::string> library_stand_ins;
  NamedValues parameters;  ///< Final model: k and the added effects' parameters.
  double k_scene_N_per_m = 0.0;
  double k_base_N_per_m = 0.0;
  double gap_scene = 0.0;    ///< Scene as given.
  double gap_before = 0.0;   ///< Calibrated base.
  double gap_library = 0.0;  ///< After the library effects.
  double gap_after = 0.0;    ///< Final model (library and discovery).
  std::string model_kind = "spring";
  std::string library_verdict = "explained";  ///< After the library effects only.
  std::string verdict = "explained";          ///< Final model.
  double chi2_per_sample_library = 0.0;
  double chi2_per_sample = 0.0;         ///< Final model; about 1 when explained.
  Adequacy adequacy_library, adequacy;  ///< The verdicts in full.
  NullModel null_model;                 ///< Time series: the null limits.
  DiscoveryResult discovery;            ///< What discovery tried (tried = false: not run).
  std::vector<Discovered> discovered;   ///< Accepted discoveries (empty when none).
  std::vector<std::string> warnings;    ///< Shown on the console and in the report.
  double effective_samples = 0.0;
  std::vector<Candidate> candidates;
  core::Scenario base, final_model;
  // Time series only.
  SeriesData data;
  std::vector<ChannelGap> gaps_before, gaps_after;
  std::vector<ResidualWindow> windows_before, windows_after;
  ChannelGrid base_grid, final_grid;
  // Scalars only.
  std::vector<ScalarRow> scalars;
  double seconds = 0.0;  ///< Wall time of the diagnosis [s].
  int model_runs = 0;
};

/// Runs the workflow on `measured` (time series when present, else the scene's scalars). Throws
/// InputError when the case has neither. `carry_over`: second cases with the same hidden effect
/// (time series) on which discovered terms must carry over.
DiagnosisResult Diagnose(const MeasuredCase& measured, const DiagnoseOptions& options = {},
                         const std::vector<MeasuredCase>& carry_over = {});

/// The library verdict of `model` on a prepared time series (adequacy.h), for callers that have
/// their own fit (the series diagnosis): the null limits are computed for `data`.
Adequacy JudgeModel(const SeriesData& data, const core::Scenario& model, int fitted_parameters,
                    models::ModelKind kind = models::ModelKind::kSpring);

/// The final model as a scene file: the case's scene text with the fitted stiffness, the vehicle
/// paths made absolute and an [effects] section holding the named effects and discovered terms.
std::string FinalSceneToml(const DiagnosisResult& result);

}  // namespace sideswipe::diagnose
