// Probes of the output rule through the real executable (docs/outputs.md): a folder holding a
// user's file survives every writing command, refused with exit 2 before any work and naming the
// file; `--out .`, `/`, the home folder, an input file and a folder holding one are refused; the
// single-file writers never replace an existing file without --force, never an input even with
// it, and never a device; a held folder is refused as in use; a trailing slash names the same
// folder; a 255-byte name works; write failures say why and leave no folder behind; an unknown
// command is named; a speed prior from 0 km/h is accepted.
#include <gtest/gtest.h>
#include <sys/mount.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "core/output_folder.h"
#include "tests/cli/cli_test_fixture.h"
#include "tests/cli/edited_case.h"

namespace {

namespace fs = std::filesystem;
using sideswipe::testing::kSourceDir;

class OutputProtectionTest : public sideswipe::testing::CliTest {
 protected:
  static std::string Data(const std::string& rel) {
    return "'" + (kSourceDir / rel).string() + "'";
  }
  static std::string Scene() { return Data("data/tests/O3.toml"); }
  static std::string Case() { return Data("data/cases/light_civic_into_rav4.toml"); }
  static void Write(const fs::path& p, const std::string& text) {
    fs::create_directories(p.parent_path());
    std::ofstream(p) << text;
  }
  /// Every folder-writing command, with `out` as its --out (small sizes: each would run quickly
  /// if it were not refused).
  static std::vector<std::string> FolderCommands(const std::string& out) {
    const std::string o = " --out '" + out + "'";
    return {
        "simulate " + Scene() + o,
        "compare " + Scene() + " --models spring,impulse" + o,
        "sweep " + Scene() + " --angles 14:15:1" + o,
        "sensitivity " + Scene() + o,
        "reconstruct " + Scene() + " --samples 8" + o,
        "render " + Scene() + " --size 64x36 --fps 5 --end-s 0.2 --out '" + out + "/'",
        "case " + Case() + " --samples 8 --no-animation" + o,
        "diagnose " + Scene() + " --max-rounds 1 --no-discovery" + o,
        "diagnose --series " + Scene() + " " + Data("data/tests/O4.toml") + " --measured - -" + o,
        "reproduce --quick --data " + Data("data") + o,
    };
  }
};

TEST_F(OutputProtectionTest, UsersFolderSurvivesEveryWritingCommand) {
  const fs::path mine = dir_ / "mine";
  Write(mine / "notes.txt", "my notes");
  Write(dir_ / "frames" / "frame_00000.png", "");  // digitize lists the frames before reading them
  std::vector<std::string> commands = FolderCommands(mine.string());
  commands.push_back("digitize '" + (dir_ / "frames").string() + "' --scale-mm-per-px 10 --out '" +
                     mine.string() + "'");
  for (const std::string& c : commands) {
    EXPECT_EQ(Run(c), 2) << c << "\n" << err_;
    EXPECT_NE(err_.find("notes.txt, which sideswipe did not write"), std::string::npos) << c << "\n"
                                                                                        << err_;
    EXPECT_EQ(Read(mine / "notes.txt"), "my notes") << c;
    EXPECT_EQ(std::distance(fs::directory_iterator(mine), {}), 1) << c;
  }
  // --force replaces it, and the run's folder then carries the marker.
  ASSERT_EQ(Run("simulate " + Scene() + " --force --out '" + mine.string() + "'"), 0) << err_;
  EXPECT_FALSE(fs::exists(mine / "notes.txt"));
  EXPECT_TRUE(fs::exists(mine / sideswipe::core::kOutputMarker));
  // mine, frames, stdout.txt and stderr.txt: no staging folder, no lock left.
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), {}), 4);
}

