// Atomic write by temporary file + rename (see atomic_file.h). rename(2) within one file system
// replaces the destination atomically; the temporary sits in the same folder to guarantee that.
#include "core/atomic_file.h"

#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <string>

#include "core/errors.h"

namespace sideswipe::core {
namespace {

std::filesystem::path TemporaryPathFor(const std::filesystem::path& path) {
  static std::atomic<unsigned> counter{0};
  const std::string name = "." + path.filename().string() + ".tmp-" + std::to_string(getpid()) +
                           "-" + std::to_string(counter++);
  return path.parent_path() / name;
}

/// Why the last write failed: the system's reason (no space left, read-only file system, ...).
std::string Reason() { return errno != 0 ? std::strerror(errno) : "unknown reason"; }

}  // namespace

void WriteFileAtomically(const std::filesystem::path& path,
                         const std::function<void(std::ostream&)>& write) {
  const std::filesystem::path temporary = TemporaryPathFor(path);
  auto remove_temporary = [&]() {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
  };
  try {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) {
      throw InputError(path.string() + ": cannot write (" + std::strerror(errno) + ")");
    }
    errno = 0;
    write(out);
    out.flush();
    if (!out) throw InputError(path.string() + ": write failed (" + Reason() + ")");
    out.close();
    if (out.fail()) throw InputError(path.string() + ": write failed on close (" + Reason() + ")");
    std::error_code ec;
    std::filesystem::rename(temporary, path, ec);
    if (ec) throw InputError(path.string() + ": cannot rename into place (" + ec.message() + ")");
  } catch (...) {
    remove_temporary();
    throw;
  }
}

void WriteFileAtomically(const std::filesystem::path& path, std::string_view contents) {
  WriteFileAtomically(path, [&](std::ostream& out) { out << contents; });
}

}  // namespace sideswipe::core
