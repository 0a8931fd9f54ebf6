// The case report in a real browser (docs/case.md "Browser check"): `sideswipe case` on the
// shipped light case, then tests/report/check_report_in_browser.py opens report.html in headless
// Chromium through the DevTools protocol and must find every image and the video loaded and no
// console error. Needs Debian's chromium and python3-websocket (scripts/setup); the script's exit
// code 2 says which is missing.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "tests/scratch_folder.h"

namespace {

namespace fs = std::filesystem;
const fs::path kSource = SIDESWIPE_SOURCE_DIR;

using sideswipe::testing::ReadText;

int Shell(const std::string& command) {
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(CaseReportBrowser, EveryImageAndTheVideoLoadWithoutConsoleErrors) {
  const fs::path dir = sideswipe::testing::FreshScratchFolder("case_report_browser");
  const std::string run = "'" + std::string(SIDESWIPE_BINARY) + "' case '" +
                          (kSource / "data/cases/light_civic_into_rav4.toml").string() +
                          "' --samples 40 --size 640x360 --out '" + (dir / "case").string() +
                          "' >'" + (dir / "case.log").string() + "' 2>&1";
  ASSERT_EQ(Shell(run), 0) << ReadText(dir / "case.log");
  const std::string check =
      "/usr/bin/python3 '" + (kSource / "tests/report/check_report_in_browser.py").string() +
      "' '" + (dir / "case/report.html").string() + "' '" + (dir / "screenshot.png").string() +
      "' >'" + (dir / "browser.log").string() + "' 2>&1";
  const int code = Shell(check);
  const std::string log = ReadText(dir / "browser.log");
  ASSERT_EQ(code, 0) << log;
  EXPECT_NE(log.find("video ok"), std::string::npos) << log;
  EXPECT_EQ(log.find("FAILED"), std::string::npos) << log;
  // Histogram, tornado, time histories and the still.
  int images = 0;
  for (std::size_t at = log.find("img   ok"); at != std::string::npos;
       at = log.find("img   ok", at + 1)) {
    ++images;
  }
  EXPECT_GE(images, 4) << log;
  EXPECT_GT(fs::file_size(dir / "screenshot.png"), 10000u) << "a page, not a blank";
  fs::remove_all(dir);
}

}  // namespace
