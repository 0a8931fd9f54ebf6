// The crush-model section (see crush_section.h).
#include "report/crush_section.h"

#include <cmath>

#include "core/atomic_file.h"
#include "core/csv_table.h"
#include "core/text_format.h"
#include "core/units.h"

namespace sideswipe::report {
namespace {

using core::CsvNumber;
using core::Format;
using core::units::kG_mps2;
using core::units::kInch_m;

std::string Percent(double model, double reference) {
  if (!(std::abs(reference) > 1e-12)) return "-";
  return Format("%+.0f %%", 100.0 * (model / reference - 1.0));
}

/// One O-series test in the comparison: its spring run, crush run and Table 5 row.
struct CrushRow {
  const studies::SceneRun* spring = nullptr;
  const studies::CrushRun* crush = nullptr;
  const core::EdsmacDamageRow* table5 = nullptr;
  double edsmac_ax_error = 0.0;  ///< EDSMAC's mean peak a_x error [-].

  double ax_test() const { return *spring->scenario.measured.peak_ax_g; }
  double ax_smac() const { return crush->run->summary.target.peak_ax_mps2 / kG_mps2; }
  double ax_spring() const { return spring->summary.target.peak_ax_mps2 / kG_mps2; }
  double ax_edsmac() const { return ax_test() * (1.0 + edsmac_ax_error); }
  double length_in() const { return crush->run->summary.contact.damage_length_m / kInch_m; }
  double crush_in() const { return crush->run->summary.contact.max_crush_m / kInch_m; }
};

/// The tests of Table 5 with a measured peak a_x, in run order (crush run present or failed).
std::vector<CrushRow> Rows(const studies::ReproductionResults& results) {
  std::vector<CrushRow> rows;
  if (!results.paper || !results.paper->edsmac) return rows;
  const core::EdsmacReference& ref = *results.paper->edsmac;
  for (const studies::SceneRun& spring : results.runs) {
    const core::EdsmacDamageRow* row = ref.Row(spring.scenario.id);
    const studies::CrushRun* crush = results.Crush(spring.scenario.id);
    if (!row || !spring.scenario.measured.peak_ax_g || !crush) continue;
    rows.push_back({&spring, crush, row, ref.peak_ax_overprediction_mean});
  }
  return rows;
}

}  // namespace

std::string CrushComparisonCsv(const studies::ReproductionResults& results) {
  std::vector<CrushRow> ran;
  for (const CrushRow& r : Rows(results)) {
    if (r.crush->run) ran.push_back(r);
  }
  using Column = core::CsvColumn<CrushRow>;
  const core::CsvTable<CrushRow> table(std::vector<Column>{
      {"id", [](const CrushRow& r) { return r.spring->scenario.id; }},
      {"peak_ax_g_smac", [](const CrushRow& r) { return CsvNumber(r.ax_smac()); }},
      {"peak_ax_g_edsmac_from_mean", [](const CrushRow& r) { return CsvNumber(r.ax_edsmac()); }},
      {"peak_ax_g_test", [](const CrushRow& r) { return CsvNumber(r.ax_test()); }},
      {"peak_ax_g_spring", [](const CrushRow& r) { return CsvNumber(r.ax_spring()); }},
      {"damage_length_in_smac", [](const CrushRow& r) { return CsvNumber(r.length_in()); }},
      {"damage_length_in_edsmac",
       [](const CrushRow& r) { return CsvNumber(r.table5->length_edsmac_in); }},
      {"damage_length_in_test",
       [](const CrushRow& r) { return CsvNumber(r.table5->length_exp_in); }},
      {"crush_in_smac", [](const CrushRow& r) { return CsvNumber(r.crush_in()); }},
      {"crush_in_edsmac", [](const CrushRow& r) { return CsvNumber(r.table5->crush_edsmac_in); }},
      {"crush_in_test", [](const CrushRow& r) { return CsvNumber(r.table5->crush_exp_in); }},
      {"time_to_common_velocity_s_smac",
       [](const CrushRow& r) {
         return CsvNumber(r.crush->run->summary.contact.time_to_common_velocity_s);
       }},
  });
  return table.Text(ran);
}

void AppendCrushComparisonSection(const ReportInput& input, std::string& markdown) {
  const studies::ReproductionResults& results = input.studies();
  markdown += "## EDSMAC comparison: the crush contact model on the same dynamics\n\n";
  if (!results.paper || !results.paper->edsmac) {
    markdown += "(" + results.data_dir +
                "/reference/paper_results.toml or its [edsmac] table not found: section "
                "skipped.)\n\n";
    return;
  }
  const core::EdsmacReference& ref = *results.paper->edsmac;
  markdown +=
      "The paper ran EDSMAC (generic crush stiffness) on the O series and found it over-predicts "
      "the target's peak a_x (" +
      Format("%+.0f %%", 100.0 * ref.peak_ax_overprediction_mean) +
      " on average) and under-predicts the damage length (" +
      Format("%+.0f %%", -100.0 * ref.damage_length_underprediction_mean) +
      "). Here each test runs through `--model smac`: the EDSMAC-style crush contact "
      "(analytic/smac_contact.h, the scene's [smac] inputs: generic Kv, EDSMAC defaults) on the "
      "planar model's tires, integrator and outputs. EDSMAC's per-test peak a_x is not printed in "
      "the paper (only its mean error), so the EDSMAC a_x column is the test value times (1 + "
      "mean error).\n\n";
  markdown +=
      "| test | peak a_x g: smac / EDSMAC~ / test / spring | damage length in: smac / EDSMAC / "
      "test | crush depth in: smac / EDSMAC / test | smac a_x vs test | smac length vs test | "
      "smac vs EDSMAC length |\n|---|---|---|---|---|---|---|\n";
  double ax_error = 0.0, length_error = 0.0, edsmac_length_error = 0.0;
  int n = 0;
  for (const CrushRow& r : Rows(results)) {
    const std::string& id = r.spring->scenario.id;
    if (!r.crush->run) {
      markdown += "| " + id + " | failed: " + r.crush->error + " | | | | | |\n";
      continue;
    }
    markdown += Format(
        "| %s | %.2f / %.2f / %.2f / %.2f | %.1f / %.0f / %.0f | %.2f / %.1f / %.2f "
        "| %s | %s | %s |\n",
        id.c_str(), r.ax_smac(), r.ax_edsmac(), r.ax_test(), r.ax_spring(), r.length_in(),
        r.table5->length_edsmac_in, r.table5->length_exp_in, r.crush_in(),
        r.table5->crush_edsmac_in, r.table5->crush_exp_in,
        Percent(r.ax_smac(), r.ax_test()).c_str(),
        Percent(r.length_in(), r.table5->length_exp_in).c_str(),
        Percent(r.length_in(), r.table5->length_edsmac_in).c_str());
    ax_error += r.ax_smac() / r.ax_test() - 1.0;
    length_error += r.length_in() / r.table5->length_exp_in - 1.0;
    edsmac_length_error += r.table5->length_edsmac_in / r.table5->length_exp_in - 1.0;
    ++n;
  }
  if (n == 0) {
    markdown += "\n(no test of Table 5 among the runs)\n\n";
    return;
  }
  markdown += Format(
      "\nMean over %d tests: the crush model's peak target a_x %+.0f %% against the tests "
      "(EDSMAC %+.0f %%), its damage length %+.0f %% (EDSMAC %+.0f %% by the paper, %+.0f %% from "
      "its Table 5 rows). %s\n\n",
      n, 100.0 * ax_error / n, 100.0 * ref.peak_ax_overprediction_mean, 100.0 * length_error / n,
      -100.0 * ref.damage_length_underprediction_mean, 100.0 * edsmac_length_error / n,
      ax_error > 0.0 && length_error < 0.0
          ? "The paper's finding holds: more peak acceleration and less damage length than the "
            "tests."
          : "The paper's finding (more peak acceleration, less damage length) does NOT hold here.");
  markdown +=
      "What differs from EDSMAC 2.51: the tires are the paper's Coulomb axles, not EDSMAC's Fiala "
      "tires with cornering stiffness (which let both cars yield laterally at low force); the "
      "interface is swept on the bullet's 2 deg rays (SMAC's V1), whose lines cross the target's "
      "side obliquely at the corner, so the overlap along a ray exceeds the normal penetration; "
      "the force is normal to the struck outline; restitution is EDSMAC's default law applied to "
      "the deepest crush of each ray (step-size independent), and EDSMAC read its damage length "
      "off a 3 deg polar crush profile. Crush depth: the largest permanent crush on the target; "
      "damage length: the crushed extent of the target's side. Written to "
      "`smac_comparison.csv`.\n\n";
}

std::vector<std::string> WriteCrushFiles(const ReportInput& input,
                                         const std::filesystem::path& out) {
  const studies::ReproductionResults& results = input.studies();
  if (results.paper && results.paper->edsmac) {
    core::WriteFileAtomically(out / "smac_comparison.csv", CrushComparisonCsv(results));
  }
  return {};
}

}  // namespace sideswipe::report