TEST_F(OutputProtectionTest, PlacesThatAreNeverAnOutputAreRefusedBeforeAnyWork) {
  const fs::path home = dir_ / "home";
  Write(home / "letter.txt", "mine");
  Write(dir_ / "work" / "data" / "tests" / "O3.toml", Read(kSourceDir / "data/tests/O3.toml"));
  for (const char* folder : {"vehicles", "smac", "uncertainty"}) {
    fs::copy(kSourceDir / "data" / folder, dir_ / "work" / "data" / folder);
  }
  const fs::path work = dir_ / "work";
  const std::string scene = "'" + (work / "data/tests/O3.toml").string() + "'";
  const std::string in_work = "cd '" + work.string() + "' && HOME='" + home.string() + "' '" +
                              sideswipe::testing::kBinary + "' ";
  const std::vector<std::pair<std::string, std::string>> probes = {
      {"--out .", "working folder"},
      {"--out ./", "working folder"},
      {"--out ..", "working folder or one of its parents"},
      {"--out /", "root folder"},
      {"--out '" + home.string() + "'", "home folder"},
      {"--out data", "holds none of the inputs"},
      {"--out data/tests/", "holds none of the inputs"},
      {"--out data/vehicles", "holds none of the inputs"},
      {"--out data/tests/O3.toml", "existing file"},
  };
  for (const auto& [out, why] : probes) {
    const std::string command = in_work + "simulate " + scene + " " + out + " >/dev/null 2>'" +
                                (dir_ / "err.txt").string() + "'";
    const int status = std::system(command.c_str());
    EXPECT_EQ(WEXITSTATUS(status), 2) << out;
    EXPECT_NE(Read(dir_ / "err.txt").find(why), std::string::npos)
        << out << ": " << Read(dir_ / "err.txt");
  }
  EXPECT_EQ(Read(home / "letter.txt"), "mine");
  EXPECT_EQ(Read(work / "data/tests/O3.toml"), Read(kSourceDir / "data/tests/O3.toml"));
  EXPECT_EQ(std::distance(fs::directory_iterator(work), {}), 1);  // only data/: nothing written
}

TEST_F(OutputProtectionTest, SingleFileWritersNeverReplaceAFileTheyWereNotAskedTo) {
  const fs::path csv = dir_ / "measured.csv";
  Write(csv, "my measurements");
  EXPECT_EQ(Run("synth " + Scene() + " --out '" + csv.string() + "'"), 2);
  EXPECT_NE(err_.find("--force replaces it"), std::string::npos) << err_;
  EXPECT_EQ(Read(csv), "my measurements");
  ASSERT_EQ(Run("synth " + Scene() + " --force --out '" + csv.string() + "'"), 0) << err_;
  EXPECT_NE(Read(csv), "my measurements");

  // case new over its own input: refused even with --force, the vehicle file unchanged.
  const fs::path vehicle = dir_ / "civic.toml";
  fs::copy(kSourceDir / "data/vehicles/honda_civic_sedan_2017.toml", vehicle);
  const std::string before = Read(vehicle);
  for (const std::string force : {"", " --force"}) {
    EXPECT_EQ(Run("case new --bullet '" + vehicle.string() + "' --target " +
                  Data("data/vehicles/toyota_rav4_2017.toml") + " --out '" + vehicle.string() +
                  "'" + force),
              2);
    EXPECT_NE(err_.find("a file other than the inputs"), std::string::npos) << err_;
    EXPECT_EQ(Read(vehicle), before);
  }
  const std::string vehicle_new =
      "vehicle new --mass-kg 1300 --length-m 4.6 --width-m 1.8 "
      "--wheelbase-m 2.7 --out '" +
      vehicle.string() + "'";
  EXPECT_EQ(Run(vehicle_new), 2);
  EXPECT_EQ(Read(vehicle), before);
  const fs::path mp4 = dir_ / "film.mp4";
  Write(mp4, "a user's film");
  EXPECT_EQ(Run("render " + Scene() + " --size 64x36 --fps 5 --out '" + mp4.string() + "'"), 2);
  EXPECT_EQ(Read(mp4), "a user's film");
  // A device is never an output file, --force or not.
  EXPECT_EQ(Run("synth " + Scene() + " --force --out /dev/null"), 2);
  EXPECT_NE(err_.find("regular file"), std::string::npos) << err_;
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
}

