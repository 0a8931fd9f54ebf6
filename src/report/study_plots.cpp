// gnuplot scripts of the studies' plots (see study_plots.h).
#include "report/study_plots.h"

#include <algorithm>
#include <cmath>

#include "core/gnuplot_plot.h"
#include "core/text_format.h"
#include "core/units.h"

namespace sideswipe::report {
namespace {

using core::Format;

using core::GnuplotPlot;
using core::GnuplotQuote;
using core::RenderGnuplot;
using studies::kSensitivityOutputNames;
using studies::Percentiles;
using studies::PosteriorResult;
using studies::PosteriorSample;
using studies::ReconstructResult;
using studies::ReconstructSample;
using studies::RelativeChange;
using studies::SensitivityInput;
using studies::SensitivityStudy;
using studies::SpeedAngleFamily;
using studies::SpeedSolution;

using core::units::kDeg_rad;
using core::units::kKph_mps;

/// A change as gnuplot data: percent, or NaN (skipped) when missing.
std::string Percent(const std::optional<double>& change) {
  return change ? Format("%.6g", 100.0 * *change) : std::string("NaN");
}

/// `text` with the characters that gnuplot's enhanced text mode interprets (_ ^ @ & ~ { })
/// escaped, for single-quoted strings.
std::string EnhancedTextEscape(const std::string& text) {
  std::string out;
  for (const char c : text) {
    if (c == '_' || c == '^' || c == '@' || c == '&' || c == '~' || c == '{' || c == '}') {
      out += '\\';
    }
    out += c;
  }
  return out;
}

/// Bins of the histogram of closing speeds [-].
constexpr int kHistogramBins = 40;

}  // namespace

std::optional<std::string> PlotSpeedAngleFamilies(const std::filesystem::path& dir,
                                                  const std::string& name,
                                                  const std::vector<SpeedAngleFamily>& families) {
  GnuplotPlot plot;
  plot.dir = dir;
  plot.name = name;
  std::string data =
      "# angle_deg approach_speed_kph (one block per scene; unsolved angles left "
      "out)\n";
  std::string marks = "# scene own angle_deg, own approach_speed_kph\n";
  for (std::size_t f = 0; f < families.size(); ++f) {
    const SpeedAngleFamily& family = families[f];
    if (f > 0) data += "\n\n";
    data += "# " + family.scene_id + "\n";
    for (const SpeedSolution& s : family.points) {
      if (s.solved) {
        data += Format("%.6g ", s.approach_angle_rad / kDeg_rad) +
                Format("%.6g\n", s.approach_speed_mps / kKph_mps);
      }
    }
    marks += Format("%.6g ", family.scene_angle_rad / kDeg_rad) +
             Format("%.6g ", family.scene_speed_mps / kKph_mps) + family.scene_id + "\n";
  }
  plot.data_files = {{name + ".dat", data}, {name + "_tests.dat", marks}};
  plot.script =
      "set title 'Approach speed that reproduces the measured sliding distance (cf. paper "
      "Fig. 13)'\n"
      "set xlabel 'approach angle [deg]'\nset ylabel 'approach speed [km/h]'\n"
      "set grid\nset key left top\n";
  std::string command = "plot ";
  for (std::size_t f = 0; f < families.size(); ++f) {
    const SpeedAngleFamily& family = families[f];
    const std::string k_text =
        Format("%.0f lbf/in", family.k_N_per_m / core::units::kLbfPerIn_N_per_m);
    command += GnuplotQuote(name + ".dat") + " index " + std::to_string(f) +
               " using 1:2 with linespoints pt 7 ps 0.5 lw 1.5 title " +
               GnuplotQuote(family.scene_id + " (k " + k_text + ")") + ", ";
  }
  command += GnuplotQuote(name + "_tests.dat") +
             " using 1:2 with points pt 12 ps 2.5 lw 2 lc rgb 'black' title 'test (own angle, "
             "speed)'\n";
  plot.script += command;
  return RenderGnuplot(plot);
}

std::optional<std::string> PlotTornado(const std::filesystem::path& dir, const std::string& name,
                                       const SensitivityStudy& study) {
  GnuplotPlot plot;
  plot.dir = dir;
  plot.name = name;
  plot.width_px = 1200;
  plot.height_px = 850;
  std::string data =
      "# row; per output (peak a_x, delta-V, sliding, time to common velocity): direct low, "
      "direct high, re-tuned low, re-tuned high [% change from the tuned baseline]\n";
  std::string ytics = "set ytics (";
  const int n = static_cast<int>(study.inputs.size());
  for (int i = 0; i < n; ++i) {
    const SensitivityInput& input = study.inputs[static_cast<std::size_t>(i)];
    const int row = n - i;  // first input on top
    data += std::to_string(row);
    for (int o = 0; o < 4; ++o) {
      data += " " + Percent(RelativeChange(study, input.low.direct, o));
      data += " " + Percent(RelativeChange(study, input.high.direct, o));
      data += " " + Percent(RelativeChange(study, input.low.retuned, o));
      data += " " + Percent(RelativeChange(study, input.high.retuned, o));
    }
    data += "\n";
    ytics +=
        (i ? ", " : "") + GnuplotQuote(EnhancedTextEscape(input.name)) + " " + std::to_string(row);
  }
  ytics += ")\n";
  plot.data_files = {{name + ".dat", data}};
  std::string s = ytics;
  s += "set style fill transparent solid 0.6 noborder\nset grid x\nset xzeroaxis lt -1\n";
  s +=
      "set yrange [0.3:" + std::to_string(n) + ".7]\nset xlabel 'change from tuned baseline [%]'\n";
  s += "bar(c) = column(c)\nlo(c) = (column(c) < 0 ? column(c) : 0)\n"
       "hi(c) = (column(c) > 0 ? column(c) : 0)\n";
  s += "set tmargin 4\nset multiplot layout 2,2 title " +
       GnuplotQuote("Sensitivity of " + study.scene_id +
                    Format(" (tuned k %.0f lbf/in)",
                           study.tuned_k_N_per_m / core::units::kLbfPerIn_N_per_m)) +
       "\n";
  const char* colours[4] = {"#9ecae1", "#08519c", "#fdae6b", "#a63603"};
  const char* labels[4] = {"direct, low end", "direct, high end", "re-tuned, low end",
                           "re-tuned, high end"};
  const double offsets[4][2] = {{-0.40, -0.02}, {-0.40, -0.02}, {0.02, 0.40}, {0.02, 0.40}};
  for (int o = 0; o < 4; ++o) {
    // An output whose baseline is 0 (a held car's peak a_x or delta-V) has no relative change:
    // its panel gets a fixed axis, since gnuplot cannot autoscale a column of NaN.
    bool any = false;
    for (const SensitivityInput& input : study.inputs) {
      for (const auto* outputs :
           {&input.low.direct, &input.high.direct, &input.low.retuned, &input.high.retuned}) {
        any = any || RelativeChange(study, *outputs, o).has_value();
      }
    }
    s += "set title " +
         GnuplotQuote(EnhancedTextEscape(kSensitivityOutputNames[o]) +
                      (any ? "" : " (no relative change: its baseline is 0)")) +
         "\n" + (any ? "set autoscale x\n" : "set xrange [-1:1]\n");
    s += std::string(o == 0 ? "set key at screen 0.5, 0.955 center top horizontal font ',9'\n"
                            : "unset key\n");
    s += "plot ";
    for (int series = 0; series < 4; ++series) {
      const int c = 2 + 4 * o + series;
      const std::string col = std::to_string(c);
      s += GnuplotQuote(name + ".dat") + " using (bar(" + col + ")/2):1:(lo(" + col + ")):(hi(" +
           col + ")):($1" + Format("%+.2f", offsets[series][0]) + "):($1" +
           Format("%+.2f", offsets[series][1]) + ") with boxxyerror lc rgb '" + colours[series] +
           "' title " + GnuplotQuote(labels[series]) + (series < 3 ? ", " : "\n");
    }
  }
  s += "unset multiplot\n";
  plot.script = s;
  return RenderGnuplot(plot);
}

namespace {

/// Histogram of `speeds_kph` weighted by `weights` (each sample's share when `weighted`, else a
/// count) with the 5/50/95 percentile marks `p` [m/s].
std::optional<std::string> PlotSpeedHistogram(const std::filesystem::path& dir,
                                              const std::string& name, const std::string& title,
                                              const std::vector<double>& speeds_kph,
                                              const std::vector<double>& weights, bool weighted,
                                              const Percentiles& p) {
  GnuplotPlot plot;
  plot.dir = dir;
  plot.name = name;
  std::string data = weighted ? "# closing_speed_kph_bin_centre posterior_share\n"
                              : "# closing_speed_kph_bin_centre count\n";
  double width = 1.0;
  if (!speeds_kph.empty()) {
    const auto [lo_it, hi_it] = std::minmax_element(speeds_kph.begin(), speeds_kph.end());
    const double lo = *lo_it;
    const double hi = std::max(*hi_it, lo + 1e-6);
    width = (hi - lo) / kHistogramBins;
    std::vector<double> counts(kHistogramBins, 0.0);
    for (std::size_t i = 0; i < speeds_kph.size(); ++i) {
      const int bin = std::min(kHistogramBins - 1, static_cast<int>((speeds_kph[i] - lo) / width));
      counts[static_cast<std::size_t>(bin)] += weights[i];
    }
    for (int b = 0; b < kHistogramBins; ++b) {
      data += Format("%.6g ", lo + (b + 0.5) * width) +
              Format("%.6g", counts[static_cast<std::size_t>(b)]) + "\n";
    }
  }
  plot.data_files = {{name + ".dat", data}};
  std::string s = "set title " + GnuplotQuote(title) + "\n";
  s += std::string("set xlabel 'closing speed [km/h]'\nset ylabel '") +
       (weighted ? "posterior share" : "samples") + "'\nset grid\n";
  s += "set style fill solid 0.6 border lc rgb '#08519c'\nset boxwidth " + Format("%.6g", width) +
       "\n";
  const double marks[3] = {p.p5, p.p50, p.p95};
  const char* labels[3] = {"5 %", "50 %", "95 %"};
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(marks[i])) continue;
    const double x = marks[i] / kKph_mps;
    s += "set arrow from " + Format("%.6g", x) + ", graph 0 to " + Format("%.6g", x) +
         ", graph 1 nohead lw 2 dt 2 lc rgb '#a63603'\n";
    s += "set label " + GnuplotQuote(std::string(labels[i]) + Format(" %.2f", x)) + " at " +
         Format("%.6g", x) + ", graph 0.95 offset 0.5,0 font ',9'\n";
  }
  s += "plot " + GnuplotQuote(name + ".dat") + " using 1:2 with boxes lc rgb '#6baed6' title " +
       (weighted ? "'weighted samples'" : "'solved samples'") + "\n";
  plot.script = s;
  return RenderGnuplot(plot);
}

}  // namespace

