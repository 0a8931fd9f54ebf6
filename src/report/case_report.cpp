// The case report's HTML page (see case_report.h).
#include "report/case_report.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>

#include "core/base64.h"
#include "core/gnuplot_plot.h"
#include "core/text_format.h"
#include "core/trajectory_io.h"
#include "core/units.h"
#include "core/value_status.h"
#include "models/model_kind.h"
#include "report/study_plots.h"
#include "studies/damage_match.h"
#include "studies/uncertain_inputs.h"

namespace sideswipe::report {
namespace {

using core::Format;
using core::units::kG_mps2;
using core::units::kKph_mps;
using studies::CaseStudy;
using studies::Percentiles;

std::string ReadBytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return "";
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string PngImg(const std::string& png, const std::string& alt) {
  return "<img alt=\"" + HtmlEscape(alt) + "\" src=\"data:image/png;base64," +
         core::Base64Encode(png) + "\">";
}

/// The PNG `<plot_dir>/<name>.png` as an <img>, or the plotting problem as a note (and warning).
std::string PlotImg(const std::filesystem::path& plot_dir, const std::string& name,
                    const std::optional<std::string>& error, const std::string& alt,
                    std::vector<std::string>& warnings) {
  if (error) {
    warnings.push_back(name + ": " + *error);
    return "<p class=\"warn\">Plot not drawn: " + HtmlEscape(*error) + "</p>";
  }
  const std::string png = ReadBytes(plot_dir / (name + ".png"));
  if (png.empty()) {
    warnings.push_back(name + ": no PNG written");
    return "<p class=\"warn\">Plot not drawn: no PNG written.</p>";
  }
  return "<figure>" + PngImg(png, alt) + "<figcaption>" + HtmlEscape(alt) +
         "</figcaption></figure>";
}

/// A number the page shows, marked with the SI value results.json holds for it (the <data>
/// element), so a reader or a test can find each in results.json.
std::string Num(double si, double scale, const char* format) {
  if (!std::isfinite(si)) return "&ndash;";
  return Format("<data value=\"%.17g\">", si) + Format(format, si / scale) + "</data>";
}
/// The same with `decimals` decimals.
std::string NumFixed(double si, double scale, int decimals) {
  if (!std::isfinite(si)) return "&ndash;";
  return Format("<data value=\"%.17g\">", si) + Format("%.*f", decimals, si / scale) + "</data>";
}
std::string Kph(double mps) { return Num(mps, kKph_mps, "%.1f"); }
/// Accelerations to 1 mg: a filtered peak of a few mg (a light sideswipe) still shows its value.
std::string Gees(double mps2) { return Num(mps2, kG_mps2, "%.3f"); }

std::string Interval(const Percentiles& p, double scale, const char* format) {
  if (std::isnan(p.p50)) return "&ndash;";
  if (Num(p.p5, scale, format) == Num(p.p95, scale, format)) return Num(p.p50, scale, format);
  return Num(p.p5, scale, format) + " &ndash; " + Num(p.p95, scale, format) + " (median " +
         Num(p.p50, scale, format) + ")";
}

/// An evidence check's numbers are in its display unit; results.json holds them so.
std::string Shown(double value, int decimals) { return NumFixed(value, 1.0, decimals); }

/// Decimals of an evidence item's measured value and uncertainty: as many as its uncertainty
/// supports (core::DecimalsForSpread), else three significant figures of the value.
int EvidenceDecimals(const studies::EvidenceCheck& e) {
  return e.spread > 0.0 ? core::DecimalsForSpread(e.spread)
                        : core::DecimalsForSignificant(e.measured, 3);
}

/// Decimals of the posterior's interval of an item: the measured value's, or more where the
/// interval's own largest end needs them for two significant figures.
int IntervalDecimals(const studies::EvidenceCheck& e, const Percentiles& p) {
  const double largest = std::max({std::abs(p.p5), std::abs(p.p50), std::abs(p.p95)});
  return std::max(EvidenceDecimals(e), core::DecimalsForSignificant(largest, 2));
}

/// The time histories of the median case: contact forces and the target's accelerations.
std::optional<std::string> PlotTimeHistories(const std::filesystem::path& dir,
                                             const studies::SceneRun& run) {
  std::string data = "# t_s normal_kN tangent_kN target_ax_g target_ay_g\n";
  for (const core::Sample& s : run.trajectory.samples) {
    data += Format("%.4f %.5g %.5g %.5g %.5g\n", s.t_s, s.contact.normal_force_N / 1000.0,
                   s.contact.tangent_force_N / 1000.0, s.target.ax_mps2 / kG_mps2,
                   s.target.ay_mps2 / kG_mps2);
  }
  core::GnuplotPlot plot;
  plot.dir = dir;
  plot.name = "time_histories";
  plot.width_px = 900;
  plot.height_px = 560;
  plot.data_files = {{"time_histories.dat", data}};
  plot.script =
      "set multiplot layout 2,1\n"
      "set grid\nset key right top\n"
      "set ylabel 'contact force [kN]'\n"
      "plot 'time_histories.dat' u 1:2 w l lw 2 t 'normal (on the target)', "
      "'' u 1:3 w l lw 2 t 'tangential'\n"
      "set xlabel 'time from first contact [s]'\nset ylabel 'target acceleration [g]'\n"
      "plot 'time_histories.dat' u 1:4 w l lw 2 t 'a_x (unfiltered)', "
      "'' u 1:5 w l lw 2 t 'a_y (unfiltered)'\n"
      "unset multiplot\n";
  return core::RenderGnuplot(plot);
}

void Row(std::string& html, std::initializer_list<std::string> cells) {
  html += "<tr>";
  for (const std::string& c : cells) html += "<td>" + c + "</td>";
  html += "</tr>\n";
}

void Head(std::string& html, std::initializer_list<const char*> cells) {
  html += "<table><thead><tr>";
  for (const char* c : cells) html += std::string("<th>") + c + "</th>";
  html += "</tr></thead><tbody>\n";
}

/// The value-status table of one data file.
void InputsTable(std::string& html, const std::string& title, const std::string& path) {
  html += "<h3>" + HtmlEscape(title) + " <small>" + HtmlEscape(path) + "</small></h3>\n";
  std::vector<core::ValueStatus> values;
  try {
    values = core::ReadValueStatuses(path);
  } catch (const std::exception& e) {
    html += "<p class=\"warn\">" + HtmlEscape(e.what()) + "</p>\n";
    return;
  }
  Head(html, {"key", "value", "status", "source or rule"});
  for (const core::ValueStatus& v : values) {
    // Names and file references are not inputs of the physics.
    const bool reference = v.key == "id" || v.key == "title" || v.key == "name" ||
                           v.key.ends_with(".vehicle") || v.key.ends_with(".defaults");
    if (reference) continue;
    const std::string cls = core::StatusClass(v.status);
    // The value as its file writes it (results.json "input_statuses" holds the same text).
    Row(html, {"<code>" + HtmlEscape(v.key) + "</code>", "<code>" + HtmlEscape(v.value) + "</code>",
               "<span class=\"st " + cls + "\">" + cls +
                   (v.status.empty() || v.status == cls ? "" : " (" + HtmlEscape(v.status) + ")") +
                   "</span>",
               HtmlEscape(v.note)});
  }
  html += "</tbody></table>\n";
}

constexpr const char* kStyle = R"(
body{font-family:system-ui,-apple-system,"Segoe UI",Roboto,sans-serif;max-width:1000px;margin:2em auto;padding:0 1em;color:#1a1a1a;line-height:1.45}
h1{font-size:1.6em;margin-bottom:.2em}h2{border-bottom:2px solid #ddd;padding-bottom:.2em;margin-top:2em}
small{color:#666;font-weight:normal;font-size:.75em}.meta{color:#555}
table{border-collapse:collapse;margin:.6em 0;font-size:.92em}td,th{border:1px solid #ccc;padding:.25em .6em;text-align:left}
th{background:#f2f2f2}.answer{background:#eef5ff;border:1px solid #9bc;padding:.8em 1.2em;border-radius:6px}
.answer .big{font-size:1.35em;font-weight:600}.nosol{background:#fff0f0;border-color:#c99}
.warn{color:#a40}.st{padding:0 .4em;border-radius:3px;font-size:.9em}
.measured{background:#dfd}.estimate{background:#ffe9b3}.assumed{background:#eee}
img,video{max-width:100%;height:auto;border:1px solid #ddd}figure{margin:1em 0}figcaption{color:#555;font-size:.9em}
pre{background:#f7f7f7;padding:.6em;overflow:auto;font-size:.8em;max-height:30em}
.stills{display:flex;gap:1em;flex-wrap:wrap}.stills figure{flex:1 1 45%}
)";

}  // namespace

std::string HtmlEscape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

/// How the speed was weighed: the speed scan's resolution and its half-resolution check (or the
/// root solve, for an exact damage length).
std::string ScanParagraph(const studies::PosteriorResult& r) {
  if (r.options.method != studies::PosteriorMethod::kSpeedScan) {
    return "<p>The striking car's speed was solved per draw (an exact damage length: the root "
           "solve, weighted by the prior over the damage's slope).</p>\n";
  }
  std::string h =
      "<p>The striking car's speed is weighed by quadrature on a scan of the damage against "
      "speed over the whole prior, per draw of the other inputs (no rise of the damage with "
      "speed assumed): a base step of " +
      Num(r.scan_base_step_mps, kKph_mps, "%.1f") +
      " km/h, halved where the damage changes by more than " +
      Num(studies::kScanRefineSd, 1.0, "%.0f") + " sd between neighbouring points, " +
      Num(r.mean_scan_points, 1.0, "%.1f") + " points per draw on average. ";
  const auto& half = r.half_resolution;
  if (half.ran) {
    h += "At half that resolution (base step " + Num(half.base_step_mps, kKph_mps, "%.1f") +
         " km/h) the same draws give the striking car " +
         Interval(half.bullet_speed_mps, kKph_mps, "%.1f") + " km/h and the closing speed " +
         Interval(half.closing_speed_mps, kKph_mps, "%.1f") + " km/h.";
  } else {
    h += "The half-resolution check gave no weighted sample.";
  }
  return h + "</p>\n";
}

CaseReportFiles BuildCaseReport(const CaseReportInput& input,
                                const std::filesystem::path& plot_dir) {
  const CaseStudy& c = *input.study;
  const core::Scenario& s = c.scenario;
  const studies::PosteriorResult& r = c.reconstruction;
  const int samples = r.options.samples;
  const bool answered = c.no_solution.empty();
  CaseReportFiles files;
  std::string& h = files.html;
  h += "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n"
       "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n<title>Case " +
       HtmlEscape(s.id) + ": " + HtmlEscape(s.title) + "</title>\n<style>" + kStyle +
       "</style></head>\n<body>\n";
  h += "<h1>Case " + HtmlEscape(s.id) + ": " + HtmlEscape(s.title) + "</h1>\n";
  h += "<p class=\"meta\">" + HtmlEscape(s.bullet.name) + " (striking) into " +
       HtmlEscape(s.target.name) + " (struck, " +
       (s.impact.struck_side == core::StruckSide::kLeft ? "left" : "right") + " side). sideswipe " +
       HtmlEscape(input.version) + ", case file <code>" + HtmlEscape(input.case_file) +
       "</code>, " + std::to_string(samples) + " samples, seed " + std::to_string(r.options.seed) +
       ".</p>\n";

  // The answer.
  const std::string prior = Kph(r.prior_mps[0]) + " &ndash; " + Kph(r.prior_mps[1]) + " km/h";
  h += "<h2 id=\"answer\">Answer</h2>\n";
  if (!answered && c.evidence_unmatched) {
    h += "<div class=\"answer nosol\"><p class=\"big\">The evidence cannot be reproduced: " +
         HtmlEscape(c.no_solution) +
         ".</p><p>Check the damage length and the uncertainty ranges; no interval is given.</p>"
         "</div>\n";
  } else if (!answered) {
    h += "<div class=\"answer nosol\"><p class=\"big\">No answer: " + HtmlEscape(c.no_solution) +
         ".</p><p>This is a limit of the computation, not a finding about the evidence; no "
         "interval is given.</p></div>\n";
  } else {
    const bool target_moves = r.target_speed_mps.p95 > 0.0;
    h +=
        "<div class=\"answer\"><p class=\"big\">Striking car " +
        Interval(r.bullet_speed_mps, kKph_mps, "%.1f") + " km/h" +
        (target_moves ? ", struck car " + Interval(r.target_speed_mps, kKph_mps, "%.1f") + " km/h" +
                            (r.target_speed_mps.p5 == r.target_speed_mps.p95 ? " (as stated)" : "")
                      : std::string(", struck car at rest")) +
        "; closing speed " + Interval(r.closing_speed_mps, kKph_mps, "%.1f") +
        " km/h</p>\n<p>The closing speed is the magnitude of the striking car's velocity relative "
        "to the struck car at first contact. Each is the 90 % posterior interval (weighted 5th to "
        "95th percentile) of the spring "
        "model's reconstruction, with the striking car's approach speed uniform in " +
        prior +
        " before the evidence (the prior), every evidence item below and the inputs "
        "drawn from their ranges; effective sample size " +
        Num(r.effective_samples, 1.0, "%.0f") + " of " + std::to_string(samples) +
        " samples. The struck car's delta-V " + Interval(r.target_delta_v_mps, kKph_mps, "%.1f") +
        " km/h; its peak longitudinal acceleration " +
        Interval(r.peak_target_ax_mps2, kG_mps2, "%.3f") + " g.</p>\n";
    if (c.favoured >= 0) {
      h += "<p>Braking: " + HtmlEscape(c.braking_note) +
           "; the interval above is under that hypothesis (see <a href=\"#braking\">Braking</a>)."
           "</p>\n";
    }
    if (!c.few_samples.empty()) h += "<p class=\"warn\">" + HtmlEscape(c.few_samples) + ".</p>\n";
    if (r.failures > 0) {
      h += "<p class=\"warn\">" + std::to_string(r.failures) + " of " + std::to_string(samples) +
           " samples were dropped: their model run failed as drawn and again with a tenth of the "
           "step (the first: " +
           HtmlEscape(r.first_failure) + ").</p>\n";
    }
    h += ScanParagraph(r);
    h += "</div>\n";
  }
  if (!c.prior_excludes.empty()) {
    h += "<p class=\"warn\">" + HtmlEscape(c.prior_excludes) + ".</p>\n";
  }

  // Evidence.
  h += "<h2 id=\"evidence\">Evidence</h2>\n";
  Head(h, {"item", "measured", "uncertainty", "how it enters",
           "posterior 5 % &ndash; 95 % (median)", "verdict"});
  for (const studies::EvidenceCheck& e : c.evidence_checks) {
    const int decimals = EvidenceDecimals(e);
    std::string model = "&ndash;";
    if (e.model) {
      const int d = IntervalDecimals(e, *e.model);
      model = Shown(e.model->p5, d) + " &ndash; " + Shown(e.model->p95, d) + " (" +
              Shown(e.model->p50, d) + ")";
    }
    const std::string spread =
        e.spread > 0.0
            ? HtmlEscape(e.spread_kind) + " " + Shown(e.spread, decimals) + " " + HtmlEscape(e.unit)
            : HtmlEscape(e.spread_kind);
    Row(h, {HtmlEscape(e.name), Shown(e.measured, decimals) + " " + HtmlEscape(e.unit), spread,
            HtmlEscape(e.use), model, HtmlEscape(e.verdict)});
  }
  h += "</tbody></table>\n<p>The damage length is what each sample's speed is solved to "
       "reproduce. An item with an uncertainty is a likelihood: it weighs each sample by how "
       "well the sample's run reproduces it, so several items combine. The posterior's interval "
       "beside each item shows what the weighted samples give for it; an item far outside it "
       "says the inputs or the model miss something.</p>\n";

  // Inputs.
  h += "<h2 id=\"inputs\">Inputs and their status</h2>\n<p>Every value as written, with the "
       "status its file gives it: <span class=\"st measured\">measured</span> (measured on the "
       "case, printed in a test report or a published specification), <span class=\"st "
       "estimate\">estimate</span> (derived by a stated rule) or <span class=\"st "
       "assumed\">assumed</span> (no status given).</p>\n";
  InputsTable(h, "Case file", s.source_file);
  InputsTable(h, "Striking vehicle", s.bullet.source_file);
  InputsTable(h, "Struck vehicle", s.target.source_file);

  h += "<h3>Prior and the uncertain inputs drawn by the reconstruction</h3>\n<p>Prior on the "
       "striking car's approach speed: uniform in " +
       prior + " (" + HtmlEscape(r.evidence.prior_written) + ").</p>\n";
  Head(h, {"input", "range", "distribution", "from"});
  for (std::size_t i = 0; i < r.inputs.size(); ++i) {
    const studies::StudyInput& in = r.inputs[i];
    const bool normal = in.range.distribution == core::UncertainRange::Distribution::kNormal;
    Row(h, {HtmlEscape(studies::DisplayOf(in.path).name),
            HtmlEscape(studies::RangeText(in, r.scene_values[i])),
            normal ? "normal, cut at the range" : "uniform", HtmlEscape(in.range.origin)});
  }
  h += "</tbody></table>\n";

  // Method.
  const std::string measure = studies::MeasureName(studies::MeasureOf(r.options.solve.model));
  h += "<h2 id=\"method\">Method</h2>\n";
  h += "<p>The collision is modelled as two rigid bodies in the plane joined, while they "
       "overlap, by one lumped contact spring across the struck side with sliding friction along "
       "it; each axle's tires grip up to the Coulomb limit and then slide, and a braked car's "
       "tires share that limit with their braking force (docs/driver-inputs.md). This is the "
       "planar sideswipe model of the SAE 2004 paper the rig reproduces (docs/model.md), checked "
       "there against seven staged tests.</p>\n";
  h += "<p>The damage on the struck side fixes the " + HtmlEscape(measure) +
       " the model must produce, but not the speed: a stiffer contact, a steeper angle or more "
       "friction give the same damage at another speed. The reconstruction is a Bayesian "
       "posterior (docs/reconstruction.md): each of " +
       std::to_string(samples) +
       " samples draws every uncertain input from its distribution (table above), solves the "
       "striking car's approach speed that reproduces the damage, and is weighted by the prior "
       "density of that speed over the slope of damage against speed there, times the "
       "likelihood of every other evidence item. The answer is the weighted 5th, 50th and 95th "
       "percentile. When a case leaves a car's braking open, this runs once per hypothesis, and "
       "each hypothesis's mean weight (its marginal likelihood) says how well it explains the "
       "evidence; their ratio is the Bayes factor.</p>\n";
  h += "<p>The median case is the weighted sample nearest the median closing speed; its time "
       "histories and animation are shown below. The sensitivity study moves each input to the "
       "ends of its range around the median case, once with the stiffness held and once with "
       "the stiffness re-tuned so the damage still matches. The crush model (EDSMAC-style, "
       "docs/smac-notes.md) and the 3-D scene (Bullet bodies on suspensions) then solve their own "
       "speed for the same damage at the median case's inputs, as an independent check.</p>\n";

  // Results.
  h += "<h2 id=\"results\">Results</h2>\n";
  if (!answered) {
    h += "<p class=\"warn\">" + HtmlEscape(c.no_solution) + ".</p>\n";
  } else {
    Head(h, {"quantity (weighted)", "5 %", "50 %", "95 %"});
    auto prow = [&h](const char* name, const Percentiles& p, double scale, const char* f) {
      Row(h, {name, Num(p.p5, scale, f), Num(p.p50, scale, f), Num(p.p95, scale, f)});
    };
    prow("closing speed [km/h]", r.closing_speed_mps, kKph_mps, "%.2f");
    prow("struck car delta-V [km/h]", r.target_delta_v_mps, kKph_mps, "%.2f");
    prow("struck car peak a_x [g]", r.peak_target_ax_mps2, kG_mps2, "%.3f");
    h += "</tbody></table>\n";
    h += PlotImg(plot_dir, "closing_speed_histogram",
                 PlotPosteriorHistogram(plot_dir, "closing_speed_histogram", r),
                 "Posterior of the closing speed (each bar its share of the weight) with the "
                 "weighted 5/50/95 % percentiles",
                 files.warnings);
  }
  h += "<h3>Sensitivity around the median case</h3>\n";
  if (c.sensitivity) {
    h += PlotImg(plot_dir, "tornado", PlotTornado(plot_dir, "tornado", *c.sensitivity),
                 "Change of each output at the low and high end of each input, stiffness held "
                 "(direct) and re-tuned to the damage",
                 files.warnings);
  } else {
    h += "<p class=\"warn\">Not computed: " + HtmlEscape(c.sensitivity_note) + "</p>\n";
  }
  h += "<h3>Time histories of the median case</h3>\n";
  if (c.median) {
    const core::Summary& m = c.median->summary;
    h += "<p>Approach speed " + Kph(c.median->scenario.impact.approach_speed_mps) +
         " km/h, closing speed " + Kph(c.median->scenario.impact.ClosingSpeed_mps()) +
         " km/h, contact " + Num(m.contact.duration_s, 1.0, "%.3f") + " s, sliding distance " +
         Num(m.contact.sliding_distance_m, 1.0, "%.3f") + " m, struck car delta-V " +
         Kph(m.target.delta_v_mps) + " km/h, peak a_x " + Gees(m.target.peak_ax_mps2) +
         " g (filtered 40 Hz).</p>\n";
    h += PlotImg(plot_dir, "time_histories", PlotTimeHistories(plot_dir, *c.median),
                 "Contact forces and the struck car's accelerations of the median case",
                 files.warnings);
  } else {
    h += "<p class=\"warn\">No median case: " + HtmlEscape(c.no_solution) + "</p>\n";
  }
  h += "<h3>The three models at the median case's inputs</h3>\n";
  Head(h, {"model", "approach speed [km/h]", "closing speed [km/h]", "struck car delta-V [km/h]",
           "peak a_x [g]", "note"});
  for (const studies::ModelAnswer& a : c.models) {
    if (a.ran) {
      std::string note;
      if (a.speed.on_step()) {
        note = "damage length steps from " + NumFixed(a.speed.step_below_m, 1.0, 3) + " to " +
               NumFixed(a.speed.step_above_m, 1.0, 3) +
               " m at this speed: interpolated within the step";
      } else if (a.speed.bracketed()) {
        note = "damage length is a staircase in speed: " + Kph(a.speed.speed_lo_mps) + " &ndash; " +
               Kph(a.speed.speed_hi_mps) + " km/h give it";
      }
      Row(h, {models::ModelName(a.model), Kph(a.speed.approach_speed_mps),
              Kph(a.speed.closing_speed_mps), Kph(a.summary.target.delta_v_mps),
              Gees(a.summary.target.peak_ax_mps2), note});
    } else {
      Row(h, {models::ModelName(a.model), "&ndash;", "&ndash;", "&ndash;", "&ndash;",
              HtmlEscape(a.note)});
    }
  }
  h += "</tbody></table>\n";

  // Braking.
  h += "<h3 id=\"braking\">Braking</h3>\n";
  if (c.braking.empty()) {
    h += "<p>The braking question is " + HtmlEscape(c.braking_note) + ".</p>\n";
  } else {
    h += "<p>The case leaves the " +
         std::string(s.braking_question.vehicle == "bullet" ? "striking" : "struck") +
         " car's braking open; the reconstruction ran under each hypothesis with the same prior, "
         "inputs and evidence. " +
         HtmlEscape(c.braking_note.empty()
                        ? std::string("No hypothesis reproduces the evidence")
                        : std::string(1, static_cast<char>(std::toupper(c.braking_note[0]))) +
                              c.braking_note.substr(1)) +
         ".</p>\n";
    Head(h, {"hypothesis", "driver inputs", "closing speed [km/h]", "struck car delta-V [km/h]",
             "effective samples", "ln marginal likelihood (&plusmn; MC error)",
             "log<sub>10</sub> Bayes factor vs the favoured", "probability (equal prior odds)"});
    for (const studies::BrakingAnswer& b : c.braking) {
      if (!b.solved) {
        Row(h,
            {HtmlEscape(b.label), HtmlEscape(b.written.empty() ? "none" : b.written), "&ndash;",
             "&ndash;", "&ndash;", HtmlEscape(b.note), "&ndash;", Num(b.probability, 1.0, "%.3f")});
        continue;
      }
      const studies::PosteriorResult& p = b.posterior;
      Row(h,
          {HtmlEscape(b.label), HtmlEscape(b.written.empty() ? "none" : b.written),
           Interval(p.closing_speed_mps, kKph_mps, "%.1f"),
           Interval(p.target_delta_v_mps, kKph_mps, "%.1f"), Num(p.effective_samples, 1.0, "%.0f"),
           Num(p.log_evidence, 1.0, "%.2f") + " &plusmn; " + Num(p.log_evidence_se, 1.0, "%.2f"),
           Num(b.log10_bayes_factor, 1.0, "%.2f"), Num(b.probability, 1.0, "%.3f")});
    }
    h += "</tbody></table>\n<p>The marginal likelihood is the mean weight over all samples: the "
         "probability density of the evidence under that hypothesis, before the evidence is "
         "seen. Only evidence the hypotheses predict differently (here the struck car's "
         "motion) can tell them apart; the damage length alone is reproduced under each at some "
         "speed.</p>\n";
  }
  // Animation.
  const CaseAnimation& an = input.animation;
  h += "<h2 id=\"animation\">Animation of the median case</h2>\n";
  if (an.rendered) {
    h += Format(
        "<p>%d frames at %.0f fps, %dx%d, spring model, the presentation view (a camera "
        "that follows the contact); the poster and the stills are the moment of peak contact "
        "force (%.3f s).</p>\n",
        an.frames, an.fps, an.width_px, an.height_px, an.poster_t_s);
    h += "<video controls muted playsinline preload=\"auto\" poster=\"data:image/png;base64," +
         core::Base64Encode(an.poster_png) +
         "\"><source type=\"video/mp4\" src=\"data:video/mp4;"
         "base64," +
         core::Base64Encode(an.mp4) + "\"></video>\n";
    if (!an.stills.empty()) {
      h += "<div class=\"stills\">";
      for (const CaseStill& still : an.stills) {
        h += "<figure>" + PngImg(still.png, still.caption) + "<figcaption>" +
             HtmlEscape(still.caption) + "</figcaption></figure>";
      }
      h += "</div>\n";
    }
  } else {
    h += "<p class=\"warn\">No animation: " + HtmlEscape(an.error) + "</p>\n";
  }

  // Limits.
  h += "<h2 id=\"limits\">What the model does not cover</h2>\n<ul>\n"
       "<li>Low-speed sideswipes only: closing speeds up to 60 km/h, bodies that stay on their "
       "wheels and do not interlock (docs/input-bounds.md).</li>\n"
       "<li>The spring model has no crush: the damage length is the sliding distance plus the "
       "contact-patch width. A crush depth is compared with the crush model's answer only; paint "
       "transfer is not matched.</li>\n"
       "<li>Bodies ride flat in the spring and crush models (no roll, pitch or suspension); the "
       "3-D scene has them and is shown beside.</li>\n"
       "<li>The interval holds only as far as the prior and the ranges do: an input outside its "
       "range, or an effect the model lacks (a steered striking car, tire forces beyond the "
       "Coulomb limit), moves the truth outside it. Where the model is right the 90 % is "
       "calibrated: on synthetic cases drawn from the prior (docs/reconstruction.md, "
       "simulation-based calibration) the 90 % interval held the truth within its binomial "
       "band; truths with an effect the model lacks are covered less often.</li>\n"
       "<li>The stiffness is drawn from the range the paper tuned for one pair of cars; other "
       "structures may be stiffer or softer.</li>\n</ul>\n";

  // Repeat.
  h += "<h2 id=\"repeat\">Repeating this run</h2>\n<p>sideswipe " + HtmlEscape(input.version) +
       "</p>\n<pre>" + HtmlEscape(input.command) + "</pre>\n";
  if (!files.warnings.empty()) {
    h += "<p class=\"warn\">Plot problems:</p><ul>";
    for (const std::string& w : files.warnings) h += "<li>" + HtmlEscape(w) + "</li>";
    h += "</ul>\n";
  }
  h += "<details><summary>Resolved inputs (SI, after the vehicle files and defaults)</summary>"
       "<pre>" +
       HtmlEscape(core::ResolvedScenarioJson(s)) + "</pre></details>\n";
  h += "<details><summary>Case file as given</summary><pre>" +
       HtmlEscape(ReadBytes(s.source_file)) + "</pre></details>\n";
  h += "<p class=\"meta\">Every number on this page is in results.json beside it.</p>\n";
  h += "</body></html>\n";

  files.json = CaseResultsJson(input);
  return files;
}

}  // namespace sideswipe::report
