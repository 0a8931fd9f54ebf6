// JSON and Markdown output of a diagnosis: see diagnosis_files.h.
#include "report/diagnosis_files.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "core/atomic_file.h"
#include "core/gnuplot_plot.h"

namespace sideswipe::report {
using diagnose::Adequacy;
using diagnose::Candidate;
using diagnose::ChannelData;
using diagnose::ChannelGap;
using diagnose::ChannelNoise;
using diagnose::DiagnosisResult;
using diagnose::Discovered;
using diagnose::DiscoveredTerm;
using diagnose::FinalSceneToml;
using diagnose::kScalarBicThreshold;
using diagnose::kSeriesBicThreshold;
using diagnose::NamedValues;
using diagnose::ResidualWindow;
using diagnose::ScalarQuantity;
using diagnose::ScalarRow;
using diagnose::ScreenedTerm;

namespace {

std::string Num(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::string Str(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

std::string Params(const NamedValues& p) {
  std::string out = "{";
  for (std::size_t i = 0; i < p.size(); ++i) {
    out += (i ? ", " : "") + Str(p[i].first) + ": " + Num(p[i].second);
  }
  return out + "}";
}

std::string Fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

/// Display factor and unit of a channel (the CSV column's unit).
std::pair<double, std::string> DisplayUnit(core::MeasuredChannel c) {
  const std::string column = core::ChannelColumn(c);
  return {1.0 / core::ChannelToSi(c), column.substr(column.rfind('_') + 1)};
}

std::string AdequacyJson(const Adequacy& a) {
  std::ostringstream o;
  o << "{\"verdict\": " << Str(a.verdict) << ", \"chi2_per_sample\": " << Num(a.chi2_per_sample)
    << ", \"chi2_limit\": " << Num(a.chi2_limit)
    << ", \"chi2_null_mean\": " << Num(a.chi2_null_mean)
    << ", \"longest_run_s\": " << Num(a.longest_run_s)
    << ", \"run_limit_s\": " << Num(a.run_limit_s) << ", \"channels\": [";
  for (std::size_t i = 0; i < a.channels.size(); ++i) o << (i ? ", " : "") << Str(a.channels[i]);
  o << "], \"windows\": [";
  for (std::size_t i = 0; i < a.windows.size(); ++i) {
    const ResidualWindow& w = a.windows[i];
    o << (i ? ", " : "") << "{\"channel\": " << Str(core::ChannelColumn(w.channel))
      << ", \"t0_s\": " << Num(w.t0_s) << ", \"t1_s\": " << Num(w.t1_s)
      << ", \"peak_sigmas\": " << Num(w.peak_residual / w.sigma) << "}";
  }
  o << "], \"reason\": " << Str(a.reason) << "}";
  return o.str();
}

}  // namespace

std::string VerdictText(const Adequacy& a) {
  std::ostringstream o;
  if (a.explained) {
    o << "explained (" << a.reason << ")";
    return o.str();
  }
  o << "UNEXPLAINED: " << a.reason;
  if (!a.channels.empty()) {
    o << "; channels:";
    for (const std::string& c : a.channels) o << " " << c << ";";
  }
  if (!a.windows.empty()) {
    o << " windows:";
    std::size_t shown = 0;
    for (const ResidualWindow& w : a.windows) {
      if (shown++ == 6) {
        o << " ...";
        break;
      }
      o << " " << core::ChannelColumn(w.channel) << " " << Fmt("%.3f", w.t0_s) << "-"
        << Fmt("%.3f", w.t1_s) << " s (" << Fmt("%.1f", w.peak_residual / w.sigma) << " sigma)";
    }
  }
  return o.str();
}

std::string DiagnosisJson(const DiagnosisResult& r) {
  std::ostringstream o;
  o << "{\n  \"case\": " << Str(r.case_id) << ",\n  \"mode\": " << Str(r.mode)
    << ",\n  \"calibration\": " << Str(r.calibration) << ",\n  \"effect\": " << Str(r.effect)
    << ",\n  \"library_effects\": [";
  for (std::size_t i = 0; i < r.library_effects.size(); ++i) {
    const std::string why = i < r.library_stand_ins.size() ? r.library_stand_ins[i] : "";
    o << (i ? ", " : "") << "{\"name\": " << Str(r.library_effects[i])
      << ", \"stand_in\": " << (why.empty() ? "false" : "true");
    if (!why.empty()) o << ", \"why\": " << Str(why);
    o << "}";
  }
  o << "],\n  \"effects\": [";
  for (std::size_t i = 0; i < r.effects.size(); ++i) o << (i ? ", " : "") << Str(r.effects[i]);
  o << "],\n  \"parameters\": " << Params(r.parameters)
    << ",\n  \"k_scene_N_per_m\": " << Num(r.k_scene_N_per_m)
    << ",\n  \"k_base_N_per_m\": " << Num(r.k_base_N_per_m)
    << ",\n  \"gap_scene\": " << Num(r.gap_scene) << ",\n  \"gap_before\": " << Num(r.gap_before)
    << ",\n  \"gap_library\": " << Num(r.gap_library) << ",\n  \"gap_after\": " << Num(r.gap_after)
    << ",\n  \"model\": " << Str(r.model_kind)
    << ",\n  \"library_verdict\": " << Str(r.library_verdict)
    << ",\n  \"verdict\": " << Str(r.verdict)
    << ",\n  \"chi2_per_sample_library\": " << Num(r.chi2_per_sample_library)
    << ",\n  \"chi2_per_sample\": " << Num(r.chi2_per_sample)
    << ",\n  \"verdict_library_detail\": " << AdequacyJson(r.adequacy_library)
    << ",\n  \"verdict_detail\": " << AdequacyJson(r.adequacy) << ",\n  \"discovered\": [";
  for (std::size_t i = 0; i < r.discovered.size(); ++i) {
    const Discovered& d = r.discovered[i];
    o << (i ? "," : "") << "\n    {\"kind\": " << Str(d.kind) << ", \"acts_on\": " << Str(d.acts_on)
      << ", \"direction\": " << Str(d.direction) << ", \"terms\": [";
    for (std::size_t j = 0; j < d.terms.size(); ++j) {
      const DiscoveredTerm& t = d.terms[j];
      o << (j ? ", " : "") << "{\"name\": " << Str(t.name)
        << ", \"coefficient\": " << Num(t.coefficient) << ", \"unit\": " << Str(t.unit)
        << ", \"std_error\": " << Num(t.std_error) << "}";
    }
    o << "], \"gap_before\": " << Num(d.gap_before) << ", \"gap_after\": " << Num(d.gap_after)
      << ", \"peak\": " << Num(d.peak_force) << ", \"interpretation\": " << Str(d.interpretation)
      << "}";
  }
  o << (r.discovered.empty() ? "]" : "\n  ]");
  o << ",\n  \"discovery\": {\"tried\": " << (r.discovery.tried ? "true" : "false")
    << ", \"accepted\": " << (r.discovery.accepted ? "true" : "false")
    << ", \"reason\": " << Str(r.discovery.reason)
    << ", \"carry_over\": " << Str(r.discovery.carry_over)
    << ", \"delta_bic\": " << Num(r.discovery.delta_bic)
    << ", \"heldout_library\": " << Num(r.discovery.heldout_current)
    << ", \"heldout\": " << Num(r.discovery.heldout)
    << ", \"model_runs\": " << r.discovery.model_runs << ", \"dropped\": [";
  for (std::size_t i = 0; i < r.discovery.dropped.size(); ++i) {
    o << (i ? ", " : "") << Str(r.discovery.dropped[i]);
  }
  o << "], \"screened\": [";
  for (std::size_t i = 0; i < r.discovery.screened.size(); ++i) {
    const ScreenedTerm& t = r.discovery.screened[i];
    o << (i ? ", " : "") << "{\"place\": " << Str(t.place) << ", \"feature\": " << Str(t.feature)
      << ", \"delta_chi2\": " << Num(t.delta_chi2) << "}";
  }
  o << "]}";
  o << ",\n  \"warnings\": [";
  for (std::size_t i = 0; i < r.warnings.size(); ++i) o << (i ? ", " : "") << Str(r.warnings[i]);
  o << "]";
  o << ",\n  \"effective_samples\": " << Num(r.effective_samples) << ",\n  \"candidates\": [";
  for (std::size_t i = 0; i < r.candidates.size(); ++i) {
    const Candidate& c = r.candidates[i];
    o << (i ? "," : "") << "\n    {\"round\": " << c.round << ", \"effect\": " << Str(c.effect)
      << ", \"parameters\": " << Params(c.parameters) << ", \"gap_after\": " << Num(c.gap_after)
      << ", \"chi2\": " << Num(c.chi2) << ", \"delta_aic\": " << Num(c.delta_aic)
      << ", \"delta_bic\": " << Num(c.delta_bic)
      << ", \"heldout_current\": " << Num(c.heldout_current) << ", \"heldout\": " << Num(c.heldout)
      << ", \"justified\": " << (c.justified ? "true" : "false")
      << ", \"verdict\": " << Str(c.verdict) << "}";
  }
  o << "\n  ]";
  if (!r.scalars.empty()) {
    o << ",\n  \"scalars\": [";
    for (std::size_t i = 0; i < r.scalars.size(); ++i) {
      const ScalarRow& s = r.scalars[i];
      const double u = s.quantity.uncertainty;
      o << (i ? "," : "") << "\n    {\"name\": " << Str(s.quantity.name)
        << ", \"measured\": " << Num(s.quantity.measured) << ", \"uncertainty\": " << Num(u)
        << ", \"before\": " << Num(s.before) << ", \"after\": " << Num(s.after)
        << ", \"gap_before\": " << Num(std::abs(s.before - s.quantity.measured) / u)
        << ", \"gap_after\": " << Num(std::abs(s.after - s.quantity.measured) / u) << "}";
    }
    o << "\n  ]";
  }
  if (!r.gaps_before.empty()) {
    o << ",\n  \"channels\": [";
    for (std::size_t i = 0; i < r.gaps_before.size(); ++i) {
      const ChannelGap& b = r.gaps_before[i];
      const ChannelGap& a = r.gaps_after[i];
      o << (i ? "," : "") << "\n    {\"channel\": " << Str(core::ChannelColumn(b.channel))
        << ", \"nrmse_before\": " << Num(b.nrmse) << ", \"nrmse_after\": " << Num(a.nrmse)
        << ", \"peak_error_before\": " << Num(b.peak_error)
        << ", \"peak_error_after\": " << Num(a.peak_error) << "}";
    }
    o << "\n  ]";
  }
  o << ",\n  \"model_runs\": " << r.model_runs << ",\n  \"seconds\": " << Num(r.seconds) << "\n}\n";
  return o.str();
}

std::string CandidateTable(const DiagnosisResult& r) {
  std::ostringstream o;
  o << "| round | candidate | fitted parameters | gap after | dAIC | dBIC | held-out (current -> "
       "with it) | verdict |\n|---|---|---|---|---|---|---|---|\n";
  for (const Candidate& c : r.candidates) {
    std::string p;
    for (const auto& [name, value] : c.parameters) {
      p += (p.empty() ? "" : ", ") + name + " = " + Fmt("%.4g", value);
    }
    o << "| " << c.round << " | " << c.effect << " | " << p << " | " << Fmt("%.4f", c.gap_after)
      << " | " << Fmt("%.1f", c.delta_aic) << " | " << Fmt("%.1f", c.delta_bic) << " | "
      << Fmt("%.1f", c.heldout_current) << " -> " << Fmt("%.1f", c.heldout) << " | " << c.verdict
      << " |\n";
  }
  return o.str();
}

std::string WriteDiagnosis(const DiagnosisResult& r, const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  core::WriteFileAtomically(dir / "diagnosis.json", DiagnosisJson(r));
  if (!r.final_model.source_file.empty()) {
    core::WriteFileAtomically(dir / "final_scene.toml", FinalSceneToml(r));
  }
  std::string problems;
  std::ostringstream md;
  md << "# Diagnosis of " << r.case_id << "\n\n"
     << "Named effect: **" << r.effect << "**";
  if (!r.library_stand_ins.empty() && !r.library_stand_ins.front().empty() &&
      !r.library_effects.empty() && r.library_effects.front() == r.effect) {
    md << " (" << r.library_stand_ins.front() << ")";
  }
  if (r.effects.size() > 1) {
    md << " (effects added in order:";
    for (const std::string& e : r.effects) md << " " << e;
    md << ")";
  }
  md << ". Gap " << Fmt("%.4f", r.gap_before) << " (calibrated base) -> "
     << Fmt("%.4f", r.gap_after)
     << " (final model); the scene as given: " << Fmt("%.4f", r.gap_scene) << ".\n\n"
     << "- Data: " << r.mode << "; effective independent samples "
     << Fmt("%.0f", r.effective_samples) << ".\n- Base calibration: " << r.calibration
     << ": k = " << Fmt("%.0f", r.k_base_N_per_m)
     << " N/m (scene: " << Fmt("%.0f", r.k_scene_N_per_m) << " N/m).\n- Final parameters:";
  for (const auto& [name, value] : r.parameters) md << " " << name << " = " << Fmt("%.4g", value);
  md << ".\n- " << r.model_runs << " model runs, " << Fmt("%.1f", r.seconds) << " s; model "
     << r.model_kind << ".\n\n";
  md << "## Verdict\n\n"
     << "- After the library effects: **"
     << (r.adequacy_library.explained ? "explained" : "UNEXPLAINED")
     << "**: " << VerdictText(r.adequacy_library) << ".\n"
     << "- Final model: **" << (r.adequacy.explained ? "explained" : "UNEXPLAINED")
     << "**: " << VerdictText(r.adequacy) << ".\n"
     << "- Gap: " << Fmt("%.4f", r.gap_before) << " (calibrated base) -> "
     << Fmt("%.4f", r.gap_library) << " (library) -> " << Fmt("%.4f", r.gap_after) << " (final).\n";
  for (const std::string& w : r.warnings) md << "- Warning: " << w << ".\n";
  md << "\nThe verdict compares chi2 per effective independent sample with its spread under "
        "noise alone, and the longest run above 3 sigma with the longest noise alone gives; both "
        "limits come from a Monte Carlo of noise through this case's filter, with the noise and "
        "offset re-estimated from a pre-contact record as long as the data's "
        "(docs/diagnosis.md).\n\n";
  if (r.discovery.tried) {
    md << "## Discovery\n\n"
       << (r.discovery.accepted ? "Accepted" : "Nothing accepted") << ": " << r.discovery.reason
       << ". Carry-over: " << r.discovery.carry_over << ".";
    if (!r.discovery.dropped.empty()) {
      md << " Dropped by the carry-over:";
      for (const std::string& d : r.discovery.dropped) md << " " << d << ";";
    }
    md << "\n\n";
    if (!r.discovered.empty()) {
      md << "| acts on | direction | terms (coefficient +- std. error) | gap before -> after | "
            "interpretation |\n|---|---|---|---|---|\n";
      for (const Discovered& d : r.discovered) {
        std::string terms;
        for (const DiscoveredTerm& t : d.terms) {
          terms += (terms.empty() ? "" : "; ") + t.name + ": " + Fmt("%.4g", t.coefficient) +
                   " +- " + Fmt("%.2g", t.std_error) + " " + t.unit;
        }
        md << "| " << d.acts_on << " | " << d.direction << " | " << terms << " | "
           << Fmt("%.4f", d.gap_before) << " -> " << Fmt("%.4f", d.gap_after) << " | "
           << d.interpretation << " |\n";
      }
      md << "\nThe final model is DIR/final_scene.toml (`sideswipe simulate` runs it).\n\n";
    }
    md << "Best single candidate terms of the screening (linearised chi2 drop, k refitted):\n\n"
          "| place | feature | chi2 drop |\n|---|---|---|\n";
    for (const ScreenedTerm& t : r.discovery.screened) {
      md << "| " << t.place << " | " << t.feature << " | " << Fmt("%.1f", t.delta_chi2) << " |\n";
    }
    md << "\n";
  }
  md << "Evidence: a candidate is fitted together with k (NLopt BOBYQA, bounded); it is justified "
        "when dBIC < -"
     << (r.mode == "scalars" ? Fmt("%.0f", kScalarBicThreshold) : Fmt("%.0f", kSeriesBicThreshold))
     << " against the current model, its held-out score improves ("
     << (r.mode == "scalars" ? "leave one quantity out" : "fit on even 0.1 s blocks, score on odd")
     << "), and it shrinks the gap by at least 5 %.\n\n";
  if (r.mode == "time series") {
    md << "## Disagreement per channel\n\n| channel | noise sigma | offset | NRMSE base | NRMSE "
          "final | peak error base | peak time data / base [s] |\n|---|---|---|---|---|---|---|\n";
    for (std::size_t i = 0; i < r.gaps_before.size(); ++i) {
      const ChannelGap& b = r.gaps_before[i];
      const ChannelGap& a = r.gaps_after[i];
      const auto [f, unit] = DisplayUnit(b.channel);
      const ChannelNoise& n = r.data.noise[static_cast<int>(b.channel)];
      md << "| " << core::ChannelColumn(b.channel) << " | " << Fmt("%.3g", n.sigma * f) << " "
         << unit << (n.from_pre_contact ? "" : " (assumed)") << " | " << Fmt("%.3g", n.offset * f)
         << " | " << Fmt("%.4f", b.nrmse) << " | " << Fmt("%.4f", a.nrmse) << " | "
         << Fmt("%.3g", b.peak_error * f) << " " << unit << " | " << Fmt("%.3f", b.peak_time_data_s)
         << " / " << Fmt("%.3f", b.peak_time_model_s) << " |\n";
    }
    md << "\n## Windows where the residual stands above the noise (|model - data| > 3 sigma)\n\n"
       << "| channel | base model | final model |\n|---|---|---|\n";
    for (const ChannelGap& g : r.gaps_before) {
      auto list = [&](const std::vector<ResidualWindow>& ws) {
        std::string s;
        const auto [f, unit] = DisplayUnit(g.channel);
        for (const ResidualWindow& w : ws) {
          if (w.channel != g.channel) continue;
          s += (s.empty() ? "" : "; ") + Fmt("%.3f", w.t0_s) + "-" + Fmt("%.3f", w.t1_s) +
               " s (peak " + Fmt("%.3g", w.peak_residual * f) + " " + unit + ")";
        }
        return s.empty() ? std::string("none") : s;
      };
      md << "| " << core::ChannelColumn(g.channel) << " | " << list(r.windows_before) << " | "
         << list(r.windows_after) << " |\n";
    }
    md << "\n## Overlays\n\n";
    for (const ChannelData& ch : r.data.channels) {
      const std::string col = core::ChannelColumn(ch.channel);
      const auto [f, unit] = DisplayUnit(ch.channel);
      std::ostringstream dat;
      dat << "# t_s data base final\n";
      for (std::size_t i = 0; i < ch.t_s.size(); ++i) {
        const double t = ch.t_s[i];
        dat << t << " " << ch.value[i] * f << " " << r.base_grid.At(ch.channel, t) * f << " "
            << r.final_grid.At(ch.channel, t) * f << "\n";
      }
      core::GnuplotPlot plot;
      plot.dir = dir;
      plot.name = "overlay_" + col;
      plot.data_files = {{"overlay_" + col + ".dat", dat.str()}};
      plot.script = "set title " + core::GnuplotQuote(r.case_id + ": " + col) +
                    "\nset xlabel 't [s]'\nset ylabel " + core::GnuplotQuote(unit) +
                    "\nset grid\nplot 'overlay_" + col +
                    ".dat' u 1:2 w l lc rgb '#999999' t 'data (offset removed)', '' u 1:3 w l lw "
                    "2 lc rgb '#1f77b4' t 'base model', '' u 1:4 w l lw 2 dt 2 lc rgb '#d62728' "
                    "t " +
                    core::GnuplotQuote("final: " + r.effect) + "\n";
      if (auto err = core::RenderGnuplot(plot)) problems += *err + "\n";
      md << "![" << col << "](overlay_" << col << ".png)\n";
    }
  } else {
    md << "## Measured scalars\n\n| quantity | measured | uncertainty | base model | gap base | "
          "final model | gap final |\n|---|---|---|---|---|---|---|\n";
    for (const ScalarRow& s : r.scalars) {
      const ScalarQuantity& q = s.quantity;
      md << "| " << q.name << " [" << q.unit << "] | " << Fmt("%.4g", q.measured * q.to_unit)
         << " | " << Fmt("%.3g", q.uncertainty * q.to_unit) << " | "
         << Fmt("%.4g", s.before * q.to_unit) << " | "
         << Fmt("%.2f", std::abs(s.before - q.measured) / q.uncertainty) << " | "
         << Fmt("%.4g", s.after * q.to_unit) << " | "
         << Fmt("%.2f", std::abs(s.after - q.measured) / q.uncertainty) << " |\n";
    }
  }
  md << "\n## Candidates\n\n" << CandidateTable(r);
  if (!problems.empty()) md << "\nPlot problems: " << problems << "\n";
  core::WriteFileAtomically(dir / "REPORT.md", md.str());
  return problems;
}

}  // namespace sideswipe::report
