// Verifies atomic writes: the file appears with the whole content, an existing file is replaced,
// and when the writer throws or the folder does not exist nothing (no file, no temporary) is left.
#include "core/atomic_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "core/errors.h"
#include "tests/scratch_folder.h"

namespace sideswipe::core {
namespace {

namespace fs = std::filesystem;

class AtomicFileTest : public testing::ScratchFolderTest {
 protected:
  AtomicFileTest() : ScratchFolderTest("atomic") {}
  std::size_t FileCount() const { return EntryCount(); }
};

TEST_F(AtomicFileTest, WritesAndReplaces) {
  WriteFileAtomically(dir_ / "a.txt", "first");
  EXPECT_EQ(Read(dir_ / "a.txt"), "first");
  WriteFileAtomically(dir_ / "a.txt", "second, longer");
  EXPECT_EQ(Read(dir_ / "a.txt"), "second, longer");
  EXPECT_EQ(FileCount(), 1u);  // no temporary left behind
}

TEST_F(AtomicFileTest, ThrowingWriterLeavesNothing) {
  EXPECT_THROW(WriteFileAtomically(dir_ / "b.txt",
                                   [](std::ostream& out) {
                                     out << "partial";
                                     throw std::runtime_error("writer failed");
                                   }),
               std::runtime_error);
  EXPECT_EQ(FileCount(), 0u);
}

TEST_F(AtomicFileTest, ThrowingWriterKeepsOldFile) {
  WriteFileAtomically(dir_ / "c.txt", "old");
  EXPECT_THROW(
      WriteFileAtomically(dir_ / "c.txt", [](std::ostream&) { throw std::runtime_error("no"); }),
      std::runtime_error);
  EXPECT_EQ(Read(dir_ / "c.txt"), "old");
  EXPECT_EQ(FileCount(), 1u);
}

TEST_F(AtomicFileTest, MissingFolderIsInputError) {
  EXPECT_THROW(WriteFileAtomically(dir_ / "no" / "such" / "d.txt", "x"), InputError);
  EXPECT_EQ(FileCount(), 0u);
}

}  // namespace
}  // namespace sideswipe::core
