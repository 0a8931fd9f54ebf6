// The diagnosis section (see diagnosis_section.h).
#include "report/diagnosis_section.h"

#include <algorithm>
#include <cmath>

#include "core/atomic_file.h"
#include "core/csv_table.h"
#include "core/text_format.h"
#include "report/diagnosis_files.h"

namespace sideswipe::report {
namespace {

using core::CsvNumber;
using diagnose::CaseDiagnosis;
using diagnose::DiagnosisResult;
using diagnose::GeneratedDiagnosis;

std::string F(const char* f, double v) { return core::Format(f, v); }

/// The round-1 candidate `sprung_mass_compliance` of a diagnosis, or nullptr.
const diagnose::Candidate* SprungCandidate(const DiagnosisResult& r) {
  for (const diagnose::Candidate& c : r.candidates) {
    if (c.round == 1 && c.effect == "sprung_mass_compliance") return &c;
  }
  return nullptr;
}

/// The paper tests whose diagnosis ran.
std::vector<const DiagnosisResult*> PaperResults(const diagnose::ReproductionDiagnosis& d) {
  std::vector<const DiagnosisResult*> out;
  for (const CaseDiagnosis& c : d.paper_tests) {
    if (c.result) out.push_back(&*c.result);
  }
  return out;
}

void AppendSuspensionCase(const diagnose::ReproductionDiagnosis& d, std::string& md) {
  md += "### Bullet scene in suspension mode, diagnosed against the planar base\n\n";
  if (!d.suspension) {
    md += d.suspension_test + " did not run; no Bullet case.\n\n";
    return;
  }
  if (!d.suspension->result) {
    md += "Bullet suspension case failed: " + d.suspension->error + "\n\n";
    return;
  }
  const DiagnosisResult& r = *d.suspension->result;
  md += d.suspension_test +
        " run in the Bullet scene with car-like suspension (body roll and pitch), made "
        "measured-like (noise, offsets, 40 Hz filter, 0.2 s pre-contact), diagnosed against "
        "the planar base: named **" +
        r.effect + "**";
  if (r.effects.size() > 1) {
    md += " (then";
    for (std::size_t i = 1; i < r.effects.size(); ++i) md += " " + r.effects[i];
    md += ")";
  }
  md += ", gap " + F("%.4f", r.gap_before) + " -> " + F("%.4f", r.gap_after) + " in " +
        F("%.1f", r.seconds) +
        " s. The 3-D bodies roll, heave and pitch on their springs; the planar `body_roll` "
        "effect has the roll alone (docs/body-roll.md), so what it leaves is the heave and "
        "pitch. Full report with overlays: `diagnosis/bullet_suspension/REPORT.md`.\n\n" +
        report::CandidateTable(r) + "\n";
}

void AppendPaperTests(const diagnose::ReproductionDiagnosis& d, std::string& md) {
  md +=
      "### The paper's seven tests, on their measured scalars\n\n"
      "Scalars of Table 3 (Table 4 bumper forces for M2 and M4, 10 % assumed uncertainty), "
      "uncertainties of docs/measured-data.md; base stiffness tuned to the damage length as the "
      "paper did. z = |model - measured| / uncertainty.\n\n"
      "| test | named | gap before -> after | dBIC of sprung_mass_compliance | its held-out "
      "(base -> with it) | z per quantity, base -> final |\n|---|---|---|---|---|---|\n";
  int agree = 0, total = 0;
  double sprung_bic_sum = 0.0;
  int sprung_strong = 0, sprung_heldout = 0;
  for (const CaseDiagnosis& c : d.paper_tests) {
    if (!c.result) {
      md += "| " + c.id + " | failed: " + c.error + " | | | | |\n";
      continue;
    }
    const DiagnosisResult& r = *c.result;
    ++total;
    agree += r.effect == "sprung_mass_compliance" ? 1 : 0;
    const diagnose::Candidate* sprung = SprungCandidate(r);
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
}

void AppendGeneratedCases(const diagnose::ReproductionDiagnosis& d, std::string& md) {
  md +=
      "### Generated hidden-effect cases\n\n| test | hidden effect | seed | named | gap before "
      "-> after | time [s] |\n|---|---|---|---|---|---|\n";
  int correct = 0, cases = 0;
  double worst_s = 0.0;
  for (const GeneratedDiagnosis& g : d.generated) {
    const std::string head =
        "| " + g.spec.test + " | " + g.spec.effect + " | " + std::to_string(g.spec.seed) + " | ";
    if (!g.diagnosis.result) {
      md += head + "failed: " + g.diagnosis.error + " | | |\n";
      continue;
    }
    const DiagnosisResult& r = *g.diagnosis.result;
    const bool ok = g.Correct();
    ++cases;
    correct += ok ? 1 : 0;
    worst_s = std::max(worst_s, r.seconds);
    md += head + r.effect + (ok ? "" : " (wrong)") + " | " + F("%.4f", r.gap_before) + " -> " +
          F("%.4f", r.gap_after) + " | " + F("%.2f", r.seconds) + " |\n";
  }
  md += "\nTally: **" + std::to_string(correct) + " of " + std::to_string(cases) +
        "** named correctly (null cases must give `none`); slowest diagnosis " +
        F("%.2f", worst_s) + " s; the diagnoses took " + F("%.0f", d.seconds) + " s.\n";
}

}  // namespace

void AppendDiagnosisSection(const ReportInput& input, std::string& md) {
  const diagnose::ReproductionDiagnosis& d = input.results->diagnosis;
  md += "\n## Discrepancy workflow: naming the missing effect (issue 7)\n\n";
  md +=
      "The workflow (`sideswipe diagnose`, src/diagnose/) calibrates the planar base model, "
      "measures the gap (time series: mean NRMSE over the channels in 0-1.5 s; scalars: mean "
      "|model - measured| / uncertainty), fits each of the six library effects "
      "(docs/diagnosis.md) together with the stiffness, and names those whose evidence "
      "justifies them (dBIC below the threshold with the estimated noise and the effective "
      "sample count of the 40 Hz-filtered data, a better held-out score, and at least 5 % less "
      "gap), or `none`. It then judges whether the model fits the data (chi2 per effective "
      "sample and the runs above 3 sigma: `explained` or `unexplained`) and, when it does not, "
      "looks for the missing force among generic terms (docs/diagnosis.md).\n\n";
  if (d.left_out) {
    md += "No diagnosis case ran: `reproduce --quick` leaves them out.\n\n";
    return;
  }
  AppendSuspensionCase(d, md);
  AppendPaperTests(d, md);
  AppendGeneratedCases(d, md);
}

std::string DiagnosisPaperTestsCsv(const diagnose::ReproductionDiagnosis& d) {
  using Column = core::CsvColumn<const DiagnosisResult*>;
  auto sprung_bic = [](const DiagnosisResult* r) {
    const diagnose::Candidate* c = SprungCandidate(*r);
    return CsvNumber(c ? c->delta_bic : 0.0);
  };
  const core::CsvTable<const DiagnosisResult*> table(std::vector<Column>{
      {"test", [](const DiagnosisResult* r) { return r->case_id; }},
      {"effect", [](const DiagnosisResult* r) { return r->effect; }},
      {"gap_before", [](const DiagnosisResult* r) { return CsvNumber(r->gap_before); }},
      {"gap_after", [](const DiagnosisResult* r) { return CsvNumber(r->gap_after); }},
      {"sprung_delta_bic", sprung_bic},
      {"sprung_justified",
       [](const DiagnosisResult* r) {
         const diagnose::Candidate* c = SprungCandidate(*r);
         return core::CsvBool(c && c->justified);
       }},
  });
  return table.Text(PaperResults(d));
}

std::string DiagnosisTallyCsv(const diagnose::ReproductionDiagnosis& d) {
  std::vector<const GeneratedDiagnosis*> ran;
  for (const GeneratedDiagnosis& g : d.generated) {
    if (g.diagnosis.result) ran.push_back(&g);
  }
  using Column = core::CsvColumn<GeneratedDiagnosis>;
  const core::CsvTable<GeneratedDiagnosis> table(std::vector<Column>{
      {"test", [](const GeneratedDiagnosis& g) { return g.spec.test; }},
      {"hidden", [](const GeneratedDiagnosis& g) { return g.spec.effect; }},
      {"seed", [](const GeneratedDiagnosis& g) { return std::to_string(g.spec.seed); }},
      {"named", [](const GeneratedDiagnosis& g) { return g.diagnosis.result->effect; }},
      {"correct", [](const GeneratedDiagnosis& g) { return core::CsvBool(g.Correct()); }},
      {"gap_before",
       [](const GeneratedDiagnosis& g) { return CsvNumber(g.diagnosis.result->gap_before); }},
      {"gap_after",
       [](const GeneratedDiagnosis& g) { return CsvNumber(g.diagnosis.result->gap_after); }},
      {"seconds",
       [](const GeneratedDiagnosis& g) { return CsvNumber(g.diagnosis.result->seconds, "%.3g"); }},
  });
  return table.Text(ran);
}

std::vector<std::string> WriteDiagnosisFiles(const ReportInput& input,
                                             const std::filesystem::path& out) {
  const diagnose::ReproductionDiagnosis& d = input.results->diagnosis;
  const std::filesystem::path dir = out / "diagnosis";
  std::filesystem::create_directories(dir);
  std::vector<std::string> problems;
  if (d.suspension && d.suspension->result) {
    const std::string p = report::WriteDiagnosis(*d.suspension->result, dir / "bullet_suspension");
    if (!p.empty()) problems.push_back("diagnosis/bullet_suspension: " + p);
  }
  core::WriteFileAtomically(dir / "paper_tests.csv", DiagnosisPaperTestsCsv(d));
  core::WriteFileAtomically(dir / "tally.csv", DiagnosisTallyCsv(d));
  return problems;
}

}  // namespace sideswipe::report
