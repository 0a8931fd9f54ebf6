// Presentation of a series diagnosis: see series_markdown.h.
#include "report/series_markdown.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/text_format.h"
#include "core/units.h"

namespace sideswipe::report {
using diagnose::Discovered;
using diagnose::DiscoveredTerm;
using diagnose::kDegenerateCosine;
using diagnose::kSeriesScreenedCandidates;
using diagnose::ScalarQuantity;
using diagnose::SeriesCandidate;
using diagnose::SeriesCorrelation;
using diagnose::SeriesLimit;
using diagnose::SeriesParameter;
using diagnose::SeriesPhase;
using diagnose::SeriesQuantityRow;
using diagnose::SeriesResult;
using diagnose::SeriesScreenedTerm;
using diagnose::SeriesTestResult;

namespace {

constexpr double kKph = core::units::kKph_mps;
constexpr double kLbfPerIn = core::units::kLbfPerIn_N_per_m;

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

std::string Pct(double v) { return core::Format("%+.1f %%", 100.0 * v); }

std::string ShownValue(const ScalarQuantity& q, double si) {
  const double v = si * q.to_unit;
  if (q.unit == "g") return core::Format("%.3f", v);
  if (q.unit == "ms") return core::Format("%.0f", v);
  if (q.unit == "m") return core::Format("%.3f", v);
  if (q.unit == "lbf") return core::Format("%.0f", v);
  return core::Format("%.2f", v);
}

std::string Params(const std::vector<SeriesParameter>& ps) {
  std::string out;
  for (const SeriesParameter& p : ps) {
    out += (out.empty() ? "" : ", ") + p.name + " = " + core::Format("%.4g", p.value);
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
  if (!c->refused.empty() || c->failed) {
    return "`" + term + "` not added (" + core::Format("round %d: ", c->round) + c->verdict + ")";
  }
  return "`" + term + "` " + (added ? "**added**" : "not added") +
         core::Format(" (round %d: ", c->round) + Params(c->shared) +
         core::Format("; dBIC %.1f", c->delta_bic) +
         (c->loo > 0.0 ? core::Format("; leave-one-out %.1f -> %.1f", c->loo_current, c->loo)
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

/// The screened generic terms and the discovered ones (docs/series.md "Discovery").
std::string DiscoveryMarkdown(const SeriesResult& r, const std::string& h) {
  if (r.screened.empty()) return "";
  std::string md = h + "# Discovery: generic terms with one coefficient for the series\n\n";
  md += core::Format(
      "Each round screens every generic term (each feature of the term library at each place: "
      "bullet or target x, y, yaw; contact normal or tangential) with one coefficient shared by "
      "all the tests: a probe run of every test gives the term's effect on the series residual, "
      "every fitted parameter of the current model (speeds, k, friction, effects) is projected "
      "out, and the %d terms of largest linearised chi2 drop are fitted in full as candidates "
      "of the round above, by the same dBIC and leave-one-test-out rules. The best screened "
      "terms per round:\n\n",
      kSeriesScreenedCandidates);
  md +=
      "| round | term | linearised chi2 drop | coefficient (linear estimate) | cannot be told "
      "apart from |\n|---|---|---|---|---|\n";
  for (const SeriesScreenedTerm& t : r.screened) {
    if (t.delta_chi2 < 0.5) continue;
    md += core::Format("| %d | `%s` | %.1f | %.3g %s | %zu term(s) |\n", t.round, t.term.c_str(),
                       t.delta_chi2, t.coefficient, t.unit.c_str(), t.degenerate_with.size());
  }
  md += "\n";
  if (r.discovered.empty()) {
    md +=
        "**Nothing discovered**: no generic term with one coefficient for the series passed "
        "both the dBIC and the leave-one-test-out rule (rows `term_...` in the candidates "
        "table).\n\n";
    return md;
  }
  for (const Discovered& d : r.discovered) {
    std::string terms;
    for (const DiscoveredTerm& t : d.terms) {
      terms += (terms.empty() ? "" : " + ") +
               core::Format("(%.4g +/- %.2g) %s * ", t.coefficient, t.std_error, t.unit.c_str()) +
               "`" + t.name + "`";
    }
    std::string weigh;
    if (d.acts_on != "contact") {
      weigh = " This force acts on the " + d.acts_on +
              " alone, with no reaction on the other car: it is not a force between the cars. " +
              (d.direction == "x"
                   ? "Along x, where the tires in neutral push nothing but rolling resistance, it "
                     "adds momentum the collision cannot supply, so it stands for what no force of "
                     "this pair explains (a bullet faster than the speed prior allows, restitution "
                     "along x, the accelerometers), not for a property of the cars."
                   : "The tires could supply such a force only through their slip.");
    } else if (d.direction == "tangential") {
      for (const DiscoveredTerm& t : d.terms) {
        if (t.name == "fn")
          weigh = core::Format(
              " It adds %.2f to the scenes' friction coefficient between the cars; the Table "
              "4 instrumented bumper measured 0.40 and 0.52, so a total this far above them is "
              "the fit standing in for something else that pushes the target along x.",
              t.coefficient);
      }
    }
    md += "**Discovered** on the " + d.acts_on + " (" + d.direction + "): " + terms + ". " +
          d.interpretation +
          core::Format(". RMS z over the series %.2f before discovery, %.2f after.", d.gap_before,
                       d.gap_after) +
          weigh + "\n\n";
  }
  return md;
}

/// Per test: the measured delta-V against the momentum bound at the nominal speed.
std::string MomentumBoundMarkdown(const SeriesResult& r, const std::string& h) {
  std::string md = h + "# Delta-V against the momentum bound\n\n";
  md +=
      "With both cars in neutral the tires push nothing along the target's x, so the target "
      "can gain at most its share of the bullet's momentum along x: dV <= m_b / (m_b + m_t) * "
      "V cos(angle), reached when the cars move together with no restitution along x. A "
      "measured delta-V above the bound is out of reach of every force the model may add "
      "between the cars or on the target's sides; only a faster bullet (the speed column), "
      "restitution along x or a measurement error closes it.\n\n";
  md +=
      "| test | measured dV km/h | bound at nominal km/h | measured - bound | speed the bound "
      "needs km/h (z) | paper's model dV | series dV |\n|---|---|---|---|---|---|---|\n";
  for (const SeriesTestResult& t : r.tests) {
    const SeriesQuantityRow* dv = RowOf(t, "delta_v");
    if (!dv || !(t.bound_nominal_mps > 0.0)) continue;
    const double m = dv->quantity.measured;
    const double need_kph = t.speed_nominal_kph * m / t.bound_nominal_mps;
    md += core::Format(
        "| %s | %.2f | %.2f | %+.2f km/h (%+.1f %%) | %.2f (%+.1f) | %.2f (%.0f %% of bound) | "
        "%.2f (%.0f %% of bound) |\n",
        t.id.c_str(), m / kKph, t.bound_nominal_mps / kKph, (m - t.bound_nominal_mps) / kKph,
        100.0 * (m - t.bound_nominal_mps) / t.bound_nominal_mps, need_kph,
        (need_kph - t.speed_nominal_kph) / r.speed_sigma_kph, dv->paper / kKph,
        100.0 * dv->paper / t.bound_nominal_mps, dv->fitted / kKph,
        100.0 * dv->fitted / t.bound_nominal_mps);
  }
  md += "\n";
  return md;
}

/// The final model's target roll per test, when it rolls.
std::string RollLine(const SeriesResult& r) {
  std::string out;
  for (const SeriesTestResult& t : r.tests) {
    if (t.target_peak_roll_rad == 0.0) continue;
    out += (out.empty() ? "" : ", ") + t.id +
           core::Format(" %.1f deg", std::abs(t.target_peak_roll_rad) * 180.0 / std::numbers::pi);
  }
  return out.empty() ? out : "; the final model's largest target roll: " + out;
}

/// Whether the selection survived the stability runs (docs/diagnosis.md "A stable series
/// selection"), with every selection they gave when it did not.
std::string SelectionNote(const SeriesResult& r) {
  auto list = [](const std::vector<std::string>& v, const char* sep, bool code) {
    std::string out;
    for (const std::string& x : v) out += (out.empty() ? "" : sep) + (code ? "`" + x + "`" : x);
    return out.empty() ? std::string("none") : out;
  };
  if (r.selection == "not checked") {
    return "Selection stability: not checked (no stability runs asked for: "
           "`reproduce --series-stability-runs 5` or `diagnose --series --stability-runs 5`; "
           "docs/diagnosis.md \"A stable series selection\" has the paper's seven tests "
           "checked).\n\n";
  }
  std::string md;
  if (r.selection == "stable") {
    md += core::Format(
        "**Selection stable:** the %zu stability runs (the run above and its perturbations: "
        "other seeds of the extra starts, the inputs perturbed at 1e-9 relative, the other start "
        "order; %.1f s more) all give these terms.\n\n",
        r.stability.size(), r.stability_seconds);
    return md;
  }
  md += core::Format(
      "**Selection undecided:** the %zu stability runs (%.1f s more) give %zu different "
      "selections under perturbations far below the data's uncertainties (they agree on the "
      "first %zu term(s): %s). The choice is the search's path, not a finding of the data; the "
      "terms above are only the first run's.\n\n| selection | chi2 | leave-one-out | runs "
      "|\n|---|---|---|---|\n",
      r.stability.size(), r.stability_seconds, r.selection_candidates.size(),
      r.selection_common_terms.size(), list(r.selection_common_terms, ", ", true).c_str());
  for (const diagnose::SeriesSelectionCandidate& c : r.selection_candidates) {
    md += "| " + list(c.terms, ", ", true) +
          core::Format(" | %.1f | %.1f | ", c.chi2_final, c.loo_final) + list(c.runs, "; ", false) +
          " |\n";
  }
  return md + "\n";
}

/// What a parameter at the bound of its range says: the data ask for a value the range (a
/// physical one) does not allow. The range is reported, not widened.
std::string BoundNotes(const SeriesResult& r) {
  std::string md;
  for (const SeriesParameter& p : r.parameters) {
    if (!p.at_bound || p.name == "closing_speed_kph" || p.name == "k_N_per_m") continue;
    std::string why;
    if (p.name == "fs_hz" || p.name == "fr_hz") {
      why = core::Format(
          "the data ask for a body-on-wheels frequency below %.2g Hz, softer than any car's "
          "(a body's ride frequency is about 1-1.5 Hz). The range is not widened: in a model "
          "whose forces scale with the closing speed the duration is one per bumper pair, and "
          "a slower body is the only way such a model lengthens the contact towards Table 3's "
          "0.82-1.10 s (\"What limits the fit\" below). The body term stands in part for the "
          "duration's definition, not only for the cars",
          p.value);
    } else if (p.name == "zeta_s" || p.name == "zeta_r") {
      why = core::Format(
          "the least damping the range allows (%.2g): the data ask for a body that gives back "
          "what it stores, more rebound than the damping of a car's suspension",
          p.value);
    } else {
      why = "the data ask for a value beyond the range the library searches";
    }
    md += "- `" + p.name + "` at the bound of its range: " + why + ".\n";
  }
  return md.empty() ? md : md + "\n";
}

/// The floors of series_limits.h beside what the series reached.
std::string LimitsMarkdown(const SeriesResult& r, const std::vector<SeriesErrorSummary>& errors,
                           const std::string& h) {
  if (r.limits.empty()) return "";
  std::string md = h + "# What limits the fit\n\n";
  md +=
      "A linear contact spring, a linear body compliance and a friction proportional to the "
      "normal force, with the tires in neutral, give forces that scale with the closing speed: "
      "the target's peak a_x and delta-V grow in proportion to it and the duration does not "
      "change with it (the series model's durations above are one per bumper pair). The "
      "measurements alone then fix the smallest mean absolute error such a model can reach, "
      "whatever its parameters (per pair, the best constant of proportionality; "
      "src/diagnose/series_limits.h). The tires' Coulomb limits and the body roll's geometry "
      "break the scaling only a little at these speeds.\n\n";
  md += "| quantity | the model assumed | smallest mean abs error | series reached | goal |\n";
  md += "|---|---|---|---|---|\n";
  for (const SeriesLimit& l : r.limits) {
    std::string reached = "-", goal = "-";
    for (const SeriesErrorSummary& e : errors) {
      if (e.quantity == l.quantity || (l.quantity == "delta_v (bound)" && e.quantity == "delta_v"))
        reached = core::Format("%.1f %%", 100.0 * e.fitted_abs);
      if (e.quantity == l.quantity && e.goal) goal = core::Format("%.0f %%", 100.0 * *e.goal);
    }
    if (l.quantity == "peak_ax+delta_v") {
      double sum = 0.0;
      for (const SeriesErrorSummary& e : errors) {
        if (e.quantity == "peak_ax" || e.quantity == "delta_v") sum += e.fitted_abs;
      }
      reached = core::Format("%.1f %% (sum)", 100.0 * sum);
      goal = "10 % (sum of 5 + 5)";
    }
    const std::string label = l.quantity == "peak_ax+delta_v" ? std::string("peak a_x + delta-V")
                              : l.quantity == "delta_v (bound)"
                                  ? std::string("delta-V, momentum bound alone")
                                  : std::string(LabelOf(l.quantity));
    md += "| " + label + " | " + l.model + core::Format(" | %.1f %% | ", 100.0 * l.floor_mae) +
          reached + " | " + goal + " |\n";
  }
  md +=
      "\nAt the nominal speeds these floors are above the goals for a_x and delta-V: only "
      "speeds moved off their nominal values (within their prior), or a response that does not "
      "scale with speed, can bring the series below them, and the ratio of a_x to delta-V, "
      "which no speed changes, leaves their sum above the floor of the last row. The paper's "
      "own k per test escapes the a_x floor by giving each test its own constant; the series "
      "asks the evidence rule for it (`k_per_test` rows above).\n\n";
  return md;
}

/// Model runs and wall time per phase of the search.
std::string PhasesMarkdown(const SeriesResult& r, const std::string& h) {
  if (r.phases.empty()) return "";
  std::string md = h + "# Where the time goes\n\n";
  md += "| round | phase | model runs | wall s |\n|---|---|---|---|\n";
  for (const SeriesPhase& p : r.phases) {
    if (p.runs == 0 && p.seconds < 0.05) continue;
    md += (p.round > 0 ? core::Format("| %d | ", p.round) : std::string("| - | ")) + p.name +
          core::Format(" | %ld | %.1f |\n", p.runs, p.seconds);
  }
  return md + "\n";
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
  md += core::Format(
      "The seven-test series diagnosed together (`sideswipe diagnose --series`, "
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
  md += core::Format("**Series verdict: %s.** ",
                     r.verdict == "explained" ? "explained" : "UNEXPLAINED");
  md += "Terms the whole series justifies: " + (terms.empty() ? std::string("none") : terms) + ". ";
  md += core::Format(
      "Final chi2 %.1f for %.0f data (scalars, effective samples, the %zu speed priors and any "
      "friction priors) "
      "and %d fitted parameters: the 95 %% point of chi2 for %.0f degrees of freedom is %.1f. "
      "Series base (k per pair, speeds fitted, no effect): chi2 %.1f. Leave-one-test-out "
      "score (sum of the held-out tests' chi2): %.1f at the base, %.1f final. %ld model runs "
      "in %.1f s.\n\n",
      r.chi2_final, r.data_count, r.tests.size(), r.free_parameters,
      r.data_count - r.free_parameters, r.chi2_limit, r.chi2_base, r.loo_base, r.loo_final,
      r.model_runs, r.seconds);
  md += SelectionNote(r);

  md +=
      "Shared and per-pair parameters of the final model (the error is the linearised 1-sigma "
      "of the series chi2 at the fit):\n\n";
  md += "| parameter | scope | value | +/- |\n|---|---|---|---|\n";
  for (const SeriesParameter& p : r.parameters) {
    if (p.name == "closing_speed_kph") continue;
    const std::string bound = (p.at_bound ? " (**at the bound of its range**)" : std::string()) +
                              " | " + (p.std_error > 0.0 ? core::Format("%.3g", p.std_error) : "-");
    if (p.name == "k_N_per_m") {
      md += "| k | " + p.scope +
            core::Format(" | %.0f N/m (%.1f lbf/in)", p.value, p.value / kLbfPerIn) + bound +
            " |\n";
    } else {
      md += "| " + p.name + " | " + p.scope + core::Format(" | %.4g", p.value) +
            (p.sigma > 0.0 ? core::Format(" (prior %.3g +/- %.3g)", p.nominal, p.sigma) : "") +
            bound + " |\n";
    }
  }
  md += "\n";
  md += BoundNotes(r);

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
    if (!c.refused.empty() || c.failed) {
      // Not fitted (refused) or no run finished: no chi2 to show.
      md += core::Format("| %d | %s | - | - | - | - | - | ", c.round, c.term.c_str()) + c.verdict +
            " |\n";
      continue;
    }
    md += core::Format("| %d | %s | ", c.round, c.term.c_str()) + Params(c.shared) +
          core::Format(" | %.1f | %d | %.1f | ", c.chi2, c.free_parameters, c.delta_bic) +
          (c.loo > 0.0 ? core::Format("%.1f -> %.1f", c.loo_current, c.loo) : std::string("-")) +
          " | " + c.verdict + " |\n";
  }
  md += "\n";
  md += DiscoveryMarkdown(r, h);

  md += h + "# Per test: stiffness, closing speed, chi2\n\n";
  md +=
      "| test | bumper pair | k paper lbf/in | k series lbf/in | speed nominal -> fitted km/h "
      "(z) | chi2 paper / series / predicted | separated (final) | bullet u at end m/s |\n"
      "|---|---|---|---|---|---|---|---|\n";
  for (const SeriesTestResult& t : r.tests) {
    md += "| " + t.id + " | " + t.pair +
          core::Format(
              " | %.1f | %.1f | %.2f -> %.2f (%+.1f) | %.1f / %.1f / %.1f | %s | %+.3f |\n",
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
            core::Format("%.0f %%", 100 * paper->peak_ax_mean_abs_error);
    }
    md += std::string("| ") + LabelOf(e.quantity) + " | " + own + " | " + Pct(e.paper_mean) +
          " / " + core::Format("%.1f %%", 100 * e.paper_abs) + " | " + Pct(e.fitted_mean) + " / " +
          core::Format("%.1f %%", 100 * e.fitted_abs) + " | " +
          (e.predicted_tests
               ? Pct(e.predicted_mean) + " / " + core::Format("%.1f %%", 100 * e.predicted_abs)
               : std::string("-")) +
          " | " + (e.goal ? core::Format("%.0f %%", 100 * *e.goal) : std::string("-")) + " | " +
          (e.goal ? (e.fitted_abs <= *e.goal ? "yes" : "**no**") : "-") + " |\n";
  }
  md += "\n";
  md += SeriesMeetsGoals(errors)
            ? "**Goal met**: the one series model beats every Table 3 goal with its fit.\n\n"
            : "**Goal not met**: the series model misses at least one Table 3 goal (rows marked "
              "**no** above).\n\n";
  md += LimitsMarkdown(r, errors, h);

  md += h + "# The paper's own account, weighed\n\n";
  md +=
      "- *Both cars in neutral, steering fixed*: the tires roll freely, so longitudinal tire "
      "force is only rolling resistance. " +
      CandidateLine(r, "rolling_resistance") + ".\n";
  md +=
      "- *The target rolled on its suspension*: a body moving on its wheels is what "
      "`sprung_mass_compliance` lumps into a lateral compliance (the paper's Discussion asks "
      "for that two-degree-of-freedom body). " +
      CandidateLine(r, "sprung_mass_compliance") + "; `body_roll` rolls each body on its " +
      "suspension (docs/body-roll.md): " + CandidateLine(r, "body_roll") + RollLine(r) + ".\n";
  std::string slow;
  for (const char* id : {"M2", "O2"}) {
    const SeriesTestResult* t = TestOf(r, id);
    if (!t) continue;
    slow += core::Format("%s%s: contact %s, bullet forward speed at the end %+.3f m/s",
                         slow.empty() ? "" : "; ", id, t->separated ? "opens" : "stays closed",
                         t->bullet_final_u_mps);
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
    bound += core::Format(
        "%s%s: measured %.2f km/h against a bound of %.2f km/h at the nominal %.2f km/h; "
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

  md += MomentumBoundMarkdown(r, h);

  md += h + "# What the data cannot decide\n\n";
  if (r.correlations.empty() && !r.parameters.empty() && r.parameters.front().std_error > 0.0) {
    md += core::Format(
        "- No two parameters of the final model have a linearised correlation beyond +/-0.9: "
        "the %.0f data (priors included) fix each of them on its own, within the errors of the "
        "parameter table; what they cannot fix is which generic term carries a force (below).\n",
        r.data_count);
  }
  if (!r.correlations.empty()) {
    std::string pairs;
    for (const SeriesCorrelation& c : r.correlations) {
      pairs += (pairs.empty() ? "" : "; ") + c.a + " with " + c.b +
               core::Format(" (%+.2f)", c.correlation);
    }
    md +=
        "- Degenerate parameters of the final model (linearised correlation beyond +/-0.9: the "
        "scalars fix only a combination of the two): " +
        pairs + ".\n";
  }
  // For each round's best screened term and each added one: the terms it cannot be told from.
  std::string twins;
  for (std::size_t i = 0; i < r.screened.size(); ++i) {
    const SeriesScreenedTerm& t = r.screened[i];
    if (t.degenerate_with.empty()) continue;
    bool chosen = false;
    for (const std::string& term : r.terms) chosen = chosen || term == t.term;
    const bool best_of_round = i == 0 || r.screened[i - 1].round != t.round;
    if (!chosen && !best_of_round) continue;
    std::string with;
    for (std::size_t i = 0; i < t.degenerate_with.size() && i < 4; ++i)
      with += (with.empty() ? "" : ", ") + ("`" + t.degenerate_with[i] + "`");
    if (t.degenerate_with.size() > 4)
      with += core::Format(" and %zu more", t.degenerate_with.size() - 4);
    twins += core::Format("%sround %d `", twins.empty() ? "" : "; ", t.round) + t.term + "`" +
             (chosen ? " (added)" : "") + " with " + with;
  }
  if (!twins.empty()) {
    md += core::Format(
              "- Generic terms the scalars cannot tell apart (their columns, the fitted "
              "parameters projected out, have |cosine| > %.2f): ",
              kDegenerateCosine) +
          twins +
          ". Any of them would serve as well; the one named is the form the screening ranked "
          "first, not the one the data single out.\n";
  }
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
    if (p.name == "mu_slide")
      mu += (mu.empty() ? "" : ", ") + core::Format("%.2f (", p.value) + p.scope + ")";
  }
  if (!mu.empty()) {
    md += "- Friction against what it stands in for: the series fits mu_slide " + mu + ";" +
          (paper ? core::Format(
                       " the instrumented bumper measured %.2f (M2) and %.2f (M4) (Table 4).",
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
    md += core::Format(
        "- Delta-V as the paper measured it: the model's delta-V is taken at the first common "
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
  md += PhasesMarkdown(r, h);
  return md;
}

}  // namespace sideswipe::report
