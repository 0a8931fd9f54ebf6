// Presentation of a series diagnosis: see series_report.h.
#include "diagnose/series_report.h"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>

#include "core/units.h"

namespace sideswipe::diagnose {
namespace {

constexpr double kKph = core::units::kKph_mps;
constexpr double kLbfPerIn = core::units::kLbfPerIn_N_per_m;

std::string F(const char* format, ...) __attribute__((format(printf, 1, 2)));
std::string F(const char* format, ...) {
  va_list args;
  va_start(args, format);
  va_list copy;
  va_copy(copy, args);
  const int n = std::vsnprintf(nullptr, 0, format, copy);
  va_end(copy);
  std::string out(static_cast<std::size_t>(std::max(n, 0)) + 1, '\0');
  std::vsnprintf(out.data(), out.size(), format, args);
  va_end(args);
  out.resize(static_cast<std::size_t>(std::max(n, 0)));
  return out;
}

/// Issue 12's goals on the mean absolute error of the Table 3 quantities.
std::optional<double> GoalOf(const std::string& q) {
  if (q == "peak_ax") return 0.05;
  if (q == "peak_ay") return 0.20;
  if (q == "delta_v") return 0.05;
  if (q == "duration") return 0.10;
  return std::nullopt;
}

const char* LabelOf(const std::string& q) {
  if (q == "peak_ax") return "peak a_x";
  if (q == "peak_ay") return "peak a_y";
  if (q == "delta_v") return "delta-V";
  if (q == "duration") return "duration";
  if (q == "damage_length") return "damage length";
  return q.c_str();
}

double Rel(double model, double measured) { return (model - measured) / std::abs(measured); }

std::string Pct(double v) { return F("%+.1f %%", 100.0 * v); }

std::string ShownValue(const ScalarQuantity& q, double si) {
  const double v = si * q.to_unit;
  if (q.unit == "g") return F("%.3f", v);
  if (q.unit == "ms") return F("%.0f", v);
  if (q.unit == "m") return F("%.3f", v);
  if (q.unit == "lbf") return F("%.0f", v);
  return F("%.2f", v);
}

std::string Params(const std::vector<SeriesParameter>& ps) {
  std::string out;
  for (const SeriesParameter& p : ps) {
    out += (out.empty() ? "" : ", ") + p.name + " = " + F("%.4g", p.value);
  }
  return out.empty() ? "-" : out;
}

const SeriesCandidate* CandidateOf(const SeriesResult& r, const std::string& term) {
  const SeriesCandidate* last = nullptr;
  for (const SeriesCandidate& c : r.candidates) {
    if (c.term == term) last = &c;
  }
  return last;
}

std::string CandidateLine(const SeriesResult& r, const std::string& term) {
  const SeriesCandidate* c = CandidateOf(r, term);
  if (!c) return "`" + term + "` was not tried";
  bool added = false;
  for (const std::string& t : r.terms) added = added || t == term;
  // The last round that tried it: the term's own evidence there.
  return "`" + term + "` " + (added ? "**added**" : "not added") + F(" (round %d: ", c->round) +
         Params(c->shared) + F("; dBIC %.1f", c->delta_bic) +
         (c->loo > 0.0 ? F("; leave-one-out %.1f -> %.1f", c->loo_current, c->loo)
                       : std::string()) +
         "; " + c->verdict + ")";
}

const SeriesTestResult* TestOf(const SeriesResult& r, const std::string& id) {
  for (const SeriesTestResult& t : r.tests) {
    if (t.id == id) return &t;
  }
  return nullptr;
}

const SeriesQuantityRow* RowOf(const SeriesTestResult& t, const std::string& q) {
  for (const SeriesQuantityRow& row : t.rows) {
    if (row.quantity.name == q) return &row;
  }
  return nullptr;
}

}  // namespace

std::vector<SeriesErrorSummary> SeriesErrors(const SeriesResult& r) {
  std::vector<SeriesErrorSummary> out;
  for (const char* q : {"peak_ax", "peak_ay", "delta_v", "duration", "damage_length"}) {
    SeriesErrorSummary e;
    e.quantity = q;
    e.goal = GoalOf(q);
    for (const SeriesTestResult& t : r.tests) {
      const SeriesQuantityRow* row = RowOf(t, q);
      if (!row || std::abs(row->quantity.measured) < 1e-12) continue;
      const double m = row->quantity.measured;
      ++e.tests;
      e.paper_mean += Rel(row->paper, m);
      e.paper_abs += std::abs(Rel(row->paper, m));
      e.fitted_mean += Rel(row->fitted, m);
      e.fitted_abs += std::abs(Rel(row->fitted, m));
      if (row->predicted_valid) {
        ++e.predicted_tests;
        e.predicted_mean += Rel(row->predicted, m);
        e.predicted_abs += std::abs(Rel(row->predicted, m));
      }
    }
    if (e.tests == 0) continue;
    e.paper_mean /= e.tests;
    e.paper_abs /= e.tests;
    e.fitted_mean /= e.tests;
    e.fitted_abs /= e.tests;
    if (e.predicted_tests) {
      e.predicted_mean /= e.predicted_tests;
      e.predicted_abs /= e.predicted_tests;
    }
    out.push_back(e);
  }
  return out;
}

bool SeriesMeetsGoals(const std::vector<SeriesErrorSummary>& errors) {
  for (const SeriesErrorSummary& e : errors) {
    if (e.goal && e.fitted_abs > *e.goal) return false;
  }
  return true;
}

std::string SeriesMarkdown(const SeriesResult& r, const std::string& h,
                           const core::PaperReference* paper) {
  std::string md;
  md += h + " What the paper's model misses\n\n";
  md +=
      F("The seven-test series diagnosed together (`sideswipe diagnose --series`, "
        "docs/series.md): one model whose effect parameters are shared by every test, the "
        "contact stiffness k per bumper pair unless the evidence asks for k per test, and the "
        "closing speed of each test fitted around its nominal value with sigma %.2f km/h "
        "(estimate; the paper gives nominal closing speeds). The damage-length uncertainty is "
        "widened by the patch width's (sigma %.3f m, estimate: the paper gives only the "
        "0.10-0.20 m range). Scalars count as z = (model - measured) / uncertainty with the "
        "uncertainties of docs/measured-data.md (0.02 g, 0.3 km/h, 50 ms, 2 cm; Table 4 forces "
        "10 %%). \"Paper's model\" below is the paper's procedure: k of each test tuned to its "
        "damage length, nominal speed, no effect.\n\n",
        r.speed_sigma_kph, r.patch_sigma_m);

  std::string terms;
  for (const std::string& t : r.terms) terms += (terms.empty() ? "" : ", ") + ("`" + t + "`");
  md += F("**Series verdict: %s.** ", r.verdict == "explained" ? "explained" : "UNEXPLAINED");
  md += "Terms the whole series justifies: " + (terms.empty() ? std::string("none") : terms) + ". ";
  md +=
      F("Final chi2 %.1f for %.0f data (scalars, effective samples, the %zu speed priors and any "
        "friction priors) "
        "and %d fitted parameters: the 95 %% point of chi2 for %.0f degrees of freedom is %.1f. "
        "Series base (k per pair, speeds fitted, no effect): chi2 %.1f. Leave-one-test-out "
        "score (sum of the held-out tests' chi2): %.1f at the base, %.1f final. %ld model runs "
        "in %.1f s.\n\n",
        r.chi2_final, r.data_count, r.tests.size(), r.free_parameters,
        r.data_count - r.free_parameters, r.chi2_limit, r.chi2_base, r.loo_base, r.loo_final,
        r.model_runs, r.seconds);

  md += "Shared and per-pair parameters of the final model:\n\n";
  md += "| parameter | scope | value |\n|---|---|---|\n";
  for (const SeriesParameter& p : r.parameters) {
    if (p.name == "closing_speed_kph") continue;
    const std::string bound = p.at_bound ? " (**at the bound of its range**)" : "";
    if (p.name == "k_N_per_m") {
      md += "| k | " + p.scope + F(" | %.0f N/m (%.1f lbf/in)", p.value, p.value / kLbfPerIn) +
            bound + " |\n";
    } else {
      md += "| " + p.name + " | " + p.scope + F(" | %.4g", p.value) +
            (p.sigma > 0.0 ? F(" (prior %.3g +/- %.3g)", p.nominal, p.sigma) : "") + bound + " |\n";
    }
  }
  md += "\n";

  md += h + "# Candidate terms\n\n";
  md +=
      "Each round fits every open term on the whole series (shared parameters once, per-test "
      "speeds and k refitted with them); a term is justified when the series dBIC is below -6 "
      "and the leave-one-test-out score (fit on six, predict the seventh at its nominal speed) "
      "improves.\n\n";
  md +=
      "| round | term | shared parameters | chi2 | free | dBIC | leave-one-out (current -> "
      "with it) | verdict |\n|---|---|---|---|---|---|---|---|\n";
  for (const SeriesCandidate& c : r.candidates) {
    md += F("| %d | %s | ", c.round, c.term.c_str()) + Params(c.shared) +
          F(" | %.1f | %d | %.1f | ", c.chi2, c.free_parameters, c.delta_bic) +
          (c.loo > 0.0 ? F("%.1f -> %.1f", c.loo_current, c.loo) : std::string("-")) + " | " +
          c.verdict + " |\n";
  }
  md += "\n";

  md += h + "# Per test: stiffness, closing speed, chi2\n\n";
  md +=
      "| test | bumper pair | k paper lbf/in | k series lbf/in | speed nominal -> fitted km/h "
      "(z) | chi2 paper / series / predicted | separated (final) | bullet u at end m/s |\n"
      "|---|---|---|---|---|---|---|---|\n";
  for (const SeriesTestResult& t : r.tests) {
    md += "| " + t.id + " | " + t.pair +
          F(" | %.1f | %.1f | %.2f -> %.2f (%+.1f) | %.1f / %.1f / %.1f | %s | %+.3f |\n",
            t.k_paper_N_per_m / kLbfPerIn, t.k_N_per_m / kLbfPerIn, t.speed_nominal_kph,
            t.speed_fitted_kph, (t.speed_fitted_kph - t.speed_nominal_kph) / r.speed_sigma_kph,
            t.chi2_paper, t.chi2_fitted, t.chi2_predicted, t.separated ? "yes" : "no",
            t.bullet_final_u_mps);
  }
  md += "\n";

  md += h + "# Per test and quantity: measured, paper's model, series model, prediction\n\n";
  md +=
      "Series = the final model fitted with the test in the series; predicted = fitted on the "
      "other tests, this one at its nominal speed (k from its pair, or tuned to its damage "
      "length when k is per test: then the damage length is not a prediction, shown in "
      "brackets).\n\n";
  md +=
      "| test | quantity | measured | paper's model | err | series | err | predicted | err |\n"
      "|---|---|---|---|---|---|---|---|---|\n";
  for (const SeriesTestResult& t : r.tests) {
    for (const SeriesQuantityRow& row : t.rows) {
      const ScalarQuantity& q = row.quantity;
      const double m = q.measured;
      const bool rel = std::abs(m) > 1e-12;
      auto err = [&](double v) { return rel ? Pct(Rel(v, m)) : std::string("-"); };
      std::string pred = ShownValue(q, row.predicted);
      if (!row.predicted_valid) pred = "(" + pred + ")";
      md += "| " + t.id + " | " + LabelOf(q.name) + " [" + q.unit + "] | " + ShownValue(q, m) +
            " | " + ShownValue(q, row.paper) + " | " + err(row.paper) + " | " +
            ShownValue(q, row.fitted) + " | " + err(row.fitted) + " | " + pred + " | " +
            (row.predicted_valid ? err(row.predicted) : std::string("-")) + " |\n";
    }
  }
  md += "\n";

  const std::vector<SeriesErrorSummary> errors = SeriesErrors(r);
  md += h + "# Mean errors per quantity\n\n";
  md +=
      "Relative error (model - measured) / |measured| over the tests, mean and mean absolute. "
      "The paper's own figure is for its model's peak a_x (its Fig. 10).\n\n";
  md +=
      "| quantity | paper's own | paper's model here: mean / abs | series: mean / abs | "
      "leave-one-out: mean / abs | goal (abs) | series meets it |\n"
      "|---|---|---|---|---|---|---|\n";
  for (const SeriesErrorSummary& e : errors) {
    std::string own = "-";
    if (paper && e.quantity == "peak_ax") {
      own = Pct(paper->peak_ax_mean_error) + " / " +
            F("%.0f %%", 100 * paper->peak_ax_mean_abs_error);
    }
    md += std::string("| ") + LabelOf(e.quantity) + " | " + own + " | " + Pct(e.paper_mean) +
          " / " + F("%.1f %%", 100 * e.paper_abs) + " | " + Pct(e.fitted_mean) + " / " +
          F("%.1f %%", 100 * e.fitted_abs) + " | " +
          (e.predicted_tests ? Pct(e.predicted_mean) + " / " + F("%.1f %%", 100 * e.predicted_abs)
                             : std::string("-")) +
          " | " + (e.goal ? F("%.0f %%", 100 * *e.goal) : std::string("-")) + " | " +
          (e.goal ? (e.fitted_abs <= *e.goal ? "yes" : "**no**") : "-") + " |\n";
  }
  md += "\n";
  md += SeriesMeetsGoals(errors)
            ? "**Goal met**: the one series model beats every Table 3 goal with its fit.\n\n"
            : "**Goal not met**: the series model misses at least one Table 3 goal (rows marked "
              "**no** above).\n\n";

  md += h + "# The paper's own account, weighed\n\n";
  md +=
      "- *Both cars in neutral, steering fixed*: the tires roll freely, so longitudinal tire "
      "force is only rolling resistance. " +
      CandidateLine(r, "rolling_resistance") + ".\n";
  md +=
      "- *The target rolled on its suspension*: a body moving on its wheels is what "
      "`sprung_mass_compliance` lumps into a lateral compliance (the paper's Discussion asks "
      "for that two-degree-of-freedom body). " +
      CandidateLine(r, "sprung_mass_compliance") + ".\n";
  std::string slow;
  for (const char* id : {"M2", "O2"}) {
    const SeriesTestResult* t = TestOf(r, id);
    if (!t) continue;
    slow +=
        F("%s%s: contact %s, bullet forward speed at the end %+.3f m/s", slow.empty() ? "" : "; ",
          id, t->separated ? "opens" : "stays closed", t->bullet_final_u_mps);
  }
  md +=
      "- *In the slowest tests the suspension's rebound separated the cars and sent them "
      "backward*: the final model in the slowest tests: " +
      (slow.empty() ? std::string("not in this series") : slow) +
      ". The planar model has no roll and no vertical rebound, so a backward end can come only "
      "from the lateral spring's and body's restitution; " +
      CandidateLine(r, "contact_hysteresis") + ".\n";
  std::string bound;
  for (const SeriesTestResult& t : r.tests) {
    const SeriesQuantityRow* dv = RowOf(t, "delta_v");
    if (!dv) continue;
    const double need_kph = t.speed_nominal_kph * dv->quantity.measured / t.bound_nominal_mps;
    if (dv->quantity.measured <= t.bound_nominal_mps) continue;
    bound +=
        F("%s%s: measured %.2f km/h against a bound of %.2f km/h at the nominal %.2f km/h; "
          "the bound reaches it only at %.2f km/h (%+.1f sigma), the series fitted %.2f km/h",
          bound.empty() ? "" : "; ", t.id.c_str(), dv->quantity.measured / kKph,
          t.bound_nominal_mps / kKph, t.speed_nominal_kph, need_kph,
          (need_kph - t.speed_nominal_kph) / r.speed_sigma_kph, t.speed_fitted_kph);
  }
  md +=
      "- *Measured delta-V above the momentum bound in O3 and O4*: along the target's x the "
      "tires exert no force, so no model of this family can give the target more than "
      "m_b / (m_b + m_t) * V cos(15 deg) without a faster bullet, restitution along x or an "
      "accelerometer error. " +
      (bound.empty() ? std::string("No test of this series is above its bound.") : bound + ".") +
      "\n\n";

  md += h + "# What the data cannot decide\n\n";
  md +=
      "- Closing speed against stiffness and effects: a faster bullet and a softer or more "
      "compliant contact both lengthen the damage and raise delta-V. With nominal speeds known "
      "only to the stated sigma, part of what the fit gives to speed could belong to a missing "
      "term, and the other way round; the speed shifts above (z) say how much each test "
      "leaned on its prior.\n";
  md +=
      "- The shape in time: five scalars per test cannot say when the force rises or falls. "
      "Peak a_y, the duration and delta-V constrain a body-on-wheels compliance only through "
      "their sizes; its frequency and damping trade off along a valley, and nothing here "
      "separates the bullet's body from the target's (one frequency and damping serve both).\n";
  md +=
      "- Bumper pair or test: k per pair against k per test is decided by the dBIC row of "
      "`k_per_test` above; the paper's paint (O2, O4) and the instrumented corner (series M) "
      "are not separable from a pair difference with three and four tests.\n";
  std::string mu;
  for (const SeriesParameter& p : r.parameters) {
    if (p.name == "mu_slide") mu += (mu.empty() ? "" : ", ") + F("%.2f (", p.value) + p.scope + ")";
  }
  if (!mu.empty()) {
    md += "- Friction against what it stands in for: the series fits mu_slide " + mu + ";" +
          (paper ? F(" the instrumented bumper measured %.2f (M2) and %.2f (M4) (Table 4).",
                     paper->mu_slide_M2, paper->mu_slide_M4)
                 : std::string()) +
          " A friction well above the measured one raises the pulse and delta-V the way a "
          "missing push along x would (restitution of the bumper's pocketing, a faster bullet); "
          "the scalars cannot tell these apart.\n";
  }
  double peak_paper = 0.0, peak_fitted = 0.0;
  int peak_n = 0;
  for (const SeriesTestResult& t : r.tests) {
    const SeriesQuantityRow* dv = RowOf(t, "delta_v");
    if (!dv || std::abs(dv->quantity.measured) < 1e-12) continue;
    peak_paper += std::abs(Rel(t.delta_v_peak_paper_mps, dv->quantity.measured));
    peak_fitted += std::abs(Rel(t.delta_v_peak_fitted_mps, dv->quantity.measured));
    ++peak_n;
  }
  if (peak_n > 0) {
    md +=
        F("- Delta-V as the paper measured it: the model's delta-V is taken at the first common "
          "velocity; read as the largest change over the run (what an integrated accelerometer "
          "shows), its mean absolute error would be %.1f %% for the paper's model and %.1f %% "
          "for the series model. Which reading Table 3 holds the paper does not say.\n",
          100.0 * peak_paper / peak_n, 100.0 * peak_fitted / peak_n);
  }
  md +=
      "- Duration as the paper measured it: Table 3's dt is read off filtered accelerations; "
      "the model's is the time to the first common velocity. A systematic difference in "
      "definition looks like a missing term and cannot be told apart from one with these "
      "data.\n\n";
  return md;
}

}  // namespace sideswipe::diagnose
