// The diagnosis section of the reproduction report: see report_diagnosis.h.
#include "cli/report_diagnosis.h"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>

#include "core/atomic_file.h"
#include "core/errors.h"
#include "core/scenario_loader.h"
#include "diagnose/diagnosis.h"
#include "diagnose/diagnosis_report.h"
#include "diagnose/synthetic_data.h"
#include "models/model_run.h"

namespace sideswipe::cli {
namespace {

namespace fs = std::filesystem;

/// A generated case: test, hidden effect and parameters, seed (different from the proof tests').
struct GeneratedCase {
  std::string test;
  std::string effect;
  std::vector<std::pair<std::string, double>> params;
  std::uint64_t seed;
  bool offset = true;
};

const std::vector<GeneratedCase>& GeneratedCases() {
  static const std::vector<GeneratedCase> kCases = {
      {"O3", "rolling_resistance", {{"c_rr", 0.02}}, 101},
      {"M6", "rolling_resistance", {{"c_rr", 0.012}}, 102},
      {"O4", "contact_damping", {{"c_N_s_per_m", 2500.0}}, 103},
      {"M4", "contact_damping", {{"c_N_s_per_m", 2000.0}}, 104},
      {"O6", "progressive_stiffness", {{"k2_N_per_m2", 6e4}}, 105},
      {"M4", "progressive_stiffness", {{"k2_N_per_m2", 5e4}}, 106},
      {"M4", "contact_hysteresis", {{"ku_over_k", 4.0}}, 107},
      {"O6", "contact_hysteresis", {{"ku_over_k", 3.0}}, 108},
      {"O4", "sprung_mass_compliance", {{"fs_hz", 1.5}, {"zeta_s", 0.2}}, 109},
      {"M6", "sprung_mass_compliance", {{"fs_hz", 1.8}, {"zeta_s", 0.3}}, 110},
      {"O2", "none", {}, 111, false},
      {"M2", "none", {}, 112, true},
  };
  return kCases;
}

std::string F(const char* f, double v) { return Format(f, v); }

const core::Scenario* FindRun(const ReproduceResults& results, const std::string& id) {
  for (const SceneRun& run : results.runs) {
    if (run.scenario.id == id) return &run.scenario;
  }
  return nullptr;
}

}  // namespace

void AppendDiagnosisSection(const ReproduceResults& results, std::string& md) {
  const auto t0 = std::chrono::steady_clock::now();
  const fs::path dir = fs::path(results.out_dir) / "diagnosis";
  fs::create_directories(dir);
  md += "\n## Discrepancy workflow: naming the missing effect (issue 7)\n\n";
  md +=
      "The workflow (`sideswipe diagnose`, src/diagnose/) calibrates the planar base model, "
      "measures the gap (time series: mean NRMSE over the channels in 0-1.5 s; scalars: mean "
      "|model - measured| / uncertainty), fits each of the five effects of "
      "spec/measured-data.md together with the stiffness, and names the one whose evidence "
      "justifies it (dBIC below the threshold with the estimated noise and the effective "
      "sample count of the 40 Hz-filtered data, a better held-out score, and at least 5 % less "
      "gap), or `none`.\n\n";

  // 1. The Bullet scene in suspension mode.
  md += "### Bullet scene in suspension mode, diagnosed against the planar base\n\n";
  if (const core::Scenario* o4 = FindRun(results, "O4")) {
    try {
      diagnose::MeasuredCase measured;
      measured.scenario = *o4;
      measured.scenario.scene3d.mode = core::Scene3dParams::Mode::kSuspension;
      const core::Trajectory bullet = models::Run(measured.scenario, models::ModelKind::kScene3d);
      diagnose::SynthOptions o;
      o.seed = 171;
      measured.series = core::ParseMeasuredCsv(
          diagnose::MeasuredCsvFromTrajectory(bullet, measured.scenario, o, "Bullet suspension"),
          "bullet_suspension.csv");
      const diagnose::DiagnosisResult r = diagnose::Diagnose(measured);
      diagnose::WriteDiagnosis(r, dir / "bullet_suspension");
      md +=
          "O4 run in the Bullet scene with car-like suspension (body roll and pitch), made "
          "measured-like (noise, offsets, 40 Hz filter, 0.2 s pre-contact), diagnosed against "
          "the planar base: named **" +
          r.effect + "**";
      if (r.effects.size() > 1) {
        md += " (then";
        for (std::size_t i = 1; i < r.effects.size(); ++i) md += " " + r.effects[i];
        md += ")";
      }
      md += ", gap " + F("%.4f", r.gap_before) + " -> " + F("%.4f", r.gap_after) + " in " +
            F("%.1f", r.seconds) + " s. Body roll on the suspension is what " +
            "`sprung_mass_compliance` lumps into a lateral body-on-wheels compliance. Full "
            "report with overlays: `diagnosis/bullet_suspension/REPORT.md`.\n\n" +
            diagnose::CandidateTable(r) + "\n";
    } catch (const std::exception& e) {
      md += std::string("Bullet suspension case failed: ") + e.what() + "\n\n";
    }
  } else {
    md += "O4 did not run; no Bullet case.\n\n";
  }

  // 2. The paper's own tests on their measured scalars.
  md +=
      "### The paper's seven tests, on their measured scalars\n\n"
      "Scalars of Table 3 (Table 4 bumper forces for M2 and M4, 10 % assumed uncertainty), "
      "uncertainties of spec/measured-data.md; base stiffness tuned to the damage length as the "
      "paper did. z = |model - measured| / uncertainty.\n\n"
      "| test | named | gap before -> after | dBIC of sprung_mass_compliance | its held-out "
      "(base -> with it) | z per quantity, base -> final |\n|---|---|---|---|---|---|\n";
  std::string paper_csv = "test,effect,gap_before,gap_after,sprung_delta_bic,sprung_justified\n";
  int agree = 0, total = 0;
  double sprung_bic_sum = 0.0;
  int sprung_strong = 0, sprung_heldout = 0;
  for (const SceneRun& run : results.runs) {
    try {
      diagnose::MeasuredCase measured;
      measured.scenario = run.scenario;
      const diagnose::DiagnosisResult r = diagnose::Diagnose(measured);
      ++total;
      agree += r.effect == "sprung_mass_compliance" ? 1 : 0;
      const diagnose::Candidate* sprung = nullptr;
      for (const diagnose::Candidate& c : r.candidates) {
        if (c.round == 1 && c.effect == "sprung_mass_compliance") sprung = &c;
      }
      std::string z;
      for (const diagnose::ScalarRow& s : r.scalars) {
        const double u = s.quantity.uncertainty;
        z += (z.empty() ? "" : "; ") + s.quantity.name + " " +
             F("%.1f", std::abs(s.before - s.quantity.measured) / u) + "->" +
             F("%.1f", std::abs(s.after - s.quantity.measured) / u);
      }
      const double dbic = sprung ? sprung->delta_bic : 0.0;
      sprung_bic_sum += dbic;
      sprung_strong += dbic < -10.0 ? 1 : 0;
      sprung_heldout += sprung && sprung->heldout < sprung->heldout_current ? 1 : 0;
      md += "| " + r.case_id + " | " + r.effect + " | " + F("%.2f", r.gap_before) + " -> " +
            F("%.2f", r.gap_after) + " | " + F("%.1f", dbic) + " | " +
            (sprung ? F("%.1f", sprung->heldout_current) + " -> " + F("%.1f", sprung->heldout)
                    : std::string("-")) +
            " | " + z + " |\n";
      paper_csv += r.case_id + "," + r.effect + "," + F("%.6g", r.gap_before) + "," +
                   F("%.6g", r.gap_after) + "," + F("%.6g", dbic) + "," +
                   (sprung && sprung->justified ? "true" : "false") + "\n";
    } catch (const std::exception& e) {
      md += "| " + run.scenario.id + " | failed: " + e.what() + " | | | | |\n";
    }
  }
  md +=
      "\nVerdict: the workflow names `sprung_mass_compliance` (the authors' two-degree-of-"
      "freedom body) in " +
      std::to_string(agree) + " of " + std::to_string(total) +
      " tests. How sure: its fit has dBIC below -10 (very strong evidence on the Kass-Raftery "
      "scale) in " +
      std::to_string(sprung_strong) + " of " + std::to_string(total) +
      " tests and improves the leave-one-quantity-out score in " + std::to_string(sprung_heldout) +
      " of " + std::to_string(total) + "; its mean dBIC is " +
      F("%.1f", total ? sprung_bic_sum / total : 0.0) +
      ". Where another effect or `none` is named, the table shows which check decided.\n\n";
  core::WriteFileAtomically(dir / "paper_tests.csv", paper_csv);

  // 3. Generated cases.
  md +=
      "### Generated hidden-effect cases\n\n| test | hidden effect | seed | named | gap before "
      "-> after | time [s] |\n|---|---|---|---|---|---|\n";
  std::string tally_csv = "test,hidden,seed,named,correct,gap_before,gap_after,seconds\n";
  int correct = 0, cases = 0;
  double worst_s = 0.0;
  for (const GeneratedCase& g : GeneratedCases()) {
    const core::Scenario* scene = FindRun(results, g.test);
    if (!scene) continue;
    try {
      diagnose::MeasuredCase measured;
      measured.scenario = *scene;
      diagnose::SynthOptions o;
      o.effect = g.effect;
      o.params = g.params;
      o.seed = g.seed;
      o.offset = g.offset;
      measured.series =
          core::ParseMeasuredCsv(diagnose::MakeSyntheticCsv(*scene, o), "generated.csv");
      const diagnose::DiagnosisResult r = diagnose::Diagnose(measured);
      const bool ok = r.effect == g.effect && r.effects.size() <= 1;
      ++cases;
      correct += ok ? 1 : 0;
      worst_s = std::max(worst_s, r.seconds);
      md += "| " + g.test + " | " + g.effect + " | " + std::to_string(g.seed) + " | " + r.effect +
            (ok ? "" : " (wrong)") + " | " + F("%.4f", r.gap_before) + " -> " +
            F("%.4f", r.gap_after) + " | " + F("%.2f", r.seconds) + " |\n";
      tally_csv += g.test + "," + g.effect + "," + std::to_string(g.seed) + "," + r.effect + "," +
                   (ok ? "true" : "false") + "," + F("%.6g", r.gap_before) + "," +
                   F("%.6g", r.gap_after) + "," + F("%.3g", r.seconds) + "\n";
    } catch (const std::exception& e) {
      md += "| " + g.test + " | " + g.effect + " | " + std::to_string(g.seed) +
            " | failed: " + e.what() + " | | |\n";
    }
  }
  core::WriteFileAtomically(dir / "tally.csv", tally_csv);
  const double section_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  md += "\nTally: **" + std::to_string(correct) + " of " + std::to_string(cases) +
        "** named correctly (null cases must give `none`); slowest diagnosis " +
        F("%.2f", worst_s) + " s; this section took " + F("%.0f", section_s) + " s.\n";
}

}  // namespace sideswipe::cli
