// The studies' sections of the report (see study_sections.h). Sections read only the input; the
// files they link are written by WriteStudyFiles.
#include "report/study_sections.h"

#include <algorithm>
#include <cmath>

#include "core/atomic_file.h"
#include "core/body_velocity.h"
#include "core/butterworth_filter.h"
#include "core/csv_table.h"
#include "core/gnuplot_plot.h"
#include "core/text_format.h"
#include "core/units.h"
#include "report/reconstruction_tables.h"
#include "report/sensitivity_tables.h"
#include "report/study_plots.h"
#include "studies/study_run.h"

namespace sideswipe::report {
namespace {

using core::CsvNumber;
using core::Format;
using core::units::kG_mps2;
using core::units::kKph_mps;
using core::units::kLbfPerIn_N_per_m;
using studies::RelativeError;
using studies::TunedTest;

/// Issue 3's acceptance: tuned k of every test in this range [lbf/in].
constexpr double kAcceptKMin_lbf_per_in = 95.0;
constexpr double kAcceptKMax_lbf_per_in = 165.0;
/// Issue 3's acceptance: mean absolute peak a_x error at most this [-].
constexpr double kAcceptPeakAxMeanAbs = 0.10;
/// Time shown after the first common velocity in the time-history plots [s].
constexpr double kPlotTailAfterCommon_s = 1.0;
/// Folder of the plots inside the output folder.
constexpr const char* kPlotDir = "plots";

std::string Pct(const std::optional<double>& x) {
  return x ? Format("%+.1f %%", 100.0 * *x) : std::string("-");
}

std::string Opt(const std::optional<double>& x, const char* format, double scale = 1.0) {
  return x ? Format(format, *x / scale) : std::string("-");
}

/// The compared quantities of a tuned test: (name, unit, model, measured) in display units.
struct Quantity {
  const char* name;
  const char* unit;
  double model;
  std::optional<double> measured;
};

/// Column stems and error names of the quantities in tuned_comparison.csv, in QuantitiesOf order.
constexpr std::size_t kQuantityCount = 4;
constexpr const char* kQuantityCsvStems[kQuantityCount] = {"peak_ax_g", "peak_ay_g", "delta_v_kph",
                                                           "duration_s"};
constexpr const char* kQuantityErrorNames[kQuantityCount] = {"peak_ax_error", "peak_ay_error",
                                                             "delta_v_error", "duration_error"};

std::vector<Quantity> QuantitiesOf(const TunedTest& t) {
  const core::MeasuredValues& m = t.scenario.measured;
  std::optional<double> dv_kph;
  if (m.delta_v_mps) dv_kph = *m.delta_v_mps / kKph_mps;
  return {{"peak a_x", "g", t.summary.target.peak_ax_mps2 / kG_mps2, m.peak_ax_g},
          {"peak a_y", "g", t.summary.target.peak_ay_mps2 / kG_mps2, m.peak_ay_g},
          {"delta-V", "km/h", t.summary.target.delta_v_mps / kKph_mps, dv_kph},
          {"duration", "s", t.summary.contact.time_to_common_velocity_s, m.duration_s}};
}

/// Mean and mean absolute value of the errors of quantity `q` over the tuned tests.
std::pair<std::optional<double>, std::optional<double>> MeanErrors(
    const studies::PaperReproduction& r, int q) {
  std::vector<double> errors;
  for (const TunedTest& t : r.tests) {
    if (!t.tuned) continue;
    const Quantity x = QuantitiesOf(t)[static_cast<std::size_t>(q)];
    if (const auto e = RelativeError(x.model, x.measured)) errors.push_back(*e);
  }
  if (errors.empty()) return {std::nullopt, std::nullopt};
  double sum = 0.0, sum_abs = 0.0;
  for (const double e : errors) {
    sum += e;
    sum_abs += std::abs(e);
  }
  return {sum / errors.size(), sum_abs / errors.size()};
}

/// First time either target axle slips, or nullopt when they grip throughout [s].
std::optional<double> FirstTargetSlip_s(const core::Trajectory& trajectory) {
  for (const core::Sample& s : trajectory.samples) {
    if (s.target.front_axle == core::AxleState::kSlip ||
        s.target.rear_axle == core::AxleState::kSlip) {
      return s.t_s;
    }
  }
  return std::nullopt;
}

void Warn(std::vector<std::string>& warnings, const std::optional<std::string>& error) {
  if (error) warnings.push_back(*error);
}

/// Time histories of one tuned test: target a_x (raw and 40 Hz filtered) and both vehicles'
/// inertial velocities.
void PlotTimeHistories(const TunedTest& t, const std::filesystem::path& dir,
                       std::vector<std::string>& warnings) {
  const core::Trajectory& traj = t.trajectory;
  std::vector<double> ax;
  for (const core::Sample& s : traj.samples) ax.push_back(s.target.ax_mps2);
  const std::vector<double> ax_f =
      core::LowPassZeroPhase(ax, t.scenario.solver.filter_hz, traj.sample_hz);
  const double t_end =
      std::min(traj.samples.empty() ? 0.0 : traj.samples.back().t_s,
               t.summary.contact.time_to_common_velocity_s + kPlotTailAfterCommon_s);
  std::string data =
      "# t_s target_ax_raw_g target_ax_40Hz_g bullet_vx_kph bullet_vy_kph target_vx_kph "
      "target_vy_kph (inertial, target's initial frame)\n";
  for (std::size_t i = 0; i < traj.samples.size(); ++i) {
    const core::Sample& s = traj.samples[i];
    if (s.t_s > t_end) break;
    const auto [bx, by] = core::BodyToInertial(s.bullet.psi_rad, s.bullet.u_mps, s.bullet.v_mps);
    const auto [tx, ty] = core::BodyToInertial(s.target.psi_rad, s.target.u_mps, s.target.v_mps);
    data += Format("%.4f %.6g %.6g %.6g %.6g %.6g %.6g\n", s.t_s, ax[i] / kG_mps2,
                   ax_f[i] / kG_mps2, bx / kKph_mps, by / kKph_mps, tx / kKph_mps, ty / kKph_mps);
  }
  const std::string id = t.id;
  const std::string dat = id + "_history.dat";
  const core::MeasuredValues& m = t.scenario.measured;
  core::GnuplotPlot ax_plot;
  ax_plot.dir = dir;
  ax_plot.name = id + "_target_ax";
  ax_plot.data_files = {{dat, data}};
  std::string s = "set title " +
                  core::GnuplotQuote(Format("%s: target a_x, model at tuned k = %.0f lbf/in "
                                            "(cf. paper Figs. 9-10)",
                                            id.c_str(), t.tune.k_N_per_m / kLbfPerIn_N_per_m)) +
                  "\nset xlabel 'time from first contact [s]'\nset ylabel 'a_x [g]'\nset grid\n"
                  "set key top right\nset offsets 0, 0, graph 0.2, 0\n";
  std::string extra;
  if (m.peak_ax_g) {
    extra += Format(", %.6g with lines dt 2 lw 2 lc rgb 'black' title 'measured peak (Table 3)'",
                    *m.peak_ax_g);
  }
  if (m.duration_s) {
    s += Format("set arrow from %.6g, graph 0 to %.6g, graph 1 nohead dt 3 lc rgb '#555555'\n",
                *m.duration_s, *m.duration_s);
    s += Format("set label 'measured dt' at %.6g, graph 0.05 offset 0.5,0\n", *m.duration_s);
  }
  s += "plot " + core::GnuplotQuote(dat) +
       " using 1:2 with lines lc rgb '#9ecae1' title 'model, raw', " + core::GnuplotQuote(dat) +
       " using 1:3 with lines lw 2 lc rgb '#08519c' title 'model, 40 Hz filtered'" + extra + "\n";
  ax_plot.script = s;
  Warn(warnings, core::RenderGnuplot(ax_plot));

  core::GnuplotPlot v_plot;
  v_plot.dir = dir;
  v_plot.name = id + "_velocities";
  v_plot.script =
      "set title " +
      core::GnuplotQuote(id + ": velocities in the target's initial frame (cf. paper Fig. 11)") +
      "\nset xlabel 'time from first contact [s]'\nset ylabel 'velocity [km/h]'\nset grid\n"
      "set key right center\n" +
      Format("set arrow from %.6g, graph 0 to %.6g, graph 1 nohead dt 3 lc rgb '#555555'\n",
             t.summary.contact.time_to_common_velocity_s,
             t.summary.contact.time_to_common_velocity_s) +
      "plot " + core::GnuplotQuote(dat) +
      " using 1:4 with lines lw 2 lc rgb '#a63603' title 'bullet v_x', " + core::GnuplotQuote(dat) +
      " using 1:5 with lines dt 2 lc rgb '#a63603' title 'bullet v_y', " + core::GnuplotQuote(dat) +
      " using 1:6 with lines lw 2 lc rgb '#08519c' title 'target v_x', " + core::GnuplotQuote(dat) +
      " using 1:7 with lines dt 2 lc rgb '#08519c' title 'target v_y'\n";
  Warn(warnings, core::RenderGnuplot(v_plot));
}

/// Predicted against measured peak a_x of all tests (cf. paper Fig. 10's summary).
void PlotPeakScatter(const studies::PaperReproduction& r, const std::filesystem::path& dir,
                     std::vector<std::string>& warnings) {
  std::string data = "# measured_peak_ax_g model_peak_ax_g id\n";
  double top = 0.0;
  for (const TunedTest& t : r.tests) {
    if (!t.tuned || !t.scenario.measured.peak_ax_g) continue;
    const double model = t.summary.target.peak_ax_mps2 / kG_mps2;
    data += Format("%.6g %.6g %s\n", *t.scenario.measured.peak_ax_g, model, t.id.c_str());
    top = std::max({top, model, *t.scenario.measured.peak_ax_g});
  }
  core::GnuplotPlot plot;
  plot.dir = dir;
  plot.name = "peak_ax_scatter";
  plot.width_px = 700;
  plot.height_px = 650;
  plot.data_files = {{"peak_ax_scatter.dat", data}};
  const double lim = std::max(0.05, 1.15 * top);
  plot.script = Format("set xrange [0:%.3g]\nset yrange [0:%.3g]\n", lim, lim) +
                "set title 'Target peak a_x: model at tuned k against Table 3'\n"
                "set xlabel 'measured [g]'\nset ylabel 'model [g]'\nset grid\nset key top left\n"
                "set size square\n"
                "plot x with lines lc rgb 'black' title 'equal', 1.1*x with lines dt 2 lc rgb "
                "'#777777' title '+/- 10 %', 0.9*x with lines dt 2 lc rgb '#777777' notitle, "
                "'peak_ax_scatter.dat' using 1:2 with points pt 7 ps 1.5 lc rgb '#08519c' "
                "title 'tests', '' using 1:2:3 with labels offset 1.2,0.6 notitle\n";
  Warn(warnings, core::RenderGnuplot(plot));
}

/// A measured or derived cell of the study tables: "-" when missing (the tables' convention).
std::string CsvOpt(const std::optional<double>& x, double scale = 1.0) {
  return Opt(x, "%.6g", scale);
}

std::optional<double> Magnitude(const std::optional<double>& x) {
  return x ? std::optional<double>(std::abs(*x)) : std::nullopt;
}

std::string TunedComparisonCsv(const studies::PaperReproduction& r) {
  using Column = core::CsvColumn<TunedTest>;
  // Every cell but id, tuned and error is empty for a test that could not be tuned.
  auto tuned = [](std::function<std::string(const TunedTest&)> cell) {
    return [cell](const TunedTest& t) { return t.tuned ? cell(t) : std::string(); };
  };
  std::vector<Column> columns = {
      {"id", [](const TunedTest& t) { return t.id; }},
      {"tuned", [](const TunedTest& t) { return core::CsvBool(t.tuned); }},
      {"k_lbf_per_in",
       tuned([](const TunedTest& t) { return CsvNumber(t.tune.k_N_per_m / kLbfPerIn_N_per_m); })},
      {"k_N_per_m", tuned([](const TunedTest& t) { return CsvNumber(t.tune.k_N_per_m); })},
      {"tune_iterations",
       tuned([](const TunedTest& t) { return std::to_string(t.tune.iterations); })},
      {"sliding_distance_m",
       tuned([](const TunedTest& t) { return CsvNumber(t.tune.sliding_distance_m); })},
      {"target_sliding_m",
       tuned([](const TunedTest& t) { return CsvNumber(t.tune.target_sliding_m); })},
  };
  for (std::size_t q = 0; q < kQuantityCount; ++q) {
    const std::string stem = kQuantityCsvStems[q];
    columns.push_back({stem + "_model", tuned([q](const TunedTest& t) {
                         return CsvNumber(QuantitiesOf(t)[q].model);
                       })});
    columns.push_back({stem + "_measured", tuned([q](const TunedTest& t) {
                         return CsvOpt(QuantitiesOf(t)[q].measured);
                       })});
    columns.push_back({kQuantityErrorNames[q], tuned([q](const TunedTest& t) {
                         const Quantity x = QuantitiesOf(t)[q];
                         return CsvOpt(RelativeError(x.model, x.measured));
                       })});
  }
  columns.push_back({"error", [](const TunedTest& t) {
                       return t.tuned ? std::string() : core::CsvQuoted(t.error);
                     }});
  return core::CsvTable<TunedTest>(std::move(columns)).Text(r.tests);
}

/// The tuned tests with Table 4 forces.
std::vector<const TunedTest*> WithBumperForces(const studies::PaperReproduction& r) {
  std::vector<const TunedTest*> tests;
  for (const TunedTest& t : r.tests) {
    if (t.tuned && (t.scenario.measured.bullet_fx_N || t.scenario.measured.target_fx_N)) {
      tests.push_back(&t);
    }
  }
  return tests;
}

std::string BumperForcesCsv(const studies::PaperReproduction& r) {
  using Column = core::CsvColumn<TunedTest>;
  const core::CsvTable<TunedTest> table(std::vector<Column>{
      {"id", [](const TunedTest& t) { return t.id; }},
      {"bullet_fx_N_model", [](const TunedTest& t) { return CsvNumber(t.forces.bullet_fx_N); }},
      {"bullet_fx_N_measured",
       [](const TunedTest& t) { return CsvOpt(Magnitude(t.scenario.measured.bullet_fx_N)); }},
      {"bullet_fy_N_model", [](const TunedTest& t) { return CsvNumber(t.forces.bullet_fy_N); }},
      {"bullet_fy_N_measured",
       [](const TunedTest& t) { return CsvOpt(Magnitude(t.scenario.measured.bullet_fy_N)); }},
      {"target_fx_N_model", [](const TunedTest& t) { return CsvNumber(t.forces.target_fx_N); }},
      {"target_fx_N_measured",
       [](const TunedTest& t) { return CsvOpt(Magnitude(t.scenario.measured.target_fx_N)); }},
      {"target_fy_N_model", [](const TunedTest& t) { return CsvNumber(t.forces.target_fy_N); }},
      {"target_fy_N_measured",
       [](const TunedTest& t) { return CsvOpt(Magnitude(t.scenario.measured.target_fy_N)); }},
  });
  return table.Text(WithBumperForces(r));
}

std::vector<const TunedTest*> TunedOnly(const studies::PaperReproduction& r) {
  std::vector<const TunedTest*> tests;
  for (const TunedTest& t : r.tests) {
    if (t.tuned) tests.push_back(&t);
  }
  return tests;
}

std::string DeltaVBoundCsv(const studies::PaperReproduction& r) {
  using Column = core::CsvColumn<TunedTest>;
  const core::CsvTable<TunedTest> table(std::vector<Column>{
      {"id", [](const TunedTest& t) { return t.id; }},
      {"closing_speed_x_kph",
       [](const TunedTest& t) {
         return CsvNumber(studies::ClosingSpeedAlongTargetX_mps(t.scenario) / kKph_mps);
       }},
      {"momentum_bound_kph",
       [](const TunedTest& t) { return CsvNumber(t.momentum_bound_dv_mps / kKph_mps); }},
      {"delta_v_kph_model",
       [](const TunedTest& t) { return CsvNumber(t.summary.target.delta_v_mps / kKph_mps); }},
      {"delta_v_kph_measured",
       [](const TunedTest& t) { return CsvOpt(t.scenario.measured.delta_v_mps, kKph_mps); }},
      {"model_over_bound",
       [](const TunedTest& t) {
         return CsvNumber(t.summary.target.delta_v_mps / t.momentum_bound_dv_mps);
       }},
      {"measured_over_bound",
       [](const TunedTest& t) {
         const auto meas = t.scenario.measured.delta_v_mps;
         return meas ? CsvNumber(*meas / t.momentum_bound_dv_mps) : std::string();
       }},
  });
  return table.Text(TunedOnly(r));
}

/// One point of one speed-angle family.
struct FamilyPoint {
  const studies::SpeedAngleFamily* family;
  const studies::SpeedSolution* point;
};

std::string FamiliesCsv(const studies::PaperReproduction& r) {
  std::vector<FamilyPoint> points;
  for (const studies::SpeedAngleFamily& f : r.families) {
    for (const studies::SpeedSolution& s : f.points) points.push_back({&f, &s});
  }
  using Column = core::CsvColumn<FamilyPoint>;
  const core::CsvTable<FamilyPoint> table(std::vector<Column>{
      {"id", [](const FamilyPoint& p) { return p.family->scene_id; }},
      {"k_lbf_per_in",
       [](const FamilyPoint& p) { return CsvNumber(p.family->k_N_per_m / kLbfPerIn_N_per_m); }},
      {"angle_deg",
       [](const FamilyPoint& p) {
         return CsvNumber(p.point->approach_angle_rad / core::units::kDeg_rad);
       }},
      {"approach_speed_kph",
       [](const FamilyPoint& p) {
         return p.point->solved ? CsvNumber(p.point->approach_speed_mps / kKph_mps) : std::string();
       }},
      {"solved", [](const FamilyPoint& p) { return core::CsvBool(p.point->solved); }},
      {"note",
       [](const FamilyPoint& p) {
         return p.point->solved ? std::string() : core::CsvQuoted(p.point->note);
       }},
  });
  return table.Text(points);
}

/// How far the estimated inputs can move a test's tuned peak a_x toward the measured value:
/// over the inputs other than k (which is tuned), the re-tuned change in the helpful direction,
/// summed (worst case) and root-sum-squared.
std::pair<double, double> HelpfulPeakAxChange(const studies::SensitivityStudy& study,
                                              double error) {
  double sum = 0.0, rss = 0.0;
  for (const studies::SensitivityInput& input : study.inputs) {
    if (input.name.rfind("stiffness", 0) == 0) continue;
    double best = 0.0;
    for (const studies::SensitivityCase* c : {&input.low, &input.high}) {
      const auto change = studies::RelativeChange(study, c->retuned ? c->retuned : c->direct, 0);
      if (change && (*change) * error < 0.0) best = std::max(best, std::abs(*change));
    }
    sum += best;
    rss += best * best;
  }
  return {sum, std::sqrt(rss)};
}

const TunedTest* FindTest(const studies::PaperReproduction& r, const std::string& id) {
  for (const TunedTest& t : r.tests) {
    if (t.id == id) return &t;
  }
  return nullptr;
}

}  // namespace

std::vector<std::string> WriteStudyFiles(const ReportInput& input,
                                         const std::filesystem::path& out) {
  std::vector<std::string> warnings;
  if (!input.studies().reproduction) return warnings;
  const studies::PaperReproduction& r = *input.studies().reproduction;
  core::WriteFileAtomically(out / "tuned_comparison.csv", TunedComparisonCsv(r));
  core::WriteFileAtomically(out / "bumper_forces.csv", BumperForcesCsv(r));
  core::WriteFileAtomically(out / "delta_v_bound.csv", DeltaVBoundCsv(r));
  core::WriteFileAtomically(out / "speed_angle_families.csv", FamiliesCsv(r));
  const std::filesystem::path plots = out / kPlotDir;
  for (const TunedTest& t : r.tests) {
    if (t.tuned) PlotTimeHistories(t, plots, warnings);
  }
  PlotPeakScatter(r, plots, warnings);
  Warn(warnings, PlotSpeedAngleFamilies(plots, "speed_angle_families", r.families));
  if (r.sensitivity) {
    core::WriteFileAtomically(out / ("sensitivity_" + r.sensitivity->scene_id + ".csv"),
                              SensitivityCsv(*r.sensitivity));
    Warn(warnings, PlotTornado(plots, "tornado_" + r.sensitivity->scene_id, *r.sensitivity));
  }
  for (const studies::SensitivityStudy& s : r.miss_sensitivities) {
    core::WriteFileAtomically(out / ("sensitivity_" + s.scene_id + ".csv"), SensitivityCsv(s));
  }
  if (r.reconstruction) {
    core::WriteFileAtomically(
        out / ("reconstruction_" + r.reconstruction->scene_id + "_samples.csv"),
        ReconstructSamplesCsv(*r.reconstruction));
    Warn(warnings, PlotReconstructionHistogram(
                       plots, "reconstruction_" + r.reconstruction->scene_id, *r.reconstruction));
  }
  return warnings;
}

void AppendTunedStiffnessSection(const ReportInput& input, std::string& md) {
  if (!input.studies().reproduction) return;
  const studies::PaperReproduction& r = *input.studies().reproduction;
  const std::optional<core::PaperReference>& paper = input.studies().paper;
  md += "## Tuned stiffness\n\n";
  md +=
      "Each test's k tuned so that the model's sliding distance equals the measured damage "
      "length minus the patch width within 1 mm (bracketing, then Illinois regula falsi; "
      "`sideswipe tune`). Everything below the overview tables uses these k.\n\n";
  std::string paper_text = "-";
  if (paper) {
    paper_text = Format("%.0f-%.0f", paper->tuned_k_min_lbf_per_in, paper->tuned_k_max_lbf_per_in);
  }
  md +=
      "| test | tuned k lbf/in | k N/m | paper lbf/in | runs | sliding m (target) |\n"
      "|---|---|---|---|---|---|\n";
  bool all_in = true;
  int tuned = 0;
  for (const TunedTest& t : r.tests) {
    if (!t.tuned) {
      md += "| " + t.id + " | failed: " + t.error + " | | | | |\n";
      all_in = false;
      continue;
    }
    ++tuned;
    const double k = t.tune.k_N_per_m / kLbfPerIn_N_per_m;
    all_in = all_in && k >= kAcceptKMin_lbf_per_in && k <= kAcceptKMax_lbf_per_in;
    const std::string paper_k =
        (paper && t.id == "O3") ? Format("%.0f", paper->tuned_k_O3_lbf_per_in) : paper_text;
    md += Format("| %s | %.1f | %.0f | %s | %d | %.4f (%.4f) |\n", t.id.c_str(), k,
                 t.tune.k_N_per_m, paper_k.c_str(), t.tune.iterations, t.tune.sliding_distance_m,
                 t.tune.target_sliding_m);
  }
  md += Format("\n**Acceptance (k within %.0f-%.0f lbf/in for all seven): %s** (%d tuned).\n\n",
               kAcceptKMin_lbf_per_in, kAcceptKMax_lbf_per_in, all_in ? "met" : "NOT met", tuned);
  md += "Table: `tuned_comparison.csv`.\n\n";
}

void AppendTunedComparisonSection(const ReportInput& input, std::string& md) {
  if (!input.studies().reproduction) return;
  const studies::PaperReproduction& r = *input.studies().reproduction;
  const std::optional<core::PaperReference>& paper = input.studies().paper;
  md += "## Predicted against measured, at the tuned k\n\n";
  md +=
      "Target peaks filtered as the test data were (40 Hz zero-phase); delta-V at the first "
      "common velocity; duration = model time to common velocity against Table 3's dt.\n\n";
  md +=
      "| test | a_x g model / meas | err | a_y g model / meas | err | delta-V km/h model / "
      "meas | err | duration s model / meas | err |\n|---|---|---|---|---|---|---|---|---|\n";
  for (const TunedTest& t : r.tests) {
    if (!t.tuned) continue;
    md += "| " + t.id + " |";
    const int digits[4] = {3, 3, 2, 3};
    for (int q = 0; q < 4; ++q) {
      const Quantity x = QuantitiesOf(t)[static_cast<std::size_t>(q)];
      const std::string f = "%." + std::to_string(digits[q]) + "f";
      md += " " + Format(f.c_str(), x.model) + " / " + Opt(x.measured, f.c_str()) + " | " +
            Pct(RelativeError(x.model, x.measured)) + " |";
    }
    md += "\n";
  }
  md += "| **mean** |";
  for (int q = 0; q < 4; ++q) md += " | " + Pct(MeanErrors(r, q).first) + " |";
  md += "\n| **mean abs** |";
  for (int q = 0; q < 4; ++q) md += " | " + Opt(MeanErrors(r, q).second, "%.1f %%", 0.01) + " |";
  md += "\n\n";
  const auto [ax_mean, ax_abs] = MeanErrors(r, 0);
  std::string paper_note;
  if (paper) {
    paper_note = Format(" (paper: mean %+.0f %%, mean absolute %.0f %%)",
                        100 * paper->peak_ax_mean_error, 100 * paper->peak_ax_mean_abs_error);
  }
  md += "**Acceptance (mean absolute peak a_x error at most 10 %): " +
        std::string(ax_abs && *ax_abs <= kAcceptPeakAxMeanAbs ? "met" : "NOT met") + "**: mean " +
        Pct(ax_mean) + ", mean absolute " + Opt(ax_abs, "%.1f %%", 0.01) + paper_note + ".\n\n";
  md += "![peak a_x, model against measured](plots/peak_ax_scatter.png)\n\n";

  // Misses and how much of them the estimated inputs can account for.
  bool any_miss = false;
  for (const studies::SensitivityStudy& s : r.miss_sensitivities) {
    const TunedTest* t = FindTest(r, s.scene_id);
    if (!t) continue;
    const auto error =
        RelativeError(t->summary.target.peak_ax_mps2 / kG_mps2, t->scenario.measured.peak_ax_g);
    if (!error) continue;
    if (!any_miss) {
      md += Format(
          "Tests whose peak a_x misses by more than %.0f %%, and how far the estimated "
          "inputs (mu_slide, mu_tire, masses, yaw inertias, contact point, patch width; "
          "k re-tuned to the damage each time) can move it toward the measurement, from "
          "that test's own sensitivity study (`sensitivity_<id>.csv`):\n\n",
          100 * r.options.miss_threshold);
      any_miss = true;
    }
    const auto [sum, rss] = HelpfulPeakAxChange(s, *error);
    md += Format(
        "- **%s** misses by %+.1f %%; the inputs at the ends of their ranges can move it "
        "by %.1f %% together in the worst case (%.1f %% root-sum-square), so they %s.\n",
        s.scene_id.c_str(), 100 * *error, 100 * sum, 100 * rss,
        sum >= std::abs(*error)
            ? "could account for the miss only with every input at its helpful end"
            : "cannot account for all of it");
  }
  if (any_miss) md += "\n";
  for (const std::string& e : r.sensitivity_errors) md += "- sensitivity failed: " + e + "\n";
  md += "Time histories (model; the paper's measured curves are not in the data):\n\n";
  for (const TunedTest& t : r.tests) {
    if (!t.tuned) continue;
    md += "- " + t.id + ": [target a_x](plots/" + t.id + "_target_ax.png), [velocities](plots/" +
          t.id + "_velocities.png)\n";
  }
  md += "\n";
  for (const std::string& w : input.plot_warnings) md += "- plot warning: " + w + "\n";
  if (!input.plot_warnings.empty()) md += "\n";
}

void AppendBumperForceSection(const ReportInput& input, std::string& md) {
  if (!input.studies().reproduction) return;
  const studies::PaperReproduction& r = *input.studies().reproduction;
  const std::optional<core::PaperReference>& paper = input.studies().paper;
  md += "## Peak bumper forces (Table 4)\n\n";
  md +=
      "Instrumented-bumper tests: peak magnitudes of the inter-vehicle force along each "
      "vehicle's x and y, model (unfiltered, at the tuned k) against Table 4.\n\n";
  md +=
      "| test | frame | Fx model N | Fx meas N | err | Fy model N | Fy meas N | err |\n"
      "|---|---|---|---|---|---|---|---|\n";
  bool any = false;
  for (const TunedTest& t : r.tests) {
    const core::MeasuredValues& m = t.scenario.measured;
    if (!t.tuned || !(m.bullet_fx_N || m.target_fx_N)) continue;
    any = true;
    auto mag = [](const std::optional<double>& x) {
      return x ? std::optional<double>(std::abs(*x)) : std::nullopt;
    };
    auto row = [&](const char* frame, double fx, const std::optional<double>& mfx, double fy,
                   const std::optional<double>& mfy) {
      md += Format("| %s | %s | %.0f | ", t.id.c_str(), frame, fx) + Opt(mag(mfx), "%.0f") + " | " +
            Pct(RelativeError(fx, mag(mfx))) + Format(" | %.0f | ", fy) + Opt(mag(mfy), "%.0f") +
            " | " + Pct(RelativeError(fy, mag(mfy))) + " |\n";
    };
    row("bullet", t.forces.bullet_fx_N, m.bullet_fx_N, t.forces.bullet_fy_N, m.bullet_fy_N);
    row("target", t.forces.target_fx_N, m.target_fx_N, t.forces.target_fy_N, m.target_fy_N);
  }
  if (!any) md += "| (no test has Table 4 forces) | | | | | | | |\n";
  md += "\n";
  if (paper) {
    md += Format(
        "Paper (Fig. 12): peak lateral force error %+.1f %% (M2), %+.1f %% (M4); friction "
        "fitted from the bumper forces %.2f (M2), %.2f (M4) against the model's "
        "mu_slide 0.5. Table: `bumper_forces.csv`.\n\n",
        100 * paper->peak_lateral_force_error_M2, 100 * paper->peak_lateral_force_error_M4,
        paper->mu_slide_M2, paper->mu_slide_M4);
  }
}

void AppendModelLimitsSection(const ReportInput& input, std::string& md) {
  if (!input.studies().reproduction) return;
  const studies::PaperReproduction& r = *input.studies().reproduction;
  md += "## Where the planar model cannot follow the tests\n\n";
  md += "These are the inputs of the discrepancy workflow.\n\n";
  md +=
      "**Target lateral acceleration while its tires grip.** With both target axles gripping "
      "the model holds the target laterally (dv/dt = dr/dt = 0, so a_y = 0: Table 1), while the "
      "real body sways on its suspension and tires (the paper's Discussion: a two "
      "degree-of-freedom model would show it).\n\n";
  md +=
      "| test | target tires first slip at s | model a_y g | measured a_y g |\n"
      "|---|---|---|---|\n";
  for (const TunedTest& t : r.tests) {
    if (!t.tuned) continue;
    const auto slip = FirstTargetSlip_s(t.trajectory);
    md += "| " + t.id + " | " + (slip ? Format("%.3f", *slip) : std::string("never (grip)")) +
          Format(" | %+.3f | ", t.summary.target.peak_ay_mps2 / kG_mps2) +
          Opt(t.scenario.measured.peak_ay_g, "%+.3f") + " |\n";
  }
  md +=
      "\n**Delta-V and the momentum bound.** The tires exert no longitudinal force, so along "
      "the target's x the pair conserves momentum; were the two cars to reach a common "
      "velocity along x, the target's delta-V would be at most m_b / (m_b + m_t) * V_closing,x. "
      "The model's pulse ends at the first stick of the contact point, before the bodies share "
      "a velocity (they still turn), so its delta-V at first common velocity stays below that "
      "bound; a measured delta-V near or above it means the test's pulse carried more than a "
      "common-velocity exchange (restitution of the elastic structure, lateral sway, "
      "accelerometer integration).\n\n";
  md +=
      "| test | V_closing,x km/h | bound km/h | model dV km/h | measured dV km/h | model / "
      "bound | model / measured | measured / bound |\n|---|---|---|---|---|---|---|---|\n";
  int lower = 0, count = 0;
  double worst = 0.0;
  for (const TunedTest& t : r.tests) {
    if (!t.tuned) continue;
    const double bound = t.momentum_bound_dv_mps;
    const double model = t.summary.target.delta_v_mps;
    const auto meas = t.scenario.measured.delta_v_mps;
    if (meas) {
      ++count;
      if (model < *meas) ++lower;
      worst = std::min(worst, (model - *meas) / *meas);
    }
    md += Format("| %s | %.2f | %.2f | %.2f | ", t.id.c_str(),
                 studies::ClosingSpeedAlongTargetX_mps(t.scenario) / kKph_mps, bound / kKph_mps,
                 model / kKph_mps) +
          Opt(meas, "%.2f", kKph_mps) + Format(" | %.2f | ", model / bound) +
          (meas ? Format("%.2f", model / *meas) : std::string("-")) + " | " +
          (meas ? Format("%.2f", *meas / bound) : std::string("-")) + " |\n";
  }
  md += Format(
      "\nThe model's delta-V is below the measured one in %d of %d tests (by up to "
      "%.0f %%); the paper reported that its model predicted delta-V well. Table: "
      "`delta_v_bound.csv`.\n\n",
      lower, count, -100 * worst);
  md +=
      "**Pulse duration.** The model's pulse (time to the first common velocity) is set by the "
      "spring and friction alone; the measured dt also holds the structures' and suspensions' "
      "slower settling. See the duration column of the comparison above.\n\n";
}

void AppendSpeedAngleSection(const ReportInput& input, std::string& md) {
  if (!input.studies().reproduction) return;
  const studies::PaperReproduction& r = *input.studies().reproduction;
  md += "## Speed for angle (Fig. 13)\n\n";
  md +=
      "For each approach angle, the approach speed that reproduces the measured sliding "
      "distance at the test's tuned k (`sideswipe sweep --tune`). The same damage comes from a "
      "slow, shallow or a fast, steep strike: a steeper angle loads the spring faster (more "
      "lateral closing speed), friction builds sooner and stops the sliding sooner, and less "
      "of the speed lies along the side, so more speed is needed.\n\n";
  md += "![speed-angle family](plots/speed_angle_families.png)\n\n";
  md +=
      "| test | k lbf/in | 5 deg km/h | 15 deg km/h | 30 deg km/h | test km/h |\n"
      "|---|---|---|---|---|---|\n";
  for (const studies::SpeedAngleFamily& f : r.families) {
    auto at = [&](double deg) {
      for (const studies::SpeedSolution& s : f.points) {
        if (std::abs(s.approach_angle_rad / core::units::kDeg_rad - deg) < 1e-6) {
          return s.solved ? Format("%.2f", s.approach_speed_mps / kKph_mps)
                          : std::string("none: ") + s.note;
        }
      }
      return std::string("-");
    };
    md += Format("| %s | %.1f | ", f.scene_id.c_str(), f.k_N_per_m / kLbfPerIn_N_per_m) + at(5) +
          " | " + at(15) + " | " + at(30) + Format(" | %.2f |\n", f.scene_speed_mps / kKph_mps);
  }
  for (const std::string& e : r.family_errors) md += "\nFailed: " + e + "\n";
  md += "\nTable: `speed_angle_families.csv`.\n\n";
}

void AppendSensitivitySection(const ReportInput& input, std::string& md) {
  if (!input.studies().reproduction || !input.studies().reproduction->sensitivity) return;
  const studies::SensitivityStudy& s = *input.studies().reproduction->sensitivity;
  const std::optional<core::PaperReference>& paper = input.studies().paper;
  md += "## Sensitivity (" + s.scene_id + ")\n\n";
  const auto& k_input = s.inputs.front();
  if (k_input.low.direct && k_input.high.direct) {
    const double ax_lo = k_input.low.direct->peak_target_ax_mps2;
    const double ax_hi = k_input.high.direct->peak_target_ax_mps2;
    const double sl_lo = k_input.low.direct->sliding_distance_m;
    const double sl_hi = k_input.high.direct->sliding_distance_m;
    md += Format(
        "k from 100 to 150 lbf/in at the test's speed: peak a_x %+.1f %%, sliding "
        "distance (so damage length) %+.1f %%",
        100 * (ax_hi - ax_lo) / std::abs(ax_lo), 100 * (sl_hi - sl_lo) / sl_lo);
    if (paper) {
      md += Format(
          "; the paper reports about %+.0f %% on peak accelerations and damage lengths: "
          "a stiffer spring stops the sliding sooner, so the damage length falls (the "
          "paper's \"damage lengths\" read as a slip, docs/model.md)",
          100 * paper->k_100_to_150_effect);
    }
    md += ".\n\n";
  }
  md += SensitivityMarkdown(s);
  md += "![tornado](plots/tornado_" + s.scene_id + ".png)\n\nTable: `sensitivity_" + s.scene_id +
        ".csv`.\n\n";
}

void AppendReconstructionSection(const ReportInput& input, std::string& md) {
  if (!input.studies().reproduction) return;
  const studies::PaperReproduction& r = *input.studies().reproduction;
  md += "## Reconstruction example\n\n";
  if (!r.reconstruction) {
    md += "Not run: " + r.reconstruction_error + "\n\n";
    return;
  }
  const studies::ReconstructResult& rec = *r.reconstruction;
  md += "What a reconstruction engineer gets from the damage alone (`sideswipe reconstruct " +
        rec.scene_id +
        "`): the closing speeds that reproduce the measured damage when the "
        "approach angle and the other inputs are uncertain.\n\n";
  md += ReconstructMarkdown(rec);
  if (const TunedTest* t = FindTest(r, rec.scene_id)) {
    const double v = studies::ClosingSpeed_mps(t->scenario) / kKph_mps;
    const bool inside =
        v >= rec.closing_speed_mps.p5 / kKph_mps && v <= rec.closing_speed_mps.p95 / kKph_mps;
    md += Format("The test's true closing speed, %.2f km/h, lies %s the 5-95 %% interval.\n\n", v,
                 inside ? "inside" : "outside");
  }
  md += "![closing-speed histogram](plots/reconstruction_" + rec.scene_id +
        ".png)\n\nSamples: `reconstruction_" + rec.scene_id + "_samples.csv`.\n\n";
}

}  // namespace sideswipe::report
