// `sideswipe case CASE.toml [--out DIR] [--samples N] [--seed S] [--threads T] [--size WxH]
// [--fps F] [--no-animation] [--set k=v]`: one real case from its evidence to DIR/report.html (one
// self-contained page) and DIR/results.json (docs/case.md). Computes the case study
// (studies/case_study.h), renders the median case through the renderer (render/frame_drawer.h, as
// `sideswipe render`), formats (report/case_report.h); DIR is written whole or not at all: the
// files go to a sibling folder first, which then replaces DIR.
//
// `sideswipe case new --bullet FILE --target FILE --out CASE.toml [--id ID] [--data DIR]`: a
// commented case-file template for two vehicle files.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace sideswipe::cli {

struct CaseCommandOptions {
  std::string case_file;
  std::vector<std::string> sets;  ///< "section.key=value" overrides.
  std::string out_dir;            ///< Default: out/<id>/case.
  bool force = false;  ///< --force: replace what sideswipe did not write (docs/outputs.md).
  int samples = 400;
  std::uint64_t seed = 1;
  int threads = 2;
  std::string size = "1280x720";  ///< Animation frame size.
  double fps = 30.0;              ///< Animation frame rate [1/s].
  bool no_animation = false;
};

struct CaseNewOptions {
  std::string bullet, target;  ///< Vehicle files.
  std::string out;             ///< Case file to write.
  bool force = false;          ///< --force: replace what sideswipe did not write (docs/outputs.md).
  std::string id = "case";
  std::string data_dir = "data";  ///< Holds uncertainty/defaults.toml and smac/.
};

/// The template's text (paths relative to the folder of `options.out`).
std::string CaseTemplateText(const CaseNewOptions& options);

int RunCase(const CaseCommandOptions& options);
int RunCaseNew(const CaseNewOptions& options);

}  // namespace sideswipe::cli
