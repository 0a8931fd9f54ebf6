// Atomic folder swap (see atomic_folder.h). The staging folder sits in the destination's parent,
// so both are on one file system, which renameat2 and rename need.
#include "core/atomic_folder.h"

#include <fcntl.h>
#include <signal.h>
#include <stdio.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <string>
#include <utility>

#include "core/errors.h"

namespace sideswipe::core {
namespace {

namespace fs = std::filesystem;

/// ".<name>.tmp-" : the prefix of every staging folder of `destination`.
std::string StagingPrefix(const fs::path& destination) {
  return "." + destination.filename().string() + ".tmp-";
}

/// Removes the staging folders of `destination` left by processes that no longer run (killed
/// before their Commit or before removing the old folder after it).
void RemoveStaleStaging(const fs::path& destination) {
  const std::string prefix = StagingPrefix(destination);
  std::error_code ec;
  for (const fs::directory_entry& entry : fs::directory_iterator(destination.parent_path(), ec)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind(prefix, 0) != 0) continue;
    const std::string rest = name.substr(prefix.size());
    const std::size_t dash = rest.find('-');
    if (dash == std::string::npos || dash == 0) continue;
    pid_t pid = 0;
    try {
      pid = static_cast<pid_t>(std::stol(rest.substr(0, dash)));
    } catch (const std::exception&) {
      continue;
    }
    if (pid <= 0 || pid == getpid()) continue;
    if (kill(pid, 0) == 0 || errno != ESRCH) continue;  // still running (or not ours to judge)
    std::error_code ignored;
    fs::remove_all(entry.path(), ignored);
  }
}

}  // namespace

AtomicFolder::AtomicFolder(fs::path destination) : destination_(std::move(destination)) {
  if (destination_.empty()) destination_ = ".";
  destination_ = fs::absolute(destination_).lexically_normal();
  if (destination_.filename().empty()) destination_ = destination_.parent_path();
  std::error_code ec;
  if (fs::exists(destination_, ec) && !fs::is_directory(destination_, ec)) {
    throw InputError(destination_.string() + ": exists and is not a folder");
  }
  fs::create_directories(destination_.parent_path(), ec);
  if (ec) {
    throw InputError(destination_.parent_path().string() + ": cannot create folder (" +
                     ec.message() + ")");
  }
  RemoveStaleStaging(destination_);
  static std::atomic<unsigned> counter{0};
  staging_ = destination_.parent_path() / (StagingPrefix(destination_) + std::to_string(getpid()) +
                                           "-" + std::to_string(counter++));
  fs::remove_all(staging_, ec);
  if (!fs::create_directory(staging_, ec) || ec) {
    throw InputError(staging_.string() + ": cannot create folder (" +
                     (ec ? ec.message() : std::string("exists")) + ")");
  }
}

AtomicFolder::~AtomicFolder() {
  std::error_code ignored;
  fs::remove_all(staging_, ignored);  // uncommitted: the new folder; committed: the old one
}

void AtomicFolder::Commit() {
  if (committed_) return;
  std::error_code ec;
  const bool exists = fs::exists(destination_, ec);
  if (exists) {
    // One step: the destination becomes the new folder, the staging path the old one.
    if (renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, destination_.c_str(), RENAME_EXCHANGE) !=
        0) {
      if (errno != EINVAL && errno != ENOSYS) {
        throw InputError(destination_.string() + ": cannot swap in the new folder (" +
                         std::strerror(errno) + ")");
      }
      // A file system without the exchange: the old folder moves aside, then the new one in (a
      // moment without the folder, never a mix of the two).
      const fs::path aside = staging_.string() + "-old";
      if (rename(destination_.c_str(), aside.c_str()) != 0 ||
          rename(staging_.c_str(), destination_.c_str()) != 0) {
        throw InputError(destination_.string() + ": cannot move the new folder into place (" +
                         std::strerror(errno) + ")");
      }
      committed_ = true;
      fs::remove_all(aside, ec);
      return;
    }
  } else if (rename(staging_.c_str(), destination_.c_str()) != 0) {
    throw InputError(destination_.string() + ": cannot move the new folder into place (" +
                     std::strerror(errno) + ")");
  }
  committed_ = true;
  fs::remove_all(staging_, ec);  // the old folder, when there was one
}

void WriteFolderAtomically(const fs::path& destination,
                           const std::function<void(const fs::path&)>& write) {
  AtomicFolder folder(destination);
  write(folder.staging());
  folder.Commit();
}

}  // namespace sideswipe::core
