// The carry-over rule of discovery (docs/diagnosis.md "Evidence rules"): terms found on a first
// case, their coefficients fixed and only the contact stiffness k refitted, must improve a second
// case (the same hidden effect, another test or speed) by more than noise could give.
//
// A likelihood-ratio test on the second case's own noise. Its residual without the terms is
// taken as the noise the terms must beat: far from its measurement noise, a channel's residual is
// both larger than the noise (dispersion phi_c = chi2_c / n_eff_c, at least 1) and more
// correlated (it holds n_res_c independent samples, counted from its own autocorrelation, at most
// the n_eff_c of the filtered noise). In those units the chi2 drop is
//   T = sum over the channels c of (chi2_c,0 - chi2_c,1) * (n_res_c / n_eff_c) / phi_c,
// which on a channel far from its noise is n_res_c times its relative drop, and at the noise
// (phi_c = 1, n_res_c = n_eff_c) the plain drop. The terms carry over when T exceeds the
// kCarryOverLevel point of the chi2 distribution with one degree of freedom per term (a
// quasi-likelihood ratio test with the dispersion estimated from the residual: McCullagh and
// Nelder, Generalized Linear Models, 2nd ed., ch. 9; the count of a correlated residual is its
// sample count over its integrated autocorrelation time, summed up to the first lag where the
// autocorrelation is no longer positive, after Geyer's initial positive sequence, Statistical
// Science 7, 1992).
// The rule it replaces asked for a drop of ln n_eff per term, met trivially by a 0.2 % drop
// when the second case is itself far from its noise.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "core/generic_terms.h"
#include "core/scenario.h"
#include "diagnose/effect_fit.h"
#include "diagnose/gap.h"
#include "diagnose/model_channels.h"

namespace sideswipe::diagnose {

/// Level of the test: a term that does nothing on the second case carries over at most 1 % of
/// the time (per term).
inline constexpr double kCarryOverLevel = 0.99;

/// The upper `p` point of the chi2 distribution with `dof` degrees of freedom (exact for 1 and 2,
/// Wilson-Hilferty otherwise: within 0.3 % at 3 and above for p = 0.99).
double ChiSquareQuantile(int dof, double p);

/// One channel of a case scored for the carry-over.
struct ChannelScore {
  double chi2 = 0.0;   ///< Its share of Chi2 [-].
  double n_eff = 0.0;  ///< Effective samples of its noise [-].
  /// Independent samples of its residual: its samples over the residual's integrated
  /// autocorrelation time (about zero, not the residual's mean, so that a systematic error
  /// counts as one), within [1, n_eff] [-].
  double n_res = 0.0;
};

/// Per channel of `data`: the chi2 share, n_eff and n_res of `model`'s residual.
std::vector<ChannelScore> ScoreChannels(const SeriesData& data, const ChannelGrid& model);

/// A score of a case: chi2 with k refitted, per channel.
struct CarryOverScore {
  double chi2 = 0.0;
  std::vector<ChannelScore> channels;
  double k_N_per_m = 0.0;
  int evaluations = 0;
};

/// One likelihood-ratio test of the carry-over (header comment).
struct CarryOverTest {
  double chi2_without = 0.0;       ///< Second case without the terms, k refitted [-].
  double chi2_with = 0.0;          ///< With them (coefficients fixed), k refitted [-].
  double effective_count = 0.0;    ///< Sum of n_eff_c [-].
  double independent_count = 0.0;  ///< Sum of n_res_c without the terms [-].
  double statistic = 0.0;          ///< T [-].
  double limit = 0.0;              ///< ChiSquareQuantile(terms, kCarryOverLevel) [-].
  int terms = 0;
  bool passed = false;
  /// chi2 before and after, the relative drop, T against its limit.
  std::string Describe() const;
};

/// The test of `terms` terms from the scores without and with them (the same channels).
CarryOverTest JudgeCarryOver(const CarryOverScore& without, const CarryOverScore& with, int terms);

/// A second case as the carry-over scores it.
struct CarryOverCase {
  const SeriesData* data = nullptr;
  std::function<ChannelGrid(const core::Scenario&)> grid;  ///< Model channels on its grid.
  core::Scenario scene;  ///< With the starting model's effects and terms.
  FitParam k;            ///< The stiffness, refitted in every score.
};

/// Scores `c` with `terms` appended to its scene's terms (coefficients fixed), k refitted with at
/// most `evaluations` model runs.
CarryOverScore ScoreCarryOverCase(const CarryOverCase& c,
                                  const std::vector<core::GenericTerm>& terms, int evaluations);

/// The test of `added` on `c` over the `before` terms (both scored by ScoreCarryOverCase).
CarryOverTest TestCarryOver(const CarryOverCase& c, const std::vector<core::GenericTerm>& before,
                            const std::vector<core::GenericTerm>& added, int evaluations,
                            int* model_runs = nullptr);

/// The carry-over of the discovered terms to every second case (docs/diagnosis.md "Evidence
/// rules").
struct CarryOverOutcome {
  std::vector<core::GenericTerm> kept;     ///< The terms that carry over, in the order chosen.
  std::vector<core::GenericTerm> dropped;  ///< Those a second case rejected.
  int passed = 0;                          ///< Second cases on which the kept terms pass.
  std::vector<CarryOverTest> tests;        ///< Per second case: the kept terms' test.
  std::string summary;                     ///< Per second case: its id and its test.
  int model_runs = 0;
};

/// On each case in turn: a term whose removal leaves that case not significantly worse (the test
/// of the term alone over the others fails) is dropped, last chosen first; then the terms left
/// must pass the test over the starting model (one degree of freedom per term).
CarryOverOutcome CheckCarryOver(const std::vector<CarryOverCase>& cases,
                                const std::vector<core::GenericTerm>& chosen, int evaluations);

}  // namespace sideswipe::diagnose
