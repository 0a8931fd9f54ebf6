// `reproduce --out DIR` and `case --out DIR` swap their folder in whole (core/output_folder.h):
// killed with SIGKILL at random moments, DIR is the old folder untouched or the complete new one,
// never a mix, a first run killed leaves no DIR at all, and the next run removes what the killed
// ones left (staging folders, locks). The runs are real reproduce runs with `--quick`
// (docs/architecture.md: the same steps and report writer, the slowest studies left out), six of
// them, hence slow.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "tests/cli/cli_test_fixture.h"
#include "tests/shipped_scenes.h"

namespace {

namespace fs = std::filesystem;
using sideswipe::testing::kSourceDir;
using Clock = std::chrono::steady_clock;

class ReproduceAtomicTest : public sideswipe::testing::CliTest {
 protected:
  /// Every file under `dir` by relative path, with its contents.
  static std::map<std::string, std::string> Snapshot(const fs::path& dir) {
    std::map<std::string, std::string> files;
    for (const fs::directory_entry& e : fs::recursive_directory_iterator(dir)) {
      if (e.is_regular_file()) files[fs::relative(e.path(), dir).string()] = Read(e.path());
    }
    return files;
  }

  /// Starts `reproduce` into `out` with the extra `args`; stderr goes to `log`.
  pid_t Start(const fs::path& out, const std::vector<std::string>& args, const fs::path& log) {
    std::vector<std::string> words = {
        "reproduce", "--quick", "--data", (kSourceDir / "data").string(), "--out", out.string()};
    words.insert(words.end(), args.begin(), args.end());
    return StartCommand(words, log);
  }

  /// Starts the binary with `words`; stdout to /dev/null, stderr to `log`.
  static pid_t StartCommand(std::vector<std::string> words, const fs::path& log) {
    words.insert(words.begin(), sideswipe::testing::kBinary);
    const pid_t pid = fork();
    if (pid == 0) {
      std::freopen("/dev/null", "w", stdout);
      std::freopen(log.c_str(), "w", stderr);
      std::vector<char*> argv;
      for (std::string& w : words) argv.push_back(w.data());
      argv.push_back(nullptr);
      execv(argv[0], argv.data());
      _exit(127);
    }
    return pid;
  }

