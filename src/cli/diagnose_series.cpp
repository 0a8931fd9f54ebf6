// The --series option of the diagnose subcommand (see diagnose_series.h).
#include "cli/diagnose_series.h"

#include <chrono>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli/output_request.h"
#include "cli/scene_run.h"
#include "core/atomic_file.h"
#include "core/errors.h"
#include "core/output_folder.h"
#include "core/paper_reference.h"
#include "diagnose/series.h"
#include "report/series_markdown.h"

namespace sideswipe::cli {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

json ParametersJson(const std::vector<diagnose::SeriesParameter>& ps) {
  json out = json::array();
  for (const diagnose::SeriesParameter& p : ps) {
    json j = {{"name", p.name}, {"scope", p.scope}, {"value", p.value}, {"at_bound", p.at_bound}};
    if (p.std_error > 0.0) j["std_error"] = p.std_error;
    if (p.sigma > 0.0) {
      j["nominal"] = p.nominal;
      j["sigma"] = p.sigma;
    }
    out.push_back(j);
  }
  return out;
}

json SeriesJson(const diagnose::SeriesResult& r) {
  json j;
  j["verdict"] = r.verdict;
  j["terms"] = r.terms;
  // Whether the terms survive the stability runs (docs/diagnosis.md "A stable series selection"):
  // "stable", "undecided" (every selection the runs gave is in selection_candidates) or
  // "not checked".
  j["selection"] = r.selection;
  json selections = json::array();
  for (const diagnose::SeriesSelectionCandidate& c : r.selection_candidates) {
    selections.push_back({{"terms", c.terms},
                          {"runs", c.runs},
                          {"chi2_final", c.chi2_final},
                          {"leave_one_out_final", c.loo_final}});
  }
  j["selection_candidates"] = selections;
  j["selection_common_terms"] = r.selection_common_terms;
  json stability = json::array();
  for (const diagnose::SeriesStabilityRun& s : r.stability) {
    // Each run's fitted candidates in short: where two runs part, and by how much.
    json fitted = json::array();
    for (const diagnose::SeriesCandidate& c : s.candidates) {
      if (!c.refused.empty() || c.failed) continue;
      json e = {{"round", c.round},
                {"term", c.term},
                {"chi2", c.chi2},
                {"delta_bic", c.delta_bic},
                {"verdict", c.verdict}};
      if (c.loo_folds > 0) e["leave_one_out"] = c.loo;
      fitted.push_back(e);
    }
    stability.push_back({{"perturbation", s.perturbation},
                         {"terms", s.terms},
                         {"chi2_final", s.chi2_final},
                         {"leave_one_out_final", s.loo_final},
                         {"model_runs", s.model_runs},
                         {"seconds", s.seconds},
                         {"candidates", fitted}});
  }
  j["stability_runs"] = stability;
  j["stability_seconds"] = r.stability_seconds;
  j["stability_model_runs"] = r.stability_model_runs;
  j["effects"] = r.model.effects;
  j["k_per_test"] = r.model.k_per_test;
  j["mu_slide_per_pair"] = r.model.mu_per_pair;
  j["bumper_pairs"] = r.pairs;
  j["parameters"] = ParametersJson(r.parameters);
  j["chi2_base"] = r.chi2_base;
  j["chi2_final"] = r.chi2_final;
  j["data_count"] = r.data_count;
  j["free_parameters"] = r.free_parameters;
  j["chi2_limit_95"] = r.chi2_limit;
  j["leave_one_out_base"] = r.loo_base;
  j["leave_one_out_final"] = r.loo_final;
  j["speed_sigma_kph"] = r.speed_sigma_kph;
  j["patch_sigma_m"] = r.patch_sigma_m;
  j["seconds"] = r.seconds;
  j["model_runs"] = r.model_runs;
  json phases = json::array();
  for (const diagnose::SeriesPhase& p : r.phases) {
    phases.push_back(
        {{"phase", p.name}, {"round", p.round}, {"model_runs", p.runs}, {"seconds", p.seconds}});
  }
  j["phases"] = phases;
  json candidates = json::array();
  for (const diagnose::SeriesCandidate& c : r.candidates) {
    candidates.push_back({{"round", c.round},
                          {"term", c.term},
                          {"shared", ParametersJson(c.shared)},
                          {"chi2", c.chi2},
                          {"free_parameters", c.free_parameters},
                          {"delta_bic", c.delta_bic},
                          {"leave_one_out_current", c.loo_current},
                          {"leave_one_out", c.loo},
                          {"leave_one_out_folds", c.loo_folds},
                          {"justified", c.justified},
                          {"verdict", c.verdict}});
    if (c.screen_delta_chi2 > 0.0) candidates.back()["screen_delta_chi2"] = c.screen_delta_chi2;
    if (!c.refused.empty() || c.failed) {
      // Not fitted: no chi2 or dBIC to give.
      for (const char* key : {"chi2", "delta_bic", "free_parameters", "shared"})
        candidates.back().erase(key);
      if (!c.refused.empty()) candidates.back()["refused"] = c.refused;
      candidates.back()["failed"] = c.failed;
    }
  }
  j["candidates"] = candidates;
  json screened = json::array();
  for (const diagnose::SeriesScreenedTerm& t : r.screened) {
    screened.push_back({{"round", t.round},
                        {"term", t.term},
                        {"delta_chi2", t.delta_chi2},
                        {"coefficient", t.coefficient},
                        {"unit", t.unit},
                        {"degenerate_with", t.degenerate_with}});
  }
  j["screened"] = screened;
  json discovered = json::array();
  for (const diagnose::Discovered& d : r.discovered) {
    json terms = json::array();
    for (const diagnose::DiscoveredTerm& t : d.terms) {
      terms.push_back({{"name", t.name},
                       {"coefficient", t.coefficient},
                       {"unit", t.unit},
                       {"std_error", t.std_error}});
    }
    discovered.push_back({{"kind", d.kind},
                          {"acts_on", d.acts_on},
                          {"direction", d.direction},
                          {"terms", terms},
                          {"gap_before", d.gap_before},
                          {"gap_after", d.gap_after},
                          {"peak", d.peak_force},
                          {"interpretation", d.interpretation}});
  }
  j["discovered"] = discovered;
  json correlations = json::array();
  for (const diagnose::SeriesCorrelation& c : r.correlations) {
    correlations.push_back({{"a", c.a}, {"b", c.b}, {"correlation", c.correlation}});
  }
  j["correlations"] = correlations;
  json tests = json::array();
  for (const diagnose::SeriesTestResult& t : r.tests) {
    json rows = json::array();
    for (const diagnose::SeriesQuantityRow& row : t.rows) {
      const diagnose::ScalarQuantity& q = row.quantity;
      rows.push_back({{"quantity", q.name},
                      {"unit", q.unit},
                      {"measured", q.measured * q.to_unit},
                      {"uncertainty", q.uncertainty * q.to_unit},
                      {"paper_model", row.paper * q.to_unit},
                      {"series_model", row.fitted * q.to_unit},
                      {"predicted", row.predicted * q.to_unit},
                      {"predicted_is_prediction", row.predicted_valid}});
    }
    tests.push_back({{"id", t.id},
                     {"bumper_pair", t.pair},
                     {"mode", t.mode},
                     {"k_paper_N_per_m", t.k_paper_N_per_m},
                     {"k_N_per_m", t.k_N_per_m},
                     {"closing_speed_nominal_kph", t.speed_nominal_kph},
                     {"closing_speed_fitted_kph", t.speed_fitted_kph},
                     {"chi2_paper_model", t.chi2_paper},
                     {"chi2_series_model", t.chi2_fitted},
                     {"chi2_predicted", t.chi2_predicted},
                     {"momentum_bound_nominal_kph", t.bound_nominal_mps * 3.6},
                     {"momentum_bound_fitted_kph", t.bound_fitted_mps * 3.6},
                     {"delta_v_peak_paper_model_kph", t.delta_v_peak_paper_mps * 3.6},
                     {"delta_v_peak_series_model_kph", t.delta_v_peak_fitted_mps * 3.6},
                     {"separated", t.separated},
                     {"bullet_final_u_mps", t.bullet_final_u_mps},
                     {"quantities", rows}});
  }
  j["tests"] = tests;
  json errors = json::array();
  for (const report::SeriesErrorSummary& e : report::SeriesErrors(r)) {
    json row = {{"quantity", e.quantity},
                {"tests", e.tests},
                {"paper_model_mean", e.paper_mean},
                {"paper_model_mean_abs", e.paper_abs},
                {"series_mean", e.fitted_mean},
                {"series_mean_abs", e.fitted_abs},
                {"leave_one_out_mean", e.predicted_mean},
                {"leave_one_out_mean_abs", e.predicted_abs},
                {"leave_one_out_tests", e.predicted_tests}};
    if (e.goal) row["goal_mean_abs"] = *e.goal;
    errors.push_back(row);
  }
  j["mean_errors"] = errors;
  return j;
}

}  // namespace

