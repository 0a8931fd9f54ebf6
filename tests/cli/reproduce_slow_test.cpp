// End-to-end check of `sideswipe reproduce`, the main job (about 3 minutes on 2 cores, hence slow):
// on the shipped data it exits 0 and writes REPORT.md and summary_table.csv with one row per staged
// test of the paper, each test's summary, and no benchmark table without --benchmarks.
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>
#include <string>

#include "tests/cli/cli_test_fixture.h"
#include "tests/shipped_scenes.h"

namespace {

namespace fs = std::filesystem;
using sideswipe::testing::kSourceDir;
using sideswipe::testing::kStagedTests;

class ReproduceCommandTest : public sideswipe::testing::CliTest {};

TEST_F(ReproduceCommandTest, WritesTheReportAndOneSummaryRowPerStagedTest) {
  const fs::path out = dir_ / "results";
  ASSERT_EQ(
      Run("reproduce --data '" + (kSourceDir / "data").string() + "' --out '" + out.string() + "'"),
      0)
      << err_;
  const std::string report = Read(out / "REPORT.md");
  EXPECT_EQ(report.rfind("# ", 0), 0u) << "a Markdown title first";
  std::istringstream table(Read(out / "summary_table.csv"));
  std::string line;
  int rows = -1;  // the header
  while (std::getline(table, line)) rows += line.empty() ? 0 : 1;
  EXPECT_EQ(rows, static_cast<int>(kStagedTests.size()));
  for (const std::string& id : kStagedTests) {
    EXPECT_NE(report.find("| " + id + " |"), std::string::npos) << id << " in the report";
    EXPECT_TRUE(fs::exists(out / id / "summary.json")) << id;
  }
  EXPECT_FALSE(fs::exists(out / "benchmarks.csv"));
}

}  // namespace
