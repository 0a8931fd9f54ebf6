// The case report of `sideswipe case` (docs/case.md): formats a studies::CaseStudy as one
// self-contained HTML page (plots as base64 PNG data: URIs from gnuplot's pngcairo, the animation
// as an H.264 MP4 data: URI with its poster) and results.json (every number the page shows).
// Runs no model: the CLI computes the study (studies/case_study.h) and renders the animation.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "studies/case_study.h"

namespace sideswipe::report {

/// One embedded still of the animation.
struct CaseStill {
  std::string png;      ///< PNG bytes.
  std::string caption;  ///< e.g. "t = 0.71 s, peak contact force".
};

/// What the CLI's render step made of the median case's animation.
struct CaseAnimation {
  bool rendered = false;
  std::string error;  ///< Why not (the GL module missing, ffmpeg failed); "" when rendered.
  std::string mp4;    ///< H.264 MP4 bytes.
  std::string poster_png;
  std::vector<CaseStill> stills;
  int frames = 0;
  double fps = 0.0;
  int width_px = 0, height_px = 0;
  double poster_t_s = 0.0;  ///< [s]
};

/// Everything the report reads.
struct CaseReportInput {
  const studies::CaseStudy* study = nullptr;  ///< Never null.
  std::string version;                        ///< "0.1.0+<commit>".
  std::string command;                        ///< The command line that repeats the run.
  std::string case_file;                      ///< Path of the case file.
  CaseAnimation animation;
};

/// The two files of the report.
struct CaseReportFiles {
  std::string html;                   ///< report.html
  std::string json;                   ///< results.json
  std::vector<std::string> warnings;  ///< Plots that failed (also shown in the page).
};

/// Formats the report; gnuplot writes its plots (and their scripts and data) into `plot_dir`,
/// which the caller keeps beside the report or discards.
CaseReportFiles BuildCaseReport(const CaseReportInput& input,
                                const std::filesystem::path& plot_dir);

/// `text` with &, <, >, " escaped for HTML.
std::string HtmlEscape(const std::string& text);

/// results.json: the case, the version, the reconstruction's percentiles and samples, the
/// evidence checks, the median case, the sensitivity, the models' answers, the animation and the
/// resolved inputs (report/case_results_json.cpp).
std::string CaseResultsJson(const CaseReportInput& input);

}  // namespace sideswipe::report
