// The output folder (see output_folder.h). The staging folder sits in the destination's parent,
// so both are on one file system, which renameat2 and rename need.
#include "core/output_folder.h"

#include <fcntl.h>
#include <stdio.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <utility>

#include "core/atomic_file.h"
#include "core/errors.h"

namespace sideswipe::core {
namespace {

namespace fs = std::filesystem;

bool HasMarker(const fs::path& folder) {
  std::error_code ec;
  return fs::is_regular_file(folder / kOutputMarker, ec);
}

/// The relative paths a marker lists ("file X" and "dir X" lines).
std::set<std::string> ReadMarker(const fs::path& marker) {
  std::set<std::string> listed;
  std::ifstream in(marker);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("file ", 0) == 0 || line.rfind("dir ", 0) == 0) {
      listed.insert(line.substr(line.find(' ') + 1));
    }
  }
  return listed;
}

/// Whether `file` is JSON carrying the tool's version (provenance.version, or version).
bool CarriesToolVersion(const fs::path& file) {
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) return false;
  std::ifstream in(file);
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded() || !j.is_object()) return false;
  if (j.contains("provenance") && j["provenance"].is_object() &&
      j["provenance"].contains("version") && j["provenance"]["version"].is_string()) {
    return true;
  }
  return j.contains("version") && j["version"].is_string() && j.contains("case_id");
}

std::vector<fs::path> SortedEntries(const fs::path& folder) {
  std::vector<fs::path> names;
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(folder, ec)) {
    names.push_back(e.path().filename());
  }
  std::sort(names.begin(), names.end());
  return names;
}

/// A folder written before the marker existed: simulate's or case's (summary.json or
/// results.json at its top), or reproduce's (REPORT.md and summary_table.csv beside the tests'
/// folders, each with its summary.json).
bool WrittenByEarlierVersion(const fs::path& folder) {
  if (CarriesToolVersion(folder / "summary.json") || CarriesToolVersion(folder / "results.json")) {
    return true;
  }
  std::error_code ec;
  if (!fs::is_regular_file(folder / "REPORT.md", ec) ||
      !fs::is_regular_file(folder / "summary_table.csv", ec)) {
    return false;
  }
  for (const fs::path& name : SortedEntries(folder)) {
    if (CarriesToolVersion(folder / name / "summary.json")) return true;
  }
  return false;
}

bool IsKept(const fs::path& rel, const std::vector<fs::path>& keep) {
  for (const fs::path& k : keep) {
    const fs::path inside = rel.lexically_relative(k);
    if (!inside.empty() && *inside.begin() != "..") return true;
  }
  return false;
}

bool IsFolder(const fs::path& path) {
  std::error_code ec;
  return fs::is_directory(fs::symlink_status(path, ec));
}

/// A folder that holds only other commands' outputs (marked sub-folders, at any depth) and
/// scratch entries: `results/cases/` holding `case`'s folders. Empty is not enough: that may be
/// a user's.
bool HoldsOnlyOutputs(const fs::path& folder) {
  const std::vector<fs::path> names = SortedEntries(folder);
  bool any = false;
  for (const fs::path& name : names) {
    if (IsOutputScratchName(name.string())) continue;
    const fs::path p = folder / name;
    if (!IsFolder(p) || (!HasMarker(p) && !HoldsOnlyOutputs(p))) return false;
    any = true;
  }
  return any;
}

/// The marked sub-folders under `root / rel_dir` (relative to `root`), at any depth.
void CollectSubOutputs(const fs::path& root, const fs::path& rel_dir, std::vector<fs::path>& out) {
  for (const fs::path& name : SortedEntries(root / rel_dir)) {
    const fs::path rel = rel_dir / name;
    if (IsOutputScratchName(name.string()) || !IsFolder(root / rel)) continue;
    if (HasMarker(root / rel)) {
      out.push_back(rel);
    } else {
      CollectSubOutputs(root, rel, out);
    }
  }
}

/// The entries under `root / rel_dir` the tool does not own, depth first; `listed` is the
/// marker's list, nullptr for a folder without one (then nothing but scratch, kept paths and
/// marked sub-folders is the tool's).
fs::path FirstUnlisted(const fs::path& root, const fs::path& rel_dir,
                       const std::set<std::string>* listed, const std::vector<fs::path>& keep) {
  for (const fs::path& name : SortedEntries(root / rel_dir)) {
    const fs::path rel = rel_dir / name;
    if ((rel_dir.empty() && name == kOutputMarker) || IsOutputScratchName(name.string())) continue;
    if (IsKept(rel, keep)) continue;
    const bool folder = IsFolder(root / rel);
    if (folder && HasMarker(root / rel)) continue;  // another command's output
    const bool is_listed = listed && listed->count(rel.generic_string());
    if (!is_listed && folder && HoldsOnlyOutputs(root / rel)) continue;
    if (!is_listed) return rel;
    if (folder) {
      const fs::path below = FirstUnlisted(root, rel, listed, keep);
      if (!below.empty()) return below;
    }
  }
  return {};
}

/// The marker's lines for what `root` holds (marked sub-folders and kept paths left out).
void ListOutputs(const fs::path& root, const fs::path& rel_dir, const std::vector<fs::path>& keep,
                 std::string& text) {
  for (const fs::path& name : SortedEntries(root / rel_dir)) {
    const fs::path rel = rel_dir / name;
    if ((rel_dir.empty() && name == kOutputMarker) || IsKept(rel, keep)) continue;
    const bool folder = IsFolder(root / rel);
    if (folder && HasMarker(root / rel)) continue;
    text += (folder ? "dir " : "file ") + rel.generic_string() + "\n";
    if (folder) ListOutputs(root, rel, keep, text);
  }
}

}  // namespace

