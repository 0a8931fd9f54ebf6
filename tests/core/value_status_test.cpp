// The status comments of a data file: first word of the comment after a value, sections as
// prefixes, '#' inside strings not a comment, and the report's three classes.
#include "core/value_status.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "tests/scratch_folder.h"

namespace {

namespace fs = std::filesystem;
using sideswipe::core::ReadValueStatuses;
using sideswipe::core::StatusClass;

TEST(ValueStatus, ReadsStatusAndNotePerKey) {
  const fs::path path = sideswipe::testing::ScratchPath("value_status").string() + ".toml";
  std::ofstream(path) << "# header comment\n"
                         "name = \"car #1\"   # spec: maker's sheet\n"
                         "mass_kg = 1250.0  # Estimate rule m\n"
                         "\n[impact]\n"
                         "angle_deg = 12.0\n";
  const auto values = ReadValueStatuses(path.string());
  fs::remove(path);
  ASSERT_EQ(values.size(), 3u);
  EXPECT_EQ(values[0].key, "name");
  EXPECT_EQ(values[0].value, "\"car #1\"");
  EXPECT_EQ(values[0].status, "spec");
  EXPECT_EQ(values[0].note, "maker's sheet");
  EXPECT_EQ(values[1].status, "estimate");
  EXPECT_EQ(values[1].note, "rule m");
  EXPECT_EQ(values[2].key, "impact.angle_deg");
  EXPECT_EQ(values[2].status, "");
}

TEST(ValueStatus, ThreeClasses) {
  EXPECT_EQ(StatusClass("paper"), "measured");
  EXPECT_EQ(StatusClass("spec"), "measured");
  EXPECT_EQ(StatusClass("measured"), "measured");
  EXPECT_EQ(StatusClass("estimate"), "estimate");
  EXPECT_EQ(StatusClass("assumed"), "assumed");
  EXPECT_EQ(StatusClass(""), "assumed");
}

}  // namespace
