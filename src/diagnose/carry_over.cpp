// The carry-over rule of discovery: see carry_over.h.
#include "diagnose/carry_over.h"

#include <algorithm>
#include <cmath>

#include "core/text_format.h"
#include "studies/input_draws.h"

namespace sideswipe::diagnose {
namespace {

/// Independent samples of one channel's residual `z` (noise-weighted): its count over 1 + 2 * the
/// sum of its autocorrelations about zero, summed while they stay positive.
double IndependentSamples(const std::vector<double>& z) {
  const std::size_t n = z.size();
  double s0 = 0.0;
  for (double v : z) s0 += v * v;
  if (n < 2 || !(s0 > 0.0)) return static_cast<double>(n);
  double sum = 0.0;
  for (std::size_t lag = 1; lag < n; ++lag) {
    double s = 0.0;
    for (std::size_t i = 0; i + lag < n; ++i) s += z[i] * z[i + lag];
    const double rho = s / s0;
    if (!(rho > 0.0)) break;
    sum += rho;
  }
  return static_cast<double>(n) / (1.0 + 2.0 * sum);
}

}  // namespace

double ChiSquareQuantile(int dof, double p) {
  if (dof <= 0) return 0.0;
  if (dof == 1) {
    const double z = studies::NormalQuantile(0.5 * (1.0 + p));
    return z * z;
  }
  if (dof == 2) return -2.0 * std::log(1.0 - p);
  const double z = studies::NormalQuantile(p);
  const double a = 2.0 / (9.0 * dof);
  return dof * std::pow(1.0 - a + z * std::sqrt(a), 3);
}

std::vector<ChannelScore> ScoreChannels(const SeriesData& data, const ChannelGrid& model) {
  std::vector<ChannelScore> out;
  for (const ChannelData& ch : data.channels) {
    std::vector<double> z;
    z.reserve(ch.t_s.size());
    double sum = 0.0;
    for (std::size_t i = 0; i < ch.t_s.size(); ++i) {
      z.push_back((model.At(ch.channel, ch.t_s[i]) - ch.value[i]) / ch.sigma);
      sum += z.back() * z.back();
    }
    ChannelScore c;
    c.chi2 = ch.weight * sum;
    c.n_eff = std::max(ch.weight * static_cast<double>(ch.t_s.size()), 1.0);
    c.n_res = std::clamp(IndependentSamples(z), 1.0, c.n_eff);
    out.push_back(c);
  }
  return out;
}

std::string CarryOverTest::Describe() const {
  const double drop = chi2_without > 0.0 ? (chi2_without - chi2_with) / chi2_without : 0.0;
  return core::Format("chi2 %.0f -> %.0f (%.1f %%), T %.1f %s %.1f (n_res %.0f of n_eff %.0f)",
                      chi2_without, chi2_with, 100.0 * drop, statistic, passed ? ">" : "<=", limit,
                      independent_count, effective_count);
}

CarryOverTest JudgeCarryOver(const CarryOverScore& without, const CarryOverScore& with, int terms) {
  CarryOverTest t;
  t.chi2_without = without.chi2;
  t.chi2_with = with.chi2;
  t.terms = terms;
  t.limit = ChiSquareQuantile(std::max(terms, 1), kCarryOverLevel);
  const bool same = without.channels.size() == with.channels.size();
  for (std::size_t c = 0; same && c < without.channels.size(); ++c) {
    const ChannelScore& w0 = without.channels[c];
    const double dispersion = std::max(1.0, w0.chi2 / w0.n_eff);
    t.statistic += (w0.chi2 - with.channels[c].chi2) * (w0.n_res / w0.n_eff) / dispersion;
    t.effective_count += w0.n_eff;
    t.independent_count += w0.n_res;
  }
  // A failed run (no channels) never carries over.
  t.passed = same && !without.channels.empty() && terms > 0 && t.statistic > t.limit;
  return t;
}

CarryOverScore ScoreCarryOverCase(const CarryOverCase& c,
                                  const std::vector<core::GenericTerm>& terms, int evaluations) {
  core::Scenario s = c.scene;
  for (const core::GenericTerm& t : terms) s.effects.terms.push_back(t);
  const Objective chi2 = [&c](const core::Scenario& m) { return Chi2(*c.data, c.grid(m)); };
  const FitOutcome f = FitParameters(s, {c.k}, chi2, evaluations);
  CarryOverScore out;
  out.chi2 = f.objective;
  out.k_N_per_m = f.values.empty() ? c.k.start : f.values[0];
  out.evaluations = f.evaluations + 1;
  try {
    out.channels = ScoreChannels(*c.data, c.grid(f.scenario));
  } catch (const std::exception&) {
    out.channels.clear();  // a run that fails: JudgeCarryOver never passes it
  }
  return out;
}

CarryOverTest TestCarryOver(const CarryOverCase& c, const std::vector<core::GenericTerm>& before,
                            const std::vector<core::GenericTerm>& added, int evaluations,
                            int* model_runs) {
  std::vector<core::GenericTerm> with = before;
  with.insert(with.end(), added.begin(), added.end());
  const CarryOverScore s0 = ScoreCarryOverCase(c, before, evaluations);
  const CarryOverScore s1 = ScoreCarryOverCase(c, with, evaluations);
  if (model_runs) *model_runs += s0.evaluations + s1.evaluations;
  return JudgeCarryOver(s0, s1, static_cast<int>(added.size()));
}

CarryOverOutcome CheckCarryOver(const std::vector<CarryOverCase>& cases,
                                const std::vector<core::GenericTerm>& chosen, int evaluations) {
  CarryOverOutcome out;
  out.kept = chosen;
  for (const CarryOverCase& c : cases) {
    auto score = [&](const std::vector<core::GenericTerm>& terms) {
      const CarryOverScore s = ScoreCarryOverCase(c, terms, evaluations);
      out.model_runs += s.evaluations;
      return s;
    };
    const CarryOverScore start = score({});
    CarryOverScore all = score(out.kept);
    for (std::size_t i = out.kept.size(); out.kept.size() > 1 && i-- > 0;) {
      std::vector<core::GenericTerm> without = out.kept;
      without.erase(without.begin() + static_cast<long>(i));
      const CarryOverScore s = score(without);
      if (!JudgeCarryOver(s, all, 1).passed) {
        out.dropped.push_back(out.kept[i]);
        out.kept = without;
        all = s;
      }
    }
    const CarryOverTest t = JudgeCarryOver(start, all, static_cast<int>(out.kept.size()));
    out.passed += t.passed ? 1 : 0;
    out.tests.push_back(t);
    out.summary += (out.summary.empty() ? "" : "; ") + c.scene.id + ": " + t.Describe() +
                   (t.passed ? "" : ", no more than noise could give");
  }
  return out;
}

}  // namespace sideswipe::diagnose
