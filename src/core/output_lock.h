// The lock and the scratch names beside one output (docs/outputs.md). Every command that writes a
// folder or a file first takes the destination's lock: a file ".sideswipe-<h>.lock" in the
// destination's parent, where <h> is a 64-bit FNV-1a hash of the destination's name in hex, held
// with flock(2) for as long as the command runs and holding the holder's process id. A second run
// into the same destination finds it held and is refused (exit 2, naming the holder); the kernel
// releases it when the holder dies, even by SIGKILL. The names of the scratch entries (staging
// folders, partial files) are fixed in length, ".sideswipe-<h>-<pid>-<n>.<kind>", so a destination
// name of the file system's full 255 bytes still works; the entries of processes that no longer run
// are removed by the next command that writes into that folder.
#pragma once

#include <filesystem>
#include <string>

namespace sideswipe::core {

class OutputLock {
 public:
  /// Takes the lock of `destination` (an absolute, normalised path whose parent exists). Throws
  /// InputError when another process holds it, or when the parent cannot be written (with why).
  explicit OutputLock(const std::filesystem::path& destination);
  ~OutputLock();
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;

  /// A fresh scratch path beside the destination, ".sideswipe-<h>-<pid>-<n>.<kind>" (`kind` is
  /// "stage" for a staging folder, "part" plus the destination's extension for a partial file).
  std::filesystem::path ScratchPath(const std::string& kind) const;

 private:
  std::filesystem::path destination_;
  std::filesystem::path lock_path_;
  int fd_ = -1;
};

/// Whether `name` is one of the tool's lock or scratch names (so never a user's file).
bool IsOutputScratchName(const std::string& name);

/// Removes, in `folder`, the scratch entries of processes that no longer run and the lock files
/// that nobody holds: what a killed run left behind.
void RemoveStaleOutputScratch(const std::filesystem::path& folder);

}  // namespace sideswipe::core