TEST_F(OutputProtectionTest, HeldFolderIsInUseAndFreeAgainOnceReleased) {
  const fs::path out = dir_ / "out";
  {
    sideswipe::core::OutputRequest request;
    request.command = "test";
    sideswipe::core::OutputFolder held(out, request);
    EXPECT_EQ(Run("simulate " + Scene() + " --out '" + out.string() + "'"), 2);
    EXPECT_NE(err_.find("in use by another sideswipe run (process " + std::to_string(getpid())),
              std::string::npos)
        << err_;
  }
  EXPECT_EQ(Run("simulate " + Scene() + " --out '" + out.string() + "'"), 0) << err_;
}

TEST_F(OutputProtectionTest, TrailingSlashAndLongNamesNameOneFolder) {
  const fs::path out = dir_ / "run";
  ASSERT_EQ(Run("simulate " + Scene() + " --out '" + out.string() + "/'"), 0) << err_;
  ASSERT_EQ(Run("simulate " + Scene() + " --out '" + out.string() + "'"), 0) << err_;
  EXPECT_TRUE(fs::exists(out / "summary.json"));
  const fs::path longest = dir_ / std::string(255, 'r');
  for (int i = 0; i < 2; ++i) {
    ASSERT_EQ(Run("simulate " + Scene() + " --out '" + longest.string() + "'"), 0) << err_;
  }
  EXPECT_TRUE(fs::exists(longest / "summary.json"));
  // One byte more is refused before the run, not at the final rename.
  EXPECT_EQ(Run("simulate " + Scene() + " --out '" + (dir_ / std::string(256, 'r')).string() + "'"),
            2);
  EXPECT_NE(err_.find("names of at most 255 bytes each"), std::string::npos) << err_;
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), {}), 4);  // run, longest, std out/err
}

TEST_F(OutputProtectionTest, WriteFailuresSayWhyAndLeaveNoFolder) {
  EXPECT_EQ(Run("simulate " + Scene() + " --out /sys/sideswipe_probe/run"), 2);
  EXPECT_NE(err_.find("Operation not permitted"), std::string::npos) << err_;
  EXPECT_FALSE(fs::exists("/sys/sideswipe_probe"));

  // A full disk: a 16 KiB tmpfs (root can mount one; elsewhere the probe is skipped).
  const fs::path small = dir_ / "small";
  fs::create_directories(small);
  if (mount("tmpfs", small.c_str(), "tmpfs", 0, "size=16k") != 0) {
    GTEST_SKIP() << "cannot mount a tmpfs here: " << std::strerror(errno);
  }
  struct Unmount {
    fs::path at;
    ~Unmount() { umount(at.c_str()); }
  } unmount{small};
  EXPECT_EQ(Run("simulate " + Scene() + " --out '" + (small / "a/b").string() + "'"), 2);
  EXPECT_NE(err_.find("No space left on device"), std::string::npos) << err_;
  EXPECT_EQ(std::distance(fs::directory_iterator(small), {}), 0) << "a folder was left behind";
}

TEST_F(OutputProtectionTest, UnknownCommandIsNamed) {
  EXPECT_EQ(Run("frobnicate"), 2);
  EXPECT_NE(err_.find("unknown command \"frobnicate\""), std::string::npos) << err_;
  EXPECT_NE(err_.find("simulate"), std::string::npos) << err_;
}

TEST_F(OutputProtectionTest, SpeedPriorFromZeroIsAccepted) {
  // docs/reconstruction.md allows a prior whose lower end is 0 km/h; the solve starts at the
  // slowest speed that still makes a collision.
  const fs::path file = sideswipe::testing::EditedCase(
      dir_, "light_civic_into_rav4.toml", "prior0.toml",
      {{"[evidence]", "[evidence]\napproach_speed_prior_kph = [0.0, 9.0]"}});
  EXPECT_EQ(Run("case '" + file.string() + "' --samples 16 --no-animation --out '" +
                (dir_ / "case").string() + "'"),
            0)
      << err_;
  EXPECT_NE(Read(dir_ / "case" / "results.json").find("\"reconstruction\""), std::string::npos);
}

}  // namespace
