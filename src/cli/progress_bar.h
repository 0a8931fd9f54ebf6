// A one-line progress bar on stderr for long subcommands (reconstruct, reproduce): redrawn in place
// with a carriage return when stderr is a terminal, otherwise printed at every 10 % so that logs
// stay short.
#pragma once

#include <string>

namespace sideswipe::cli {

class ProgressBar {
 public:
  /// `label` leads the line, e.g. "reconstruct O4".
  explicit ProgressBar(std::string label);
  /// Shows `done` of `total`; cheap when nothing visible changes.
  void Update(int done, int total);
  /// Ends the line (once `done == total` was shown, or early).
  void Finish();

 private:
  std::string label_;
  bool terminal_ = false;
  int last_permille_ = -1;
  int last_decile_ = -1;
  bool open_line_ = false;
};

}  // namespace sideswipe::cli
