// The adequacy verdict (docs/diagnosis.md "The verdict"): does a model explain the data down to
// the noise? Judged on the noise-normalised residual, never on NRMSE:
//  - chi2 per effective independent sample, chi2 / (n_eff - p) with chi2 of gap.h and p the
//    fitted parameters, against its spread under noise alone. That spread is wider than a chi2's
//    because the noise itself is estimated from a short pre-contact record (about 200 samples at
//    40 Hz are a dozen independent ones): the ratio is F-like, chi2_nu/nu over chi2_m/m, and the
//    pre-contact mean (the offset) carries its own error into every later sample.
//  - the longest window where |residual| stays above kWindowSigmas noise sigmas, over all
//    channels and times, against the longest such run noise alone gives.
// Both limits come from one Monte Carlo of the null case with this case's sampling (NullModel):
// white noise through the scene's low-pass filter, offset and sigma re-estimated from a
// pre-contact stretch as long as the data's, the residual scored exactly as the data are. Each
// test is set at kNullQuantile, so noise-only data are called "unexplained" at most about
// 2 * (1 - kNullQuantile) of the time (measured on 40 seeds: docs/diagnosis.md).
// Scalars: the plain chi2 of the z-scores (stated uncertainties, not estimated) on n - p degrees
// of freedom at kScalarQuantile.
#pragma once

#include <string>
#include <vector>

#include "diagnose/gap.h"

namespace sideswipe::diagnose {

inline constexpr double kNullQuantile = 0.975;   ///< Per test; two tests: <= 5 % false alarms.
inline constexpr double kScalarQuantile = 0.95;  ///< Scalars: one test.
inline constexpr int kNullDraws = 600;           ///< Monte Carlo draws of the null.

/// The null distribution of the two statistics for one case's sampling.
struct NullModel {
  double chi2_limit = 0.0;                 ///< kNullQuantile of chi2 per effective sample [-].
  double chi2_mean = 1.0;                  ///< Its mean under noise alone [-].
  double run_limit_s = 0.0;                ///< kNullQuantile of the longest run above 3 sigma [s].
  std::vector<double> channel_chi2_limit;  ///< Per channel of SeriesData::channels [-].
  int draws = 0;
};

/// Monte Carlo of the null for `data` (its channels, sample counts, rate, pre-contact counts) and
/// the filter at `filter_hz`; seeded, so a case always gets the same limits.
NullModel CalibrateNull(const SeriesData& data, double filter_hz, int draws = kNullDraws);

struct Adequacy {
  bool explained = true;
  std::string verdict = "explained";    ///< "explained" or "unexplained".
  double chi2_per_sample = 0.0;         ///< chi2 / (n_eff - p) [-].
  double chi2_limit = 0.0;              ///< Null limit of it [-].
  double chi2_null_mean = 1.0;          ///< Null mean of it [-].
  double longest_run_s = 0.0;           ///< Longest window above 3 sigma [s].
  double run_limit_s = 0.0;             ///< Null limit of it [s].
  std::vector<ResidualWindow> windows;  ///< Windows longer than the run limit.
  std::vector<std::string> channels;    ///< Channels that fail (own chi2 or a long window).
  std::string reason;                   ///< One line: why.
};

/// Verdict on `model` against `data` with `fitted_parameters` fitted.
Adequacy JudgeSeries(const SeriesData& data, const ChannelGrid& model, int fitted_parameters,
                     const NullModel& null);
/// Verdict on scalar z-scores ((model - measured) / uncertainty).
Adequacy JudgeScalars(const std::vector<double>& z, int fitted_parameters);

/// Quantile `q` of the chi-square distribution with `nu` degrees of freedom (Wilson-Hilferty).
double ChiSquareQuantile(double nu, double q);

}  // namespace sideswipe::diagnose