fs::path FirstForeignEntry(const fs::path& folder, const std::vector<fs::path>& keep) {
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) return {};
  if (HasMarker(folder)) {
    const std::set<std::string> listed = ReadMarker(folder / kOutputMarker);
    return FirstUnlisted(folder, {}, &listed, keep);
  }
  if (WrittenByEarlierVersion(folder)) return {};
  return FirstUnlisted(folder, {}, nullptr, keep);
}

OutputFolder::OutputFolder(const fs::path& destination, OutputRequest request,
                           std::vector<fs::path> keep)
    : destination_(NormalOutputPath(destination)),
      request_(std::move(request)),
      keep_(std::move(keep)) {
  CheckFolderPlace(destination_, request_);
  created_ = CreateParents(destination_);
  try {
    lock_ = std::make_unique<OutputLock>(destination_);
    RemoveStaleOutputScratch(destination_.parent_path());
    RemoveStaleOutputScratch(destination_);
    const fs::path foreign = FirstForeignEntry(destination_, keep_);
    if (!foreign.empty() && !request_.force) {
      throw InputError("--out", "\"" + destination_.string() + "\"",
                       "a new folder or one sideswipe wrote (it holds " + foreign.string() +
                           ", which sideswipe did not write; --force replaces the folder, keeping "
                           "the old contents aside until the new ones are complete)");
    }
    staging_ = lock_->ScratchPath("stage");
    std::error_code ec;
    if (!fs::create_directory(staging_, ec) || ec) {
      throw InputError(staging_.parent_path().string() + ": cannot create a folder here (" +
                       (ec ? ec.message() : std::string("exists")) + ")");
    }
  } catch (...) {
    lock_.reset();
    RemoveIfEmpty(created_);
    throw;
  }
}

OutputFolder::~OutputFolder() {
  std::error_code ignored;
  if (!staging_.empty()) fs::remove_all(staging_, ignored);  // the new folder, or the old one
  if (!committed_) {
    lock_.reset();
    RemoveIfEmpty(created_);
  }
}

void OutputFolder::CarryOver(std::vector<fs::path>& moved) {
  std::error_code ec;
  for (const fs::path& rel : keep_) {
    if (!fs::exists(destination_ / rel, ec) || fs::exists(staging_ / rel, ec)) continue;
    fs::create_directories((staging_ / rel).parent_path(), ec);
    fs::copy(destination_ / rel, staging_ / rel, fs::copy_options::recursive, ec);
    if (ec) {
      throw InputError(destination_.string() + ": cannot keep " + rel.string() + " (" +
                       ec.message() + ")");
    }
  }
  std::vector<fs::path> outputs;
  if (fs::exists(destination_, ec)) CollectSubOutputs(destination_, {}, outputs);
  for (const fs::path& rel : outputs) {
    if (fs::exists(staging_ / rel, ec) || IsKept(rel, keep_)) continue;  // the new output's own
    fs::create_directories((staging_ / rel).parent_path(), ec);
    if (rename((destination_ / rel).c_str(), (staging_ / rel).c_str()) == 0) moved.push_back(rel);
  }
}

void OutputFolder::Swap() {
  std::error_code ec;
  if (!fs::exists(destination_, ec)) {
    if (rename(staging_.c_str(), destination_.c_str()) != 0) {
      throw InputError(destination_.string() + ": cannot move the new folder into place (" +
                       std::strerror(errno) + ")");
    }
    staging_.clear();
    return;
  }
  // One step: the destination becomes the new folder, the staging path the old one.
  if (renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, destination_.c_str(), RENAME_EXCHANGE) == 0) {
    return;
  }
  if (errno != EINVAL && errno != ENOSYS) {
    throw InputError(destination_.string() + ": cannot swap in the new folder (" +
                     std::strerror(errno) + ")");
  }
  // A file system without the exchange: the old folder moves aside, then the new one in (a
  // moment without the folder, never a mix of the two).
  const fs::path aside = lock_->ScratchPath("old");
  if (rename(destination_.c_str(), aside.c_str()) != 0) {
    throw InputError(destination_.string() + ": cannot move the old folder aside (" +
                     std::strerror(errno) + ")");
  }
  if (rename(staging_.c_str(), destination_.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    rename(aside.c_str(), destination_.c_str());
    throw InputError(destination_.string() + ": cannot move the new folder into place (" + why +
                     ")");
  }
  staging_ = aside;
}

void OutputFolder::Commit() {
  if (committed_) return;
  std::string marker = "# Written by `sideswipe " + request_.command + "` " + request_.version +
                       ". The entries below are its outputs; a later run replaces this folder\n"
                       "# only while it holds nothing else (docs/outputs.md).\ncommand " +
                       request_.command + "\nversion " + request_.version + "\n";
  ListOutputs(staging_, {}, keep_, marker);
  WriteFileAtomically(staging_ / kOutputMarker, marker);
  std::vector<fs::path> moved;
  try {
    CarryOver(moved);
    Swap();
  } catch (...) {
    for (const fs::path& name : moved) {
      rename((staging_ / name).c_str(), (destination_ / name).c_str());
    }
    throw;
  }
  committed_ = true;
}

void WriteOutputFolder(const fs::path& destination, const OutputRequest& request,
                       const std::function<void(const fs::path&)>& write) {
  OutputFolder folder(destination, request);
  write(folder.staging());
  folder.Commit();
}

}  // namespace sideswipe::core
