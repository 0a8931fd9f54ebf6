// Crush-model report section (see report_smac.h).
#include "cli/report_smac.h"

#include <exception>
#include <filesystem>

#include "core/atomic_file.h"
#include "core/errors.h"
#include "core/units.h"
#include "models/model_run.h"

namespace sideswipe::cli {
namespace {

using core::units::kG_mps2;
using core::units::kInch_m;

std::string Percent(double model, double reference) {
  if (!(std::abs(reference) > 1e-12)) return "-";
  return Format("%+.0f %%", 100.0 * (model / reference - 1.0));
}

}  // namespace

void AppendSmacComparisonSection(const ReproduceResults& results, std::string& markdown) {
  markdown += "## EDSMAC comparison: the crush contact model on the same dynamics\n\n";
  if (!results.paper || !results.paper->edsmac) {
    markdown += "(" + results.data_dir +
                "/reference/paper_results.toml or its [edsmac] table not found: section "
                "skipped.)\n\n";
    return;
  }
  const core::EdsmacReference* ref = &*results.paper->edsmac;
  markdown +=
      "The paper ran EDSMAC (generic crush stiffness) on the O series and found it over-predicts "
      "the target's peak a_x (" +
      Format("%+.0f %%", 100.0 * ref->peak_ax_overprediction_mean) +
      " on average) and under-predicts the damage length (" +
      Format("%+.0f %%", -100.0 * ref->damage_length_underprediction_mean) +
      "). Here each test runs through `--model smac`: the EDSMAC-style crush contact "
      "(analytic/smac_contact.h, the scene's [smac] inputs: generic Kv, EDSMAC defaults) on the "
      "planar model's tires, integrator and outputs. EDSMAC's per-test peak a_x is not printed in "
      "the paper (only its mean error), so the EDSMAC a_x column is the test value times (1 + "
      "mean error).\n\n";
  markdown +=
      "| test | peak a_x g: smac / EDSMAC~ / test / spring | damage length in: smac / EDSMAC / "
      "test | crush depth in: smac / EDSMAC / test | smac a_x vs test | smac length vs test | "
      "smac vs EDSMAC length |\n|---|---|---|---|---|---|---|\n";
  std::string csv =
      "id,peak_ax_g_smac,peak_ax_g_edsmac_from_mean,peak_ax_g_test,peak_ax_g_spring,"
      "damage_length_in_smac,damage_length_in_edsmac,damage_length_in_test,crush_in_smac,"
      "crush_in_edsmac,crush_in_test,time_to_common_velocity_s_smac\n";
  double ax_error = 0.0, length_error = 0.0, edsmac_length_error = 0.0;
  int n = 0;
  for (const SceneRun& spring : results.runs) {
    const core::EdsmacDamageRow* row = ref->Row(spring.scenario.id);
    if (!row || !spring.scenario.measured.peak_ax_g) continue;
    SceneRun smac;
    try {
      smac = RunScene(spring.scenario, models::ModelKind::kSmac);
    } catch (const std::exception& e) {
      markdown += "| " + spring.scenario.id + " | failed: " + e.what() + " | | | | | |\n";
      continue;
    }
    const double ax_test = *spring.scenario.measured.peak_ax_g;
    const double ax_smac = smac.summary.target.peak_ax_mps2 / kG_mps2;
    const double ax_spring = spring.summary.target.peak_ax_mps2 / kG_mps2;
    const double ax_edsmac = ax_test * (1.0 + ref->peak_ax_overprediction_mean);
    const double length_in = smac.summary.contact.damage_length_m / kInch_m;
    const double crush_in = smac.summary.contact.max_crush_m / kInch_m;
    markdown += Format(
        "| %s | %.2f / %.2f / %.2f / %.2f | %.1f / %.0f / %.0f | %.2f / %.1f / %.2f "
        "| %s | %s | %s |\n",
        spring.scenario.id.c_str(), ax_smac, ax_edsmac, ax_test, ax_spring, length_in,
        row->length_edsmac_in, row->length_exp_in, crush_in, row->crush_edsmac_in,
        row->crush_exp_in, Percent(ax_smac, ax_test).c_str(),
        Percent(length_in, row->length_exp_in).c_str(),
        Percent(length_in, row->length_edsmac_in).c_str());
    csv += spring.scenario.id + Format(",%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g\n",
                                       ax_smac, ax_edsmac, ax_test, ax_spring, length_in,
                                       row->length_edsmac_in, row->length_exp_in, crush_in,
                                       row->crush_edsmac_in, row->crush_exp_in,
                                       smac.summary.contact.time_to_common_velocity_s);
    ax_error += ax_smac / ax_test - 1.0;
    length_error += length_in / row->length_exp_in - 1.0;
    edsmac_length_error += row->length_edsmac_in / row->length_exp_in - 1.0;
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
      n, 100.0 * ax_error / n, 100.0 * ref->peak_ax_overprediction_mean, 100.0 * length_error / n,
      -100.0 * ref->damage_length_underprediction_mean, 100.0 * edsmac_length_error / n,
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
  if (!results.out_dir.empty()) {
    core::WriteFileAtomically(std::filesystem::path(results.out_dir) / "smac_comparison.csv", csv);
  }
}

}  // namespace sideswipe::cli
