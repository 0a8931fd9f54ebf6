// Verifies the output rule of docs/architecture.md "Layout": the compute rooms (src/studies/,
// src/diagnose/) return values and write no file, and src/report/ formats them. No file there
// includes the file writers (core/atomic_file.h, core/gnuplot_plot.h, core/trajectory_io.h,
// core/crush_profile_io.h), a report/ header, or writes with std::ofstream.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace sideswipe::report {
namespace {

std::string Slurp(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(ComputeRooms, WriteNothingAndIncludeNoReportHeader) {
  const std::vector<std::string> forbidden = {
      "\"core/atomic_file.h\"",
      "\"core/gnuplot_plot.h\"",
      "\"core/trajectory_io.h\"",
      "\"core/crush_profile_io.h\"",
      "\"report/",
      "std::ofstream",
  };
  int files = 0;
  for (const char* room : {"src/studies", "src/diagnose"}) {
    const std::filesystem::path dir = std::filesystem::path(SIDESWIPE_SOURCE_DIR) / room;
    ASSERT_TRUE(std::filesystem::is_directory(dir)) << dir;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
      if (!entry.is_regular_file()) continue;
      const std::string text = Slurp(entry.path());
      ++files;
      for (const std::string& f : forbidden) {
        EXPECT_EQ(text.find(f), std::string::npos) << entry.path().string() << " contains " << f;
      }
    }
  }
  EXPECT_GT(files, 20);  // the rooms were found and read
}

}  // namespace
}  // namespace sideswipe::report
