// See toml_file.h.
#include "core/toml_file.h"

#include <filesystem>
#include <sstream>
#include <system_error>

#include "core/errors.h"

namespace sideswipe::core {

toml::table ParseTomlFile(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw InputError(path + ": file not found or not a regular file");
  }
  try {
    return toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    std::ostringstream out;
    out << path << ":" << e.source().begin.line << ":" << e.source().begin.column
        << ": TOML syntax error: " << e.description();
    throw InputError(out.str());
  }
}

}  // namespace sideswipe::core