int RunDiagnoseOrSeries(const DiagnoseSeriesOptions& series, DiagnoseCommandOptions single) {
  if (!series.enabled) {
    if (series.scenes.size() != 1) {
      throw core::InputError("diagnose", std::to_string(series.scenes.size()) + " scenes",
                             "one scene (several only with --series)");
    }
    if (series.measured.size() > 1) {
      throw core::InputError("--measured", std::to_string(series.measured.size()) + " files",
                             "at most one CSV (one per scene only with --series)");
    }
    single.scene = series.scenes.front();
    single.measured = series.measured.empty() ? "" : series.measured.front();
    return RunDiagnose(single);
  }
  if (series.scenes.size() < 2) {
    throw core::InputError("diagnose --series", std::to_string(series.scenes.size()) + " scene",
                           "at least two scenes (a series fits what the tests share)");
  }
  if (!series.measured.empty() && series.measured.size() != series.scenes.size()) {
    throw core::InputError("--measured",
                           std::to_string(series.measured.size()) + " files for " +
                               std::to_string(series.scenes.size()) + " scenes",
                           "one CSV per scene in the scenes' order (\"-\" for scalars only), "
                           "or none");
  }
  if (single.max_rounds < 1) {
    throw core::InputError("--max-rounds", std::to_string(single.max_rounds), "at least 1");
  }
  if (series.stability_runs < 0 || series.stability_runs > diagnose::kSeriesStabilityRuns) {
    throw core::InputError("--stability-runs", std::to_string(series.stability_runs),
                           "0 to " + std::to_string(diagnose::kSeriesStabilityRuns));
  }
  std::vector<diagnose::MeasuredCase> cases;
  for (std::size_t i = 0; i < series.scenes.size(); ++i) {
    const std::string csv =
        series.measured.empty() || series.measured[i] == "-" ? std::string() : series.measured[i];
    cases.push_back(diagnose::LoadMeasuredCase(series.scenes[i], csv, single.sets));
    if (cases.back().series) {
      for (const std::string& w : cases.back().series->warnings) {
        std::cerr << "sideswipe: warning: " << w << "\n";
      }
    }
  }
  diagnose::SeriesOptions o;
  o.speed_sigma_kph = series.speed_sigma_kph;
  o.patch_sigma_m = series.patch_sigma_m;
  o.terms = series.terms;
  o.max_rounds = single.max_rounds;
  o.parallel = !single.serial;
  o.stability_runs = series.stability_runs;
  const auto started = std::chrono::steady_clock::now();
  o.progress = [&](const std::string& phase, int round, long model_runs) {
    const double elapsed_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    std::cerr << Format("diagnose --series: %s%s done (%ld model runs, %.1f s)\n", phase.c_str(),
                        round > 0 ? Format(", round %d", round).c_str() : "", model_runs,
                        elapsed_s);
  };
  std::vector<fs::path> inputs;
  for (const diagnose::MeasuredCase& c : cases) {
    for (const fs::path& p : ScenarioInputs(c.scenario)) inputs.push_back(p);
  }
  for (const std::string& m : series.measured) {
    if (m != "-") inputs.push_back(m);
  }
  const fs::path dir =
      single.out_dir.empty() ? fs::path("out") / "series" : fs::path(single.out_dir);
  core::OutputFolder folder(dir, OutputRequestFor("diagnose --series", single.force, inputs));
  const diagnose::SeriesResult r = diagnose::DiagnoseSeries(cases, o);

  // The paper's own figures, when the scenes sit in a data folder that has them.
  const fs::path reference =
      fs::path(series.scenes.front()).parent_path() / ".." / "reference" / "paper_results.toml";
  const std::optional<core::PaperReference> paper = core::LoadPaperReference(reference.string());
  core::WriteFileAtomically(folder.staging() / "series.json", SeriesJson(r).dump(2) + "\n");
  core::WriteFileAtomically(folder.staging() / "REPORT.md",
                            report::SeriesMarkdown(r, "#", paper ? &*paper : nullptr));
  folder.Commit();

  std::string terms;
  for (const std::string& t : r.terms) terms += (terms.empty() ? "" : ", ") + t;
  std::cout << Format(
      "series of %zu: %s; terms: %s; chi2 %.1f (95 %% limit %.1f); %ld model "
      "runs, %.1f s\n",
      r.tests.size(), r.verdict == "explained" ? "explained" : "UNEXPLAINED",
      terms.empty() ? "none" : terms.c_str(), r.chi2_final, r.chi2_limit, r.model_runs, r.seconds);
  if (r.selection == "undecided") {
    std::string common;
    for (const std::string& x : r.selection_common_terms)
      common += (common.empty() ? "" : ", ") + x;
    std::cout << Format(
        "  selection UNDECIDED: %zu stability runs give %zu selections (common first terms: "
        "%s)\n",
        r.stability.size(), r.selection_candidates.size(),
        common.empty() ? "none" : common.c_str());
    for (const diagnose::SeriesSelectionCandidate& c : r.selection_candidates) {
      std::string t, runs;
      for (const std::string& x : c.terms) t += (t.empty() ? "" : ", ") + x;
      for (const std::string& x : c.runs) runs += (runs.empty() ? "" : "; ") + x;
      std::cout << Format("    %s (chi2 %.1f; %s)\n", t.empty() ? "none" : t.c_str(), c.chi2_final,
                          runs.c_str());
    }
  } else if (r.selection == "stable") {
    std::cout << Format("  selection stable: the same terms in %zu stability runs (%.1f s more)\n",
                        r.stability.size(), r.stability_seconds);
  }
  for (const report::SeriesErrorSummary& e : report::SeriesErrors(r)) {
    std::cout << Format(
        "  %-13s mean abs error: paper's model %5.1f %%, series %5.1f %%, "
        "leave-one-out %5.1f %%%s\n",
        e.quantity.c_str(), 100 * e.paper_abs, 100 * e.fitted_abs, 100 * e.predicted_abs,
        e.goal ? Format(" (goal %.0f %%)", 100 * *e.goal).c_str() : "");
  }
  std::cout << Format("  wrote %s/series.json and %s/REPORT.md\n", dir.string().c_str(),
                      dir.string().c_str());
  return 0;
}

}  // namespace sideswipe::cli
