// Braking report section (see braking_section.h).
#include "report/braking_section.h"

#include "core/atomic_file.h"
#include "core/gnuplot_plot.h"
#include "core/text_format.h"
#include "core/units.h"

namespace sideswipe::report {
namespace {

using core::Format;
using core::units::kG_mps2;
using core::units::kKph_mps;

std::string Speed(const studies::SpeedSolution& s) {
  return s.solved ? Format("%.2f", s.approach_speed_mps / kKph_mps) : "- (" + s.note + ")";
}

}  // namespace

std::string BrakingMarkdown(const studies::BrakingStudy& study) {
  std::string md = "## What braking the target does\n\n";
  md +=
      "The spring model with `[target.driver]` inputs (docs/driver-inputs.md): the target free, "
      "braked at 0.15 g and 0.3 g, and with its wheels locked, each axle sharing mu times its load "
      "between braking and lateral force. At the test's own approach speed: the target's filtered "
      "peak a_x, its delta-V at common velocity, the contact duration and the sliding distance; "
      "then the approach speed at the test's angle that gives the measured sliding distance with "
      "those brakes.\n\n";
  md +=
      "| test | target | peak a_x g | delta-V km/h | duration s | sliding m | speed for the "
      "damage km/h | test speed km/h |\n|---|---|---|---|---|---|---|---|\n";
  for (const studies::BrakingRow& r : study.rows) {
    md += Format("| %s | %s | %.3f | %.2f | %.3f | %.3f | %s | %.1f |\n", r.id.c_str(),
                 r.braking.label.c_str(), r.peak_ax_mps2 / kG_mps2, r.delta_v_mps / kKph_mps,
                 r.duration_s, r.sliding_distance_m, Speed(r.speed).c_str(),
                 r.test_speed_mps / kKph_mps);
  }
  md += Format("\n%d runs of the spring model.", study.runs);
  // The change each case makes to the reconstructed speed, from the rows themselves.
  const studies::BrakingRow* free = nullptr;
  for (const studies::BrakingRow& r : study.rows) {
    if (r.braking.label == "free") {
      free = &r;
      continue;
    }
    if (free == nullptr || free->id != r.id || !free->speed.solved || !r.speed.solved) continue;
    md += Format(
        " %s %s: the damage needs %+.1f %% approach speed and the target gains %+.1f %% "
        "delta-V at the test's speed.",
        r.id.c_str(), r.braking.label.c_str(),
        100.0 * (r.speed.approach_speed_mps / free->speed.approach_speed_mps - 1.0),
        100.0 * (r.delta_v_mps / free->delta_v_mps - 1.0));
  }
  md += " Plot: braking.png.\n\n";
  return md;
}

void AppendBrakingSection(const ReportInput& input, std::string& markdown) {
  const studies::ReproductionResults& results = input.studies();
  if (results.braking) {
    markdown += BrakingMarkdown(*results.braking);
  } else {
    markdown += "## What braking the target does\n\n(not run: " + results.braking_error + ")\n\n";
  }
}

std::vector<std::string> WriteBrakingFiles(const ReportInput& input,
                                           const std::filesystem::path& out) {
  const studies::ReproductionResults& results = input.studies();
  if (!results.braking) return {};
  std::string csv =
      "test,target,peak_ax_g,delta_v_kph,duration_s,sliding_distance_m,speed_for_damage_kph,"
      "test_speed_kph\n";
  std::string data = "# case_index speed_for_damage_kph (one block per test)\n";
  std::string last_id;
  int index = 0;
  for (const studies::BrakingRow& r : results.braking->rows) {
    csv += Format(
        "%s,%s,%.6g,%.6g,%.6g,%.6g,%s,%.6g\n", r.id.c_str(), r.braking.label.c_str(),
        r.peak_ax_mps2 / kG_mps2, r.delta_v_mps / kKph_mps, r.duration_s, r.sliding_distance_m,
        r.speed.solved ? Format("%.6g", r.speed.approach_speed_mps / kKph_mps).c_str() : "",
        r.test_speed_mps / kKph_mps);
    if (r.id != last_id) {
      if (!last_id.empty()) data += "\n\n";
      data += "# " + r.id + "\n";
      last_id = r.id;
      index = 0;
    }
    data += Format(
        "%d %s %.6g %.6g\n", index++,
        r.speed.solved ? Format("%.6g", r.speed.approach_speed_mps / kKph_mps).c_str() : "NaN",
        r.delta_v_mps / kKph_mps, r.sliding_distance_m);
  }
  core::WriteFileAtomically(out / "braking.csv", csv);
  core::GnuplotPlot plot;
  plot.dir = out;
  plot.name = "braking";
  plot.data_files = {{"braking.dat", data}};
  std::string tics = "set xtics (";
  const std::vector<studies::BrakingCase> cases = studies::StudyBrakingCases();
  for (std::size_t i = 0; i < cases.size(); ++i) {
    tics += (i ? ", " : "") + core::GnuplotQuote(cases[i].label) + " " + std::to_string(i);
  }
  plot.script =
      "set title 'Target braking: approach speed that reproduces the measured damage'\n"
      "set xlabel 'target brakes'\nset ylabel 'approach speed [km/h]'\n"
      "set y2label 'target delta-V [km/h]'\nset y2tics\nset ytics nomirror\nset grid\n"
      "set key left top\nset xrange [-0.3:3.3]\n" +
      tics +
      ")\n"
      "plot 'braking.dat' index 0 using 1:2 with linespoints lw 2 title 'O3 speed', "
      "'' index 1 using 1:2 with linespoints lw 2 title 'O6 speed', "
      "'' index 0 using 1:3 axes x1y2 with linespoints dt 2 title 'O3 delta-V', "
      "'' index 1 using 1:3 axes x1y2 with linespoints dt 2 title 'O6 delta-V'\n";
  if (const std::optional<std::string> problem = core::RenderGnuplot(plot)) return {*problem};
  return {};
}

}  // namespace sideswipe::report
