// Atomic folder output (docs/architecture.md "Data flow"): a command that writes a whole folder
// (`reproduce --out`, `case --out`) writes it into a fresh sibling staging folder and swaps that in
// place of the destination only when complete, so a reader, or a run killed at any moment, finds
// the old folder or the whole new one, never a mix. On Linux renameat2(RENAME_EXCHANGE) swaps the
// two folders in one step; a first run, with no destination yet, renames. The old folder, left at
// the staging path by the swap, is then removed.
//
//   core::AtomicFolder folder(out);            // creates out's parent and the staging folder
//   WriteEverything(folder.staging());         // any files, any depth
//   folder.Commit();                           // out is now the new folder
//
// An AtomicFolder destroyed without Commit() (an exception, an error exit) removes its staging
// folder. Staging folders of processes that were killed (".<name>.tmp-<pid>-<n>" whose pid no
// longer runs) are removed by the next AtomicFolder for the same destination.
#pragma once

#include <filesystem>
#include <functional>

namespace sideswipe::core {

class AtomicFolder {
 public:
  /// Prepares a staging folder beside `destination`. Throws InputError when the parent cannot be
  /// created or written, or when `destination` exists and is not a folder.
  explicit AtomicFolder(std::filesystem::path destination);
  ~AtomicFolder();
  AtomicFolder(const AtomicFolder&) = delete;
  AtomicFolder& operator=(const AtomicFolder&) = delete;

  /// Where the new folder's contents are to be written (empty at first).
  const std::filesystem::path& staging() const { return staging_; }
  const std::filesystem::path& destination() const { return destination_; }

  /// Swaps the staging folder in as the destination and removes the old folder. Throws InputError
  /// when the swap fails (the destination is then unchanged).
  void Commit();

 private:
  std::filesystem::path destination_;
  std::filesystem::path staging_;
  bool committed_ = false;
};

/// Writes the folder `destination` atomically with what `write` puts into the staging folder it
/// is given; exceptions from `write` propagate after the staging folder is removed.
void WriteFolderAtomically(const std::filesystem::path& destination,
                           const std::function<void(const std::filesystem::path&)>& write);

}  // namespace sideswipe::core
