// Verifies that a scene's id is a name and never a path (core/scene_id.h): ids that would leave the
// output folder ("../x", "/abs", "a/b", "..", "."), the empty id, a 101-character id and ids with a
// space or a newline are InputErrors naming the file, the key `id`, the value and the rule, from
// the file and from --set alike; ids of letters, digits, dots, dashes and underscores load.
#include "core/scene_id.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "core/quoted_string.h"
#include "core/scenario_loader.h"
#include "tests/core/expect_load_error.h"
#include "tests/scratch_folder.h"

namespace sideswipe::core {
namespace {

namespace fs = std::filesystem;

const fs::path kSource = SIDESWIPE_SOURCE_DIR;

/// Ids that must be refused.
const std::vector<std::string> kBadIds = {
    "../x", "/abs", "a/b", "..", ".", "", "a b", "a\nb", "a\\b", "x:y", std::string(101, 'a')};

class SceneIdTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = sideswipe::testing::FreshScratchFolder("scene_id");
    for (const char* folder : {"vehicles", "smac", "uncertainty"}) {
      fs::copy(kSource / "data" / folder, dir_ / folder, fs::copy_options::recursive);
    }
    fs::create_directories(dir_ / "tests");
  }
  void TearDown() override { fs::remove_all(dir_); }

  /// O3 with its id line replaced by `id = <id as an escaped TOML string>`.
  std::string SceneWithId(const std::string& id) const {
    std::ifstream in(kSource / "data/tests/O3.toml");
    const fs::path path = dir_ / "tests" / "scene.toml";
    std::ofstream out(path);
    std::string line;
    while (std::getline(in, line)) {
      out << (line.rfind("id = ", 0) == 0 ? "id = " + QuotedString(id) : line) << "\n";
    }
    return path.string();
  }
  fs::path dir_;
};

TEST(SceneId, NamesAreValidAndPathsAreNot) {
  for (const std::string& id : kBadIds) EXPECT_FALSE(IsValidSceneId(id)) << QuotedString(id);
  for (const char* id : {"O3", "case-1.v2", "my_case", "a.b.c", "..x", "x..", "-"}) {
    EXPECT_TRUE(IsValidSceneId(id)) << id;
  }
  EXPECT_TRUE(IsValidSceneId(std::string(kMaxIdLength, 'a')));
}

TEST_F(SceneIdTest, AnEscapingIdInTheFileIsAnInputErrorNamingTheKey) {
  for (const std::string& id : kBadIds) {
    SCOPED_TRACE(QuotedString(id));
    const std::string path = SceneWithId(id);
    sideswipe::testing::ExpectLoadError(
        path, {path + ": id: got " + QuotedString(id), "letters, digits", "not a path"});
  }
}

TEST_F(SceneIdTest, AnEscapingIdFromSetIsAnInputErrorNamingTheKey) {
  const std::string path = SceneWithId("O3");
  for (const char* id : {"../x", "/abs", "a/b", "..", "."}) {
    sideswipe::testing::ExpectLoadError(path, {"--set: id: got", "letters, digits"},
                                        {std::string("id=") + id});
  }
}

TEST_F(SceneIdTest, AValidIdWithDotsAndDashesLoads) {
  EXPECT_EQ(LoadScenario(SceneWithId("case-2026.12_v1")).id, "case-2026.12_v1");
  EXPECT_EQ(LoadScenario(SceneWithId(std::string(kMaxIdLength, 'x'))).id.size(), kMaxIdLength);
}

}  // namespace
}  // namespace sideswipe::core
