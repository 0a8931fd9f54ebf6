// printf-style formatting into a std::string, for reports, tables and messages.
#pragma once

#include <string>

namespace sideswipe::core {

/// `format` filled with the arguments as std::snprintf would, of any length.
std::string Format(const char* format, ...) __attribute__((format(printf, 1, 2)));

}  // namespace sideswipe::core