std::optional<std::string> PlotReconstructionHistogram(const std::filesystem::path& dir,
                                                       const std::string& name,
                                                       const ReconstructResult& result) {
  std::vector<double> speeds_kph;
  for (const ReconstructSample& s : result.samples) {
    if (s.solved) speeds_kph.push_back(s.closing_speed_mps / kKph_mps);
  }
  return PlotSpeedHistogram(dir, name,
                            "Closing speeds that reproduce the damage of " + result.scene_id +
                                " (" + std::to_string(result.solved) + " samples)",
                            speeds_kph, std::vector<double>(speeds_kph.size(), 1.0), false,
                            result.closing_speed_mps);
}

std::optional<std::string> PlotPosteriorHistogram(const std::filesystem::path& dir,
                                                  const std::string& name,
                                                  const PosteriorResult& result) {
  std::vector<double> speeds_kph, weights;
  for (const PosteriorSample& s : result.samples) {
    if (!(s.weight > 0.0)) continue;
    speeds_kph.push_back(s.run.closing_speed_mps / kKph_mps);
    weights.push_back(s.weight);
  }
  return PlotSpeedHistogram(dir, name,
                            "Posterior of the closing speed of " + result.scene_id +
                                Format(" (effective sample size %.0f)", result.effective_samples),
                            speeds_kph, weights, true, result.closing_speed_mps);
}

}  // namespace sideswipe::report
