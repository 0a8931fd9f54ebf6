// Verifies the output folder rule (core/output_folder.h, docs/outputs.md): a first commit renames
// the staging folder into place with its marker; a second replaces the tool's own folder whole;
// a folder holding a file the tool did not write is refused before any work, and kept whole; with
// --force it is replaced; other commands' marked sub-folders (at any depth, also inside a folder
// holding only such outputs) and the kept paths are carried over; a folder of an earlier version is
// the tool's once; an uncommitted folder changes nothing and leaves no folder it created; a killed
// process's staging folder and lock are cleaned up; a second claim of a held folder is refused; a
// destination name of 255 bytes works.
#include "core/output_folder.h"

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

class OutputFolderTest : public testing::ScratchFolderTest {
 protected:
  OutputFolderTest() : ScratchFolderTest("output_folder") {}
  static void Write(const fs::path& p, const std::string& text) {
    fs::create_directories(p.parent_path());
    std::ofstream(p) << text;
  }
  static OutputRequest Request(bool force = false) {
    OutputRequest r;
    r.command = "simulate";
    r.version = "test";
    r.force = force;
    return r;
  }
  /// Writes `files` (name, text) as the whole new folder `out`.
  static void WriteAll(const fs::path& out, std::vector<std::pair<std::string, std::string>> files,
                       bool force = false) {
    WriteOutputFolder(out, Request(force), [&](const fs::path& staging) {
      for (const auto& [name, text] : files) Write(staging / name, text);
    });
  }
  /// An exited and reaped child's process id: a pid that no longer runs.
  static pid_t DeadPid() {
    const pid_t child = fork();
    if (child == 0) _exit(0);
    waitpid(child, nullptr, 0);
    return child;
  }
};

TEST_F(OutputFolderTest, FirstCommitRenamesTheStagingFolderIntoPlaceWithItsMarker) {
  const fs::path out = dir_ / "results";
  {
    OutputFolder folder(out, Request());
    EXPECT_EQ(folder.staging().parent_path(), fs::absolute(dir_).lexically_normal());
    Write(folder.staging() / "O3" / "summary.json", "new");
    EXPECT_FALSE(fs::exists(out));  // nothing visible before the commit
    folder.Commit();
  }
  EXPECT_EQ(Read(out / "O3" / "summary.json"), "new");
  const std::string marker = Read(out / kOutputMarker);
  EXPECT_NE(marker.find("command simulate\n"), std::string::npos);
  EXPECT_NE(marker.find("dir O3\n"), std::string::npos);
  EXPECT_NE(marker.find("file O3/summary.json\n"), std::string::npos);
  EXPECT_EQ(EntryCount(), 1u);  // no staging folder or lock left
}

TEST_F(OutputFolderTest, SecondCommitReplacesTheToolsOwnFolderWhole) {
  const fs::path out = dir_ / "results";
  WriteAll(out, {{"old_only.csv", "old"}, {"REPORT.md", "old report"}});
  WriteAll(out, {{"REPORT.md", "new report"}, {"plots/a.png", "png"}});
  EXPECT_EQ(Read(out / "REPORT.md"), "new report");
  EXPECT_EQ(Read(out / "plots" / "a.png"), "png");
  EXPECT_FALSE(fs::exists(out / "old_only.csv"));  // the new folder whole, not a merge
  EXPECT_EQ(EntryCount(), 1u);
}

TEST_F(OutputFolderTest, FolderWithAUsersFileIsRefusedBeforeAnyWorkAndKeptWhole) {
  const fs::path out = dir_ / "case";
  WriteAll(out, {{"report.html", "old"}, {"plots/a.png", "png"}});
  Write(out / "plots" / "my_notes.txt", "the user's");
  try {
    OutputFolder folder(out, Request());
    FAIL() << "a folder with a foreign file was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("plots/my_notes.txt"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("--force"), std::string::npos) << e.what();
  }
  EXPECT_EQ(Read(out / "plots" / "my_notes.txt"), "the user's");
  EXPECT_EQ(Read(out / "report.html"), "old");
  EXPECT_EQ(EntryCount(), 1u);  // no staging folder, no lock
}

TEST_F(OutputFolderTest, UnmarkedFolderOfAnotherProgramIsRefusedAndForceReplacesIt) {
  const fs::path out = dir_ / "notes";
  Write(out / "notes.txt", "mine");
  EXPECT_THROW(WriteAll(out, {{"summary.json", "{}"}}), InputError);
  EXPECT_EQ(Read(out / "notes.txt"), "mine");
  WriteAll(out, {{"summary.json", "{}"}}, /*force=*/true);
  EXPECT_FALSE(fs::exists(out / "notes.txt"));
  EXPECT_EQ(Read(out / "summary.json"), "{}");
}

TEST_F(OutputFolderTest, AnotherCommandsMarkedSubFolderIsCarriedOver) {
  const fs::path out = dir_ / "O3";
  WriteAll(out / "case", {{"report.html", "case report"}});  // written first, into out/O3/case
  WriteAll(out, {{"summary.json", "first"}});
  WriteAll(out, {{"summary.json", "second"}});
  EXPECT_EQ(Read(out / "summary.json"), "second");
  EXPECT_EQ(Read(out / "case" / "report.html"), "case report");
}

