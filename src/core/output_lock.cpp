// The output lock and scratch names (see output_lock.h).
#include "core/output_lock.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <optional>

#include "core/errors.h"

namespace sideswipe::core {
namespace {

namespace fs = std::filesystem;

constexpr const char* kPrefix = ".sideswipe-";
constexpr std::size_t kPrefixLength = 11;  // strlen(kPrefix)
constexpr std::size_t kHashDigits = 16;

/// 64-bit FNV-1a of `text`, as 16 hex digits (stable across builds, unlike std::hash).
std::string NameHash(const std::string& text) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char digits[kHashDigits + 1];
  std::snprintf(digits, sizeof digits, "%016llx", static_cast<unsigned long long>(h));
  return digits;
}

bool IsHex(const std::string& s) {
  return s.size() == kHashDigits && s.find_first_not_of("0123456789abcdef") == std::string::npos;
}

bool IsDigits(const std::string& s) {
  return !s.empty() && s.find_first_not_of("0123456789") == std::string::npos;
}

/// The process id of a scratch name ".sideswipe-<h>-<pid>-<n>.<kind>", nothing for other names.
std::optional<pid_t> ScratchOwner(const std::string& name) {
  if (name.rfind(kPrefix, 0) != 0) return std::nullopt;
  const std::string rest = name.substr(kPrefixLength);
  if (rest.size() < kHashDigits + 5 || !IsHex(rest.substr(0, kHashDigits))) return std::nullopt;
  if (rest[kHashDigits] != '-') return std::nullopt;
  const std::string tail = rest.substr(kHashDigits + 1);
  const std::size_t dash = tail.find('-');
  const std::size_t dot = tail.find('.');
  if (dash == std::string::npos || dot == std::string::npos || dot < dash) return std::nullopt;
  const std::string pid = tail.substr(0, dash);
  if (!IsDigits(pid) || !IsDigits(tail.substr(dash + 1, dot - dash - 1))) return std::nullopt;
  if (pid.size() > 9) return std::nullopt;
  return static_cast<pid_t>(std::stol(pid));
}

bool IsLockName(const std::string& name) {
  return name.size() == kPrefixLength + kHashDigits + 5 && name.rfind(kPrefix, 0) == 0 &&
         IsHex(name.substr(kPrefixLength, kHashDigits)) &&
         name.compare(kPrefixLength + kHashDigits, 5, ".lock") == 0;
}

bool SameFile(int fd, const fs::path& path) {
  struct stat open_file {
  }, named{};
  return fstat(fd, &open_file) == 0 && stat(path.c_str(), &named) == 0 &&
         open_file.st_ino == named.st_ino && open_file.st_dev == named.st_dev;
}

std::string HolderOf(int fd) {
  char text[32] = {};
  const ssize_t n = pread(fd, text, sizeof text - 1, 0);
  return n > 0 ? std::string(text, static_cast<std::size_t>(n)) : std::string("unknown");
}

/// Removes the lock file `path` when nobody holds it.
void RemoveUnheldLock(const fs::path& path) {
  const int fd = open(path.c_str(), O_RDWR | O_CLOEXEC);
  if (fd < 0) return;
  if (flock(fd, LOCK_EX | LOCK_NB) == 0 && SameFile(fd, path)) unlink(path.c_str());
  close(fd);
}

}  // namespace

OutputLock::OutputLock(const fs::path& destination) : destination_(destination) {
  const fs::path parent = destination_.parent_path();
  lock_path_ = parent / (kPrefix + NameHash(destination_.filename().string()) + ".lock");
  // The lock file may be unlinked by its holder as it finishes: a lock taken on an unlinked file
  // protects nothing, so the name is checked to still be the locked file, else tried again.
  for (int attempt = 0; attempt < 20 && fd_ < 0; ++attempt) {
    const int fd = open(lock_path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0) {
      throw InputError(parent.string() + ": cannot write in this folder (" + std::strerror(errno) +
                       ")");
    }
    if (flock(fd, LOCK_EX | LOCK_NB) != 0) {
      const std::string holder = HolderOf(fd);
      close(fd);
      throw InputError(destination_.string() + ": in use by another sideswipe run (process " +
                       holder + "); wait for it to finish or choose another --out");
    }
    if (!SameFile(fd, lock_path_)) {
      close(fd);
      continue;
    }
    const std::string pid = std::to_string(getpid());
    if (ftruncate(fd, 0) != 0 || pwrite(fd, pid.data(), pid.size(), 0) < 0) {
      const std::string why = std::strerror(errno);
      close(fd);
      throw InputError(parent.string() + ": cannot write in this folder (" + why + ")");
    }
    fd_ = fd;
  }
  if (fd_ < 0) throw InputError(destination_.string() + ": its lock file keeps changing");
}

OutputLock::~OutputLock() {
  if (fd_ < 0) return;
  unlink(lock_path_.c_str());  // still held: nobody can have locked this file meanwhile
  close(fd_);
}

fs::path OutputLock::ScratchPath(const std::string& kind) const {
  static std::atomic<unsigned> counter{0};
  return destination_.parent_path() /
         (kPrefix + NameHash(destination_.filename().string()) + "-" + std::to_string(getpid()) +
          "-" + std::to_string(counter++) + "." + kind);
}

bool IsOutputScratchName(const std::string& name) {
  return IsLockName(name) || ScratchOwner(name).has_value();
}

void RemoveStaleOutputScratch(const fs::path& folder) {
  std::error_code ec;
  for (const fs::directory_entry& entry : fs::directory_iterator(folder, ec)) {
    const std::string name = entry.path().filename().string();
    if (IsLockName(name)) {
      RemoveUnheldLock(entry.path());
      continue;
    }
    const std::optional<pid_t> pid = ScratchOwner(name);
    if (!pid || *pid <= 0 || *pid == getpid()) continue;
    if (kill(*pid, 0) == 0 || errno != ESRCH) continue;  // still running (or not ours to judge)
    std::error_code ignored;
    fs::remove_all(entry.path(), ignored);
  }
}

}  // namespace sideswipe::core
