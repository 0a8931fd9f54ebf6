// Verifies the atomic folder swap (core/atomic_folder.h): a first commit renames the staging
// folder into place, a second swaps the whole folder (nothing of the old one survives), an
// uncommitted folder leaves the destination untouched, a killed process's staging folder is
// cleaned up, and a destination that is a file is refused.
#include "core/atomic_folder.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "core/errors.h"
#include "tests/scratch_folder.h"

namespace sideswipe::core {
namespace {

namespace fs = std::filesystem;

class AtomicFolderTest : public testing::ScratchFolderTest {
 protected:
  AtomicFolderTest() : ScratchFolderTest("atomic_folder") {}
  static void Write(const fs::path& p, const std::string& text) {
    fs::create_directories(p.parent_path());
    std::ofstream(p) << text;
  }
};

TEST_F(AtomicFolderTest, FirstCommitRenamesTheStagingFolderIntoPlace) {
  const fs::path out = dir_ / "results";
  {
    AtomicFolder folder(out);
    EXPECT_EQ(folder.staging().parent_path(), fs::absolute(dir_).lexically_normal());
    Write(folder.staging() / "O3" / "summary.json", "new");
    EXPECT_FALSE(fs::exists(out));  // nothing visible before the commit
    folder.Commit();
  }
  EXPECT_EQ(Read(out / "O3" / "summary.json"), "new");
  EXPECT_EQ(EntryCount(), 1u);  // no staging folder left
}

TEST_F(AtomicFolderTest, SecondCommitSwapsTheWholeFolder) {
  const fs::path out = dir_ / "results";
  Write(out / "old_only.csv", "old");
  Write(out / "REPORT.md", "old report");
  WriteFolderAtomically(out, [](const fs::path& staging) {
    Write(staging / "REPORT.md", "new report");
    Write(staging / "plots" / "a.png", "png");
  });
  EXPECT_EQ(Read(out / "REPORT.md"), "new report");
  EXPECT_EQ(Read(out / "plots" / "a.png"), "png");
  EXPECT_FALSE(fs::exists(out / "old_only.csv"));  // the new folder whole, not a merge
  EXPECT_EQ(EntryCount(), 1u);                     // the old folder removed after the swap
}

TEST_F(AtomicFolderTest, UncommittedFolderLeavesTheDestinationUnchanged) {
  const fs::path out = dir_ / "results";
  Write(out / "REPORT.md", "old report");
  EXPECT_THROW(WriteFolderAtomically(out,
                                     [](const fs::path& staging) {
                                       Write(staging / "REPORT.md", "half");
                                       throw std::runtime_error("writer failed");
                                     }),
               std::runtime_error);
  EXPECT_EQ(Read(out / "REPORT.md"), "old report");
  EXPECT_EQ(EntryCount(), 1u);
}

TEST_F(AtomicFolderTest, StagingOfAKilledProcessIsRemoved) {
  // A child that has exited and been reaped: its pid no longer runs.
  const pid_t child = fork();
  if (child == 0) _exit(0);
  ASSERT_GT(child, 0);
  waitpid(child, nullptr, 0);
  const fs::path stale = dir_ / (".results.tmp-" + std::to_string(child) + "-0");
  Write(stale / "REPORT.md", "half");
  const fs::path other = dir_ / ".other.tmp-" / "x";  // another destination's: kept
  Write(other, "x");
  AtomicFolder folder(dir_ / "results");
  EXPECT_FALSE(fs::exists(stale));
  EXPECT_TRUE(fs::exists(other));
}

TEST_F(AtomicFolderTest, DestinationThatIsAFileIsRefused) {
  Write(dir_ / "results", "a file");
  EXPECT_THROW(AtomicFolder folder(dir_ / "results"), InputError);
  EXPECT_EQ(Read(dir_ / "results"), "a file");
}

}  // namespace
}  // namespace sideswipe::core
