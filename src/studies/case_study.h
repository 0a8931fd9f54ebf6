// What `sideswipe case` computes for one real case (docs/case.md; issue 14): the posterior
// reconstruction of the closing speed (posterior.h) from every [evidence] item the spring model
// can compute, under the case's prior on speed and its [uncertainty]; when the case leaves a car's
// braking open ([braking_question], core/braking_question_section.h), that posterior under each
// hypothesis, their marginal likelihoods and which the evidence favours (the favoured one is the
// case's answer); the median case (the weighted sample nearest the posterior median) run with its
// time histories; the sensitivity tornado around it (sensitivity.h); the crush model's and the 3-D
// scene's answers beside the spring model's (the approach speed each needs to reproduce the
// damage at the median case's inputs, through models::Run); and each evidence item beside the
// posterior's interval for it. Computes only; report/case_report.h formats it.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/scenario.h"
#include "models/model_kind.h"
#include "studies/posterior.h"
#include "studies/scene_run.h"
#include "studies/sensitivity.h"
#include "studies/speed_for_angle.h"

namespace sideswipe::studies {

/// Settings of a case study.
struct CaseOptions {
  int samples = 400;         ///< Posterior samples per reconstruction, > 0.
  std::uint64_t seed = 1;    ///< Seed of the reconstruction.
  int threads = 2;           ///< Worker threads, >= 1.
  bool other_models = true;  ///< Solve the crush model's and the 3-D scene's speeds as well.
  /// Called on the calling thread with a short description of the step that starts.
  std::function<void(const std::string&)> step;
  /// Passed to the reconstruction (samples done, samples in total).
  std::function<void(int, int)> progress;
};

/// An effective sample size below this makes the answer say its interval rests on few samples.
inline constexpr double kCaseMinEffectiveSamples = 30.0;

/// One model's answer at the median case's inputs.
struct ModelAnswer {
  models::ModelKind model = models::ModelKind::kSpring;
  bool ran = false;       ///< A speed was solved and run.
  std::string note;       ///< Why not (refused, no speed in range); "" when ran.
  SpeedSolution speed;    ///< The approach speed that reproduces the damage.
  core::Summary summary;  ///< The run at that speed.
};

/// One evidence item and what the reconstruction says of it.
struct EvidenceCheck {
  std::string name;         ///< e.g. "target delta-V".
  std::string unit;         ///< Display unit, e.g. "km/h".
  double measured = 0.0;    ///< In the display unit.
  double spread = 0.0;      ///< Its sd or half range (display unit); 0: exact or none given.
  std::string spread_kind;  ///< "sd", "half range", "exact" or "none given".
  /// How it enters: "matched" (the root solve's damage), "likelihood", "prior of the patch
  /// width", "crush model only", "checked" (a [measured] value without uncertainty).
  std::string use;
  std::optional<Percentiles> model;  ///< The posterior's 5/50/95 % (display unit).
  /// "inside", "below", "above" the posterior's 5-95 % interval, or what it is ("matched").
  std::string verdict;
};

/// One hypothesis of the braking question and its posterior.
struct BrakingAnswer {
  std::string label;    ///< As the case file writes it.
  std::string written;  ///< Its driver keys ("" for none).
  bool solved = false;  ///< Some sample reproduces the evidence.
  std::string note;     ///< Why not ("" when solved).
  PosteriorResult posterior;
  /// Posterior probability of the hypothesis with equal prior odds: its marginal likelihood over
  /// the sum of all hypotheses' [-].
  double probability = 0.0;
  /// log10 of its Bayes factor against the favoured hypothesis (0 for that one; -inf unsolved).
  double log10_bayes_factor = 0.0;
};

struct CaseStudy {
  /// The case as loaded; with an open braking question, the favoured hypothesis applied.
  core::Scenario scenario;
  core::EvidenceParams evidence;  ///< Every item the case gives (posterior.h EvidenceOf).
  /// The spring model's posterior; meaningful when no_solution is empty.
  PosteriorResult reconstruction;
  /// Non-empty when no sample reproduces the evidence: the plain answer (no closing speed in
  /// the prior reproduces the damage with these inputs).
  std::string no_solution;
  /// True when no_solution says the evidence was not matched (every run finished and none
  /// reproduced it); false when the reconstruction could not answer for another reason (too few
  /// effective samples), which is not a fact about the evidence.
  bool evidence_unmatched = false;
  /// Non-empty when the posterior's effective sample size is below kCaseMinEffectiveSamples.
  std::string few_samples;
  /// Non-empty when the prior on the striking car's speed rules out a whole family of
  /// configurations: a striker slower than the moving struck car (or faster), one sentence.
  std::string prior_excludes;

  int median_sample = -1;                       ///< Index of the median case's sample; -1: none.
  std::optional<SceneRun> median;               ///< The median case, spring model, forces recorded.
  std::optional<SensitivityStudy> sensitivity;  ///< Around the median case.
  std::string sensitivity_note;                 ///< Why it is missing.
  std::vector<ModelAnswer> models;              ///< spring, then smac and scene3d.
  std::vector<EvidenceCheck> evidence_checks;
  /// The braking question: one answer per hypothesis (empty when the case fixes the braking).
  std::vector<BrakingAnswer> braking;
  int favoured = -1;  ///< Index of the favoured hypothesis in `braking`; -1: none.
  /// What the braking part says: the verdict with its Bayes factor, or why there is none.
  std::string braking_note;
};

/// The scene of `scenario` with sample `s`'s inputs and solved approach speed.
core::Scenario SampleScenario(const core::Scenario& scenario, const PosteriorResult& result,
                              const PosteriorSample& s);

/// The uniform prior on the striking car's approach speed a case states [m/s]: [evidence]
/// approach_speed_prior, else the struck car's speed + 0.5 to + 60 km/h.
std::array<double, 2> CaseSpeedPrior_mps(const core::Scenario& scenario);

/// The sentence that says which family of configurations `prior_mps` rules out for a struck car
/// moving at `target_speed_mps` (a striker slower than it, or faster); "" when the prior spans
/// the struck car's speed or the struck car stood still.
std::string PriorExclusion(const std::array<double, 2>& prior_mps, double target_speed_mps,
                           bool default_prior);

/// The words of a Bayes factor `k` >= 1 on Kass and Raftery's scale ("not worth more than a bare
/// mention" below 3, "positive" to 20, "strong" to 150, "very strong" above).
std::string BayesFactorWords(double k);

/// Runs every part of the case study on `scenario`. Throws InputError for a case without a damage
/// length, evidence the spring model cannot weigh in a way the case needs, or bad options; a part
/// that cannot run (no solution, a model that refuses the case) is a note in the result.
CaseStudy RunCaseStudy(const core::Scenario& scenario, const CaseOptions& options);

}  // namespace sideswipe::studies