  /// Waits until `log` holds `text` or the process ends; false when it ended first.
  static bool WaitFor(pid_t pid, const fs::path& log, const std::string& text) {
    while (Read(log).find(text) == std::string::npos) {
      if (waitpid(pid, nullptr, WNOHANG) == pid) return false;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return true;
  }

  /// Kills `pid` with SIGKILL after `delay` and reaps it; true when it was still running.
  static bool KillAfter(pid_t pid, Clock::duration delay) {
    const Clock::time_point until = Clock::now() + delay;
    while (Clock::now() < until) {
      int status = 0;
      if (waitpid(pid, &status, WNOHANG) == pid) return false;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    kill(pid, SIGKILL);
    waitpid(pid, nullptr, 0);
    return true;
  }
};

TEST_F(ReproduceAtomicTest, KilledAtAnyMomentTheFolderIsTheOldOneOrTheWholeNewOne) {
  const fs::path out = dir_ / "results";
  const fs::path log = dir_ / "reproduce.log";
  std::mt19937 random(15);  // fixed: the moments are the same on every run of the test

  // A first run killed while it writes: no folder appears.
  pid_t pid = Start(out, {}, log);
  ASSERT_TRUE(WaitFor(pid, log, "writing the report")) << Read(log);
  ASSERT_TRUE(KillAfter(pid, std::chrono::milliseconds(200)));
  EXPECT_FALSE(fs::exists(out)) << "a killed first run left a folder";

  // The old folder: a complete run, timed phase by phase.
  const Clock::time_point start = Clock::now();
  pid = Start(out, {}, log);
  ASSERT_TRUE(WaitFor(pid, log, "rendering the animation")) << Read(log);
  const Clock::duration compute = Clock::now() - start;
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << Read(log);
  const Clock::duration draw_and_write = Clock::now() - start - compute;
  const std::map<std::string, std::string> old_folder = Snapshot(out);
  ASSERT_GT(old_folder.size(), 20u);

  // New runs, with a scene value that changes every summary, killed at random moments: two in
  // the computation, two while it draws and writes (the moments that matter).
  const std::vector<std::string> new_args = {"--set", "solver.rel_tolerance=5e-8"};
  for (int kill = 0; kill < 4; ++kill) {
    pid = Start(out, new_args, log);
    Clock::duration delay;
    if (kill < 2) {
      delay = std::chrono::duration_cast<Clock::duration>(
          compute * std::uniform_real_distribution<double>(0.1, 0.9)(random));
    } else {
      ASSERT_TRUE(WaitFor(pid, log, "rendering the animation")) << Read(log);
      delay = std::chrono::duration_cast<Clock::duration>(
          draw_and_write * std::uniform_real_distribution<double>(0.0, 1.0)(random));
    }
    KillAfter(pid, delay);
    const std::map<std::string, std::string> now = Snapshot(out);
    if (now == old_folder) continue;  // the old folder, untouched
    // Otherwise the swap happened: the new folder, every file of it.
    ASSERT_EQ(now.size(), old_folder.size()) << "kill " << kill << ": a partial folder";
    for (const auto& [name, text] : old_folder) {
      ASSERT_TRUE(now.count(name)) << "kill " << kill << ": " << name << " missing";
    }
    EXPECT_NE(now.at("O3/summary.json").find("5e-08"), std::string::npos)
        << "kill " << kill << ": the summary is not the new run's";
  }
  // The next run finds the folder its own and removes what the killed runs left beside it.
  pid = Start(out, {}, log);
  int status_after = 0;
  waitpid(pid, &status_after, 0);
  ASSERT_TRUE(WIFEXITED(status_after) && WEXITSTATUS(status_after) == 0) << Read(log);
  for (const fs::directory_entry& e : fs::directory_iterator(dir_)) {
    EXPECT_EQ(e.path().filename().string().rfind(".sideswipe-", 0), std::string::npos)
        << e.path() << " left behind";
  }
}

TEST_F(ReproduceAtomicTest, CommittedResultsAreReplacedWithoutForce) {
  // scripts/run runs `reproduce --out results --benchmarks results/bench` on the committed
  // results/ (with its marker, or an earlier version's folder): it must be the tool's own.
  const fs::path out = dir_ / "results";
  fs::copy(kSourceDir / "results", out, fs::copy_options::recursive);
  const fs::path log = dir_ / "reproduce.log";
  const pid_t pid = Start(out, {"--benchmarks", (out / "bench").string()}, log);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << Read(log);
  EXPECT_TRUE(fs::exists(out / ".sideswipe-output"));
  EXPECT_TRUE(fs::exists(out / "bench")) << "the benchmark folder is kept";
}

TEST_F(ReproduceAtomicTest, CaseKilledAtEachStageKeepsTheOldReport) {
  const fs::path out = dir_ / "case";
  const fs::path log = dir_ / "case.log";
  const std::vector<std::string> run = {
      "case",      (kSourceDir / "data/cases/light_civic_into_rav4.toml").string(),
      "--samples", "60",
      "--size",    "320x180",
      "--out",     out.string()};
  pid_t pid = StartCommand(run, log);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << Read(log);
  const std::map<std::string, std::string> old_folder = Snapshot(out);
  // Killed in the reconstruction, in the model answers, while rendering and while writing.
  for (const std::string stage : {"reconstruction", "case sensitivity", "case model answers",
                                  "case rendering the animation", "case writing the report"}) {
    std::vector<std::string> again = run;
    again.insert(again.end(), {"--seed", "7"});
    pid = StartCommand(again, log);
    if (!WaitFor(pid, log, stage)) continue;  // ended before the stage was seen
    KillAfter(pid, std::chrono::milliseconds(30));
    const std::map<std::string, std::string> now = Snapshot(out);
    if (now == old_folder) continue;
    ASSERT_EQ(now.size(), old_folder.size()) << stage << ": a partial folder";
  }
  pid = StartCommand(run, log);
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << Read(log);
  for (const fs::directory_entry& e : fs::directory_iterator(dir_)) {
    EXPECT_EQ(e.path().filename().string().rfind(".sideswipe-", 0), std::string::npos)
        << e.path() << " left behind";
  }
}

}  // namespace
