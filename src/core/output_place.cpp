// The output place checks (see output_place.h).
#include "core/output_place.h"

#include <climits>
#include <cstdlib>
#include <string>

#include "core/errors.h"

namespace sideswipe::core {
namespace {

namespace fs = std::filesystem;

/// `path` with its symbolic links resolved as far as it exists.
fs::path Resolved(const fs::path& path) {
  std::error_code ec;
  const fs::path r = fs::weakly_canonical(path, ec);
  return ec ? path : r;
}

/// Whether `folder` is `path` or one of its parents (both resolved).
bool Contains(const fs::path& folder, const fs::path& path) {
  const fs::path rel = path.lexically_relative(folder);
  return !rel.empty() && *rel.begin() != "..";
}

[[noreturn]] void Refuse(const fs::path& destination, const std::string& why) {
  throw InputError("--out", "\"" + destination.string() + "\"", why);
}

/// Refuses a name the file system cannot hold (found before the work, not at the final rename).
void RequireNamesFit(const fs::path& destination) {
  for (const fs::path& part : destination) {
    if (part.string().size() > NAME_MAX) {
      Refuse(destination, "names of at most " + std::to_string(NAME_MAX) + " bytes each (one is " +
                              std::to_string(part.string().size()) + ")");
    }
  }
}

}  // namespace

fs::path NormalOutputPath(const fs::path& path) {
  fs::path p = fs::absolute(path.empty() ? fs::path(".") : path).lexically_normal();
  if (p.filename().empty() && p.has_relative_path()) p = p.parent_path();
  return p;
}

void CheckFolderPlace(const fs::path& destination, const OutputRequest& request) {
  RequireNamesFit(destination);
  std::error_code ec;
  const fs::path out = Resolved(destination);
  if (fs::exists(destination, ec) && !fs::is_directory(destination, ec)) {
    Refuse(destination, "a folder (this is an existing file; give a new folder's name)");
  }
  if (!out.has_relative_path()) Refuse(destination, "a folder other than the root folder");
  if (const char* home = std::getenv("HOME"); home && *home && out == Resolved(home)) {
    Refuse(destination, "a folder other than the home folder (give a sub-folder, e.g. out/)");
  }
  if (Contains(out, Resolved(fs::current_path(ec)))) {
    Refuse(destination,
           "a folder other than the working folder or one of its parents (give a sub-folder, "
           "e.g. out/)");
  }
  for (const fs::path& input : request.inputs) {
    if (input.empty()) continue;
    const fs::path in = Resolved(fs::absolute(input));
    if (Contains(out, in)) {
      Refuse(destination, "a folder that holds none of the inputs (it holds " + input.string() +
                              ", which " + request.command + " reads)");
    }
  }
}

void CheckFilePlace(const fs::path& destination, const OutputRequest& request) {
  RequireNamesFit(destination);
  std::error_code ec;
  if (fs::is_directory(destination, ec)) Refuse(destination, "a file name (this is a folder)");
  const fs::path out = Resolved(destination);
  for (const fs::path& input : request.inputs) {
    if (!input.empty() && Resolved(fs::absolute(input)) == out) {
      Refuse(destination,
             "a file other than the inputs (" + request.command + " reads " + input.string() + ")");
    }
  }
  if (fs::exists(destination, ec) && !fs::is_regular_file(destination, ec)) {
    Refuse(destination, "a regular file (this is a device, pipe or socket)");
  }
  if (fs::exists(destination, ec) && !request.force) {
    Refuse(destination, "a file that does not exist yet (it does; --force replaces it)");
  }
}

CreatedFolders CreateParents(const fs::path& destination) {
  CreatedFolders created;
  std::error_code ec;
  for (fs::path p = destination.parent_path(); !p.empty() && !fs::exists(p, ec);
       p = p.parent_path()) {
    created.push_back(p);
    if (p == p.parent_path()) break;
  }
  fs::create_directories(destination.parent_path(), ec);
  if (ec || !fs::is_directory(destination.parent_path())) {
    RemoveIfEmpty(created);
    throw InputError("--out", "\"" + destination.string() + "\"",
                     "a place where a folder can be created (" +
                         (ec ? ec.message() : std::string("a file is in the way")) + ")");
  }
  return created;
}

void RemoveIfEmpty(const CreatedFolders& created) {
  for (const fs::path& p : created) {
    std::error_code ignored;
    fs::remove(p, ignored);  // removes only an empty folder
  }
}

}  // namespace sideswipe::core
