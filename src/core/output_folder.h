// A command's output folder, written whole or not at all, never over a file the tool did not write
// (docs/outputs.md). The constructor makes every check before the work starts: the place
// (core/output_place.h), the lock (core/output_lock.h), and whose the folder is. A folder is the
// tool's own when it is empty, when every entry is listed in its marker file ".sideswipe-output"
// (written with the outputs, naming the command and version), when an entry is a sub-folder with
// a marker of its own (another command's output, carried over into the new folder), or when it
// was written by a version before the marker (its summary.json or results.json carries the
// tool's version). Anything else is refused (exit 2, naming the first foreign entry) unless
// --force, which moves the old folder aside and removes it only once the new one is in place.
//
//   core::OutputFolder folder(out, request);   // refuses before any work
//   Write(folder.staging());                   // any files, any depth
//   folder.Commit();                           // out is now the new folder, with its marker
//
// The outputs go to a staging folder beside the destination, swapped in by
// renameat2(RENAME_EXCHANGE) in one step; a folder destroyed without Commit() removes its staging
// folder and the parents it created. What a killed run leaves is removed by the next run.
#pragma once

#include <filesystem>
#include <functional>
#include <memory>
#include <vector>

#include "core/output_lock.h"
#include "core/output_place.h"

namespace sideswipe::core {

class OutputFolder {
 public:
  /// `keep`: paths inside the destination that are not the tool's but stay (reproduce's
  /// --benchmarks folder): they pass the ownership check and are copied into the new folder.
  OutputFolder(const std::filesystem::path& destination, OutputRequest request,
               std::vector<std::filesystem::path> keep = {});
  ~OutputFolder();
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  /// Where the new folder's contents are to be written (empty at first).
  const std::filesystem::path& staging() const { return staging_; }
  const std::filesystem::path& destination() const { return destination_; }

  /// Writes the marker, carries over the old folder's marked sub-folders and the kept paths, and
  /// swaps the new folder in. Throws InputError when the swap fails (the destination unchanged).
  void Commit();

 private:
  void CarryOver(std::vector<std::filesystem::path>& moved);
  void Swap();

  std::filesystem::path destination_;
  OutputRequest request_;
  std::vector<std::filesystem::path> keep_;  ///< relative to the destination
  CreatedFolders created_;
  std::unique_ptr<OutputLock> lock_;
  std::filesystem::path staging_;
  bool committed_ = false;
};

/// The marker's file name.
inline constexpr const char* kOutputMarker = ".sideswipe-output";

/// The first entry of `folder` (relative) that the tool did not write, "" when there is none.
std::filesystem::path FirstForeignEntry(const std::filesystem::path& folder,
                                        const std::vector<std::filesystem::path>& keep = {});

/// Writes the folder `destination` whole with what `write` puts into the staging folder.
void WriteOutputFolder(const std::filesystem::path& destination, const OutputRequest& request,
                       const std::function<void(const std::filesystem::path&)>& write);

}  // namespace sideswipe::core
