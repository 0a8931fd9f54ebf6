// Progress bar on stderr (see progress_bar.h).
#include "cli/progress_bar.h"

#include <unistd.h>

#include <cstdio>
#include <utility>

namespace sideswipe::cli {
namespace {

/// Characters of the bar [-].
constexpr int kBarWidth = 30;

}  // namespace

ProgressBar::ProgressBar(std::string label)
    : label_(std::move(label)), terminal_(isatty(STDERR_FILENO) != 0) {}

void ProgressBar::Update(int done, int total) {
  if (total <= 0) return;
  const int permille = static_cast<int>(1000LL * done / total);
  if (terminal_) {
    if (permille == last_permille_) return;
    last_permille_ = permille;
    const int filled = permille * kBarWidth / 1000;
    std::fprintf(stderr, "\r%s [%.*s%*s] %5.1f %% (%d/%d)", label_.c_str(), filled,
                 "##############################", kBarWidth - filled, "", permille / 10.0, done,
                 total);
    open_line_ = true;
  } else {
    const int decile = permille / 100;
    if (decile == last_decile_) return;
    last_decile_ = decile;
    std::fprintf(stderr, "%s: %d %% (%d/%d)\n", label_.c_str(), decile * 10, done, total);
  }
  std::fflush(stderr);
}

void ProgressBar::Finish() {
  if (open_line_) std::fprintf(stderr, "\n");
  open_line_ = false;
}

}  // namespace sideswipe::cli
