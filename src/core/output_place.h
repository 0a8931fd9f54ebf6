// Where a command may write (docs/outputs.md): the checks every writing command makes on its
// `--out` before any work starts. A folder output is refused when it names an existing file, "/",
// the home folder, the working folder or one of its parents, an input file or a folder holding
// one; a single-file output when it names a folder or one of the command's inputs (even with
// --force), or an existing file without --force. Paths are compared resolved (symbolic links
// followed), and a trailing slash names the same folder as without it.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace sideswipe::core {

/// What a writing command tells the output rule about itself.
struct OutputRequest {
  std::string command;  ///< e.g. "simulate", "case new": written into the folder's marker
  std::string version;  ///< the tool's version, written into the marker
  std::vector<std::filesystem::path> inputs;  ///< every file the command reads
  bool force = false;  ///< --force: replace what the tool did not write (moved aside first)
};

/// `path` absolute and normalised, without a trailing slash ("" is the working folder).
std::filesystem::path NormalOutputPath(const std::filesystem::path& path);

/// Throws InputError (naming --out, the path and why) when a folder may not be written at
/// `destination` (normalised).
void CheckFolderPlace(const std::filesystem::path& destination, const OutputRequest& request);

/// Throws InputError when a single file may not be written at `destination` (normalised).
void CheckFilePlace(const std::filesystem::path& destination, const OutputRequest& request);

/// The folders `CreateParents` made, deepest first, to be removed again when nothing was written.
using CreatedFolders = std::vector<std::filesystem::path>;

/// Creates the missing parents of `destination`; throws InputError with the reason (permission,
/// read-only file system, a file in the way) when it cannot.
CreatedFolders CreateParents(const std::filesystem::path& destination);

/// Removes the folders of `created` that are still empty.
void RemoveIfEmpty(const CreatedFolders& created);

}  // namespace sideswipe::core
