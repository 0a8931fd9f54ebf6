// The single output file (see output_file.h).
#include "core/output_file.h"

#include <fcntl.h>
#include <stdio.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <utility>

#include "core/errors.h"

namespace sideswipe::core {

namespace fs = std::filesystem;

OutputFile::OutputFile(const fs::path& destination, OutputRequest request)
    : destination_(NormalOutputPath(destination)), request_(std::move(request)) {
  CheckFilePlace(destination_, request_);
  created_ = CreateParents(destination_);
  try {
    lock_ = std::make_unique<OutputLock>(destination_);
    RemoveStaleOutputScratch(destination_.parent_path());
    CheckFilePlace(destination_, request_);  // again, now that no other run can write it
    partial_ = lock_->ScratchPath("part" + destination_.extension().string());
  } catch (...) {
    lock_.reset();
    RemoveIfEmpty(created_);
    throw;
  }
}

OutputFile::~OutputFile() {
  if (committed_) return;
  std::error_code ignored;
  fs::remove(partial_, ignored);
  lock_.reset();
  RemoveIfEmpty(created_);
}

void OutputFile::Commit() {
  if (committed_) return;
  std::error_code ec;
  if (!fs::is_regular_file(partial_, ec)) {
    throw InputError(destination_.string() + ": nothing was written");
  }
  const unsigned flags = request_.force ? 0u : RENAME_NOREPLACE;
  if (renameat2(AT_FDCWD, partial_.c_str(), AT_FDCWD, destination_.c_str(), flags) != 0) {
    const int error = errno;
    if (error == EEXIST) {
      throw InputError("--out", "\"" + destination_.string() + "\"",
                       "a file that does not exist yet (one appeared during the run; --force "
                       "replaces it)");
    }
    if ((error == EINVAL || error == ENOSYS) && flags != 0 && !fs::exists(destination_, ec) &&
        rename(partial_.c_str(), destination_.c_str()) == 0) {
      committed_ = true;  // a file system without RENAME_NOREPLACE: checked, then renamed
      return;
    }
    throw InputError(destination_.string() + ": cannot move the new file into place (" +
                     std::strerror(error) + ")");
  }
  committed_ = true;
}

void OutputFile::Write(std::string_view contents) {
  {
    std::ofstream out(partial_, std::ios::binary | std::ios::trunc);
    if (!out) {
      throw InputError(destination_.string() + ": cannot write (" + std::strerror(errno) + ")");
    }
    out << contents;
    out.flush();
    if (!out) {
      throw InputError(destination_.string() + ": write failed (" + std::strerror(errno) + ")");
    }
  }
}

}  // namespace sideswipe::core
