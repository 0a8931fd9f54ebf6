// Shared fixture of the end-to-end CLI tests: a scratch folder per test and process
// (tests/scratch_folder.h), and a runner of the built
// `sideswipe` binary that captures its exit code, stdout and stderr.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "tests/scratch_folder.h"

namespace sideswipe::testing {

inline const std::filesystem::path kSourceDir = SIDESWIPE_SOURCE_DIR;
inline const std::string kBinary = SIDESWIPE_BINARY;

class CliTest : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = FreshScratchFolder("cli"); }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  /// Runs the binary with `args` (shell words); returns the exit code, stdout in `out_`, stderr
  /// in `err_`.
  int Run(const std::string& args) {
    const std::string command = "'" + kBinary + "' " + args + " >'" +
                                (dir_ / "stdout.txt").string() + "' 2>'" +
                                (dir_ / "stderr.txt").string() + "'";
    const int status = std::system(command.c_str());
    out_ = Read(dir_ / "stdout.txt");
    err_ = Read(dir_ / "stderr.txt");
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  static std::string Read(const std::filesystem::path& path) { return ReadText(path); }
  /// A shipped test scene, quoted for the shell.
  static std::string ShippedScene(const std::string& id) {
    return "'" + (kSourceDir / ("data/tests/" + id + ".toml")).string() + "'";
  }

  std::filesystem::path dir_;  ///< Scratch folder of this test.
  std::string out_, err_;      ///< Output of the last Run.
};

}  // namespace sideswipe::testing
