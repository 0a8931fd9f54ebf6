// Shared test helper: a scratch folder of the running test, named after the test and the process
// (TMPDIR/sideswipe_<prefix>_<suite>_<test>_<pid>), so that tests run side by side by `ctest -j2`,
// and two ctest processes on one build folder, never write into the same folder or file; and the
// text of a file. Used by every test folder.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <utility>

namespace sideswipe::testing {

/// The scratch folder path of the running test for `prefix` (not created). A parameterised test's
/// '/' becomes '_'.
inline std::filesystem::path ScratchPath(const std::string& prefix) {
  const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string name = "sideswipe_" + prefix;
  if (info != nullptr) {
    name += std::string("_") + info->test_suite_name() + "_" + info->name();
  }
  name += "_" + std::to_string(::getpid());
  for (char& c : name) {
    if (c == '/') c = '_';
  }
  return std::filesystem::temp_directory_path() / name;
}

/// A fresh, empty scratch folder of the running test for `prefix`.
inline std::filesystem::path FreshScratchFolder(const std::string& prefix) {
  const std::filesystem::path dir = ScratchPath(prefix);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

/// The whole text of the file at `path` ("" when it cannot be read).
inline std::string ReadText(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

/// Fixture with a fresh scratch folder `dir_` per test, removed after it.
class ScratchFolderTest : public ::testing::Test {
 protected:
  explicit ScratchFolderTest(std::string prefix) : prefix_(std::move(prefix)) {}
  void SetUp() override { dir_ = FreshScratchFolder(prefix_); }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  static std::string Read(const std::filesystem::path& path) { return ReadText(path); }
  /// Names in dir_.
  std::size_t EntryCount() const {
    return static_cast<std::size_t>(std::distance(std::filesystem::directory_iterator(dir_),
                                                  std::filesystem::directory_iterator{}));
  }

  std::filesystem::path dir_;  ///< Scratch folder of this test.

 private:
  std::string prefix_;
};

}  // namespace sideswipe::testing