TEST_F(OutputFolderTest, FolderOfOtherOutputsAtAnyDepthIsCarriedOver) {
  // scripts/run: reproduce writes results/, then case writes results/cases/<name>/ (making
  // results/cases/, which no marker lists); the next reproduce keeps both cases.
  const fs::path out = dir_ / "results";
  WriteAll(out, {{"REPORT.md", "first"}, {"O3/summary.json", "first"}});
  WriteAll(out / "cases" / "light", {{"report.html", "light case"}});
  WriteAll(out / "O3" / "case", {{"report.html", "O3 case"}});
  for (const char* run : {"second", "third"}) {
    WriteAll(out, {{"REPORT.md", run}, {"O3/summary.json", run}});
    EXPECT_EQ(Read(out / "REPORT.md"), run);
    EXPECT_EQ(Read(out / "cases" / "light" / "report.html"), "light case") << run;
    EXPECT_EQ(Read(out / "O3" / "case" / "report.html"), "O3 case") << run;
  }
  // An empty folder nobody listed may be a user's: not the tool's.
  fs::create_directories(out / "empty");
  EXPECT_EQ(FirstForeignEntry(out), fs::path("empty"));
}

TEST_F(OutputFolderTest, KeptPathPassesTheCheckAndIsCopiedIntoTheNewFolder) {
  const fs::path out = dir_ / "results";
  WriteAll(out, {{"REPORT.md", "old"}});
  Write(out / "bench" / "bench_x.json", "{}");  // written by the run script, not by the tool
  OutputFolder folder(out, Request(), {"bench"});
  Write(folder.staging() / "REPORT.md", "new");
  folder.Commit();
  EXPECT_EQ(Read(out / "bench" / "bench_x.json"), "{}");
  EXPECT_EQ(Read(out / "REPORT.md"), "new");
  EXPECT_EQ(Read(out / kOutputMarker).find("bench"), std::string::npos);
}

TEST_F(OutputFolderTest, EarlierVersionsFolderIsTheToolsOnceThenMarked) {
  const fs::path out = dir_ / "O3";
  Write(out / "summary.json", R"({"provenance": {"version": "0.1.0"}})");
  Write(out / "timeseries.csv", "t_s\n");
  EXPECT_TRUE(FirstForeignEntry(out).empty());
  WriteAll(out, {{"summary.json", "{}"}});
  EXPECT_TRUE(fs::exists(out / kOutputMarker));
  EXPECT_FALSE(fs::exists(out / "timeseries.csv"));
  // A JSON file of that name without the tool's version is not a sign.
  const fs::path other = dir_ / "other";
  Write(other / "summary.json", R"({"title": "my summary"})");
  EXPECT_EQ(FirstForeignEntry(other), fs::path("summary.json"));
}

TEST_F(OutputFolderTest, UncommittedFolderChangesNothingAndLeavesNoCreatedFolder) {
  const fs::path out = dir_ / "a" / "b" / "results";
  EXPECT_THROW(WriteOutputFolder(out, Request(),
                                 [](const fs::path& staging) {
                                   Write(staging / "REPORT.md", "half");
                                   throw std::runtime_error("writer failed");
                                 }),
               std::runtime_error);
  EXPECT_EQ(EntryCount(), 0u);  // neither a/ nor a/b/ is left behind
}

TEST_F(OutputFolderTest, WhatAKilledRunLeftIsRemovedByTheNextRun) {
  const pid_t dead = DeadPid();
  const fs::path stale =
      dir_ / (".sideswipe-0123456789abcdef-" + std::to_string(dead) + "-0.stage");
  Write(stale / "REPORT.md", "half");
  const fs::path lock = dir_ / ".sideswipe-0123456789abcdef.lock";
  Write(lock, std::to_string(dead));  // nobody holds it
  Write(dir_ / ".sideswipe-notes.txt", "the user's, though named like ours");
  WriteAll(dir_ / "results", {{"REPORT.md", "new"}});
  EXPECT_FALSE(fs::exists(stale));
  EXPECT_FALSE(fs::exists(lock));
  EXPECT_TRUE(fs::exists(dir_ / ".sideswipe-notes.txt"));
}

TEST_F(OutputFolderTest, SecondClaimOfAHeldFolderIsRefusedNamingTheHolder) {
  const fs::path out = dir_ / "results";
  OutputFolder first(out, Request());
  const pid_t child = fork();
  if (child == 0) {  // another process: flock locks are per open file, so it must be one
    try {
      OutputFolder second(out, Request());
    } catch (const InputError& e) {
      _exit(std::string(e.what()).find("in use") != std::string::npos ? 7 : 8);
    }
    _exit(9);
  }
  int status = 0;
  waitpid(child, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 7);
}

TEST_F(OutputFolderTest, DestinationNameOfTheFileSystemsLimitWorks) {
  const fs::path out = dir_ / std::string(255, 'n');
  WriteAll(out, {{"summary.json", "{}"}});
  EXPECT_EQ(Read(out / "summary.json"), "{}");
  WriteAll(out, {{"summary.json", "[]"}});
  EXPECT_EQ(Read(out / "summary.json"), "[]");
}

TEST_F(OutputFolderTest, PlacesThatAreNeverAFoldersAreRefused) {
  Write(dir_ / "file.txt", "a file");
  EXPECT_THROW(OutputFolder(dir_ / "file.txt", Request()), InputError);
  EXPECT_THROW(OutputFolder("/", Request()), InputError);
  EXPECT_THROW(OutputFolder(".", Request()), InputError);
  EXPECT_THROW(OutputFolder(fs::current_path().parent_path(), Request()), InputError);
  OutputRequest with_input = Request(/*force=*/true);
  Write(dir_ / "data" / "tests" / "O3.toml", "id = \"O3\"");
  with_input.inputs = {dir_ / "data" / "tests" / "O3.toml"};
  EXPECT_THROW(OutputFolder(dir_ / "data", with_input), InputError);
  EXPECT_THROW(OutputFolder(dir_ / "data" / "tests" / "", with_input), InputError);
  EXPECT_EQ(Read(dir_ / "file.txt"), "a file");
}

}  // namespace
}  // namespace sideswipe::core
