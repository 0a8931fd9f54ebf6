// Errors that reach the user. InputError: a file, key or value is wrong (exit code 2); its message
// names the file, the key or column, the value and what was expected. ModelError: a run could not
// go on (non-finite state, no bracket for a solver); its message names the time and quantity.
#pragma once

#include <stdexcept>
#include <string>

namespace sideswipe::core {

class InputError : public std::runtime_error {
 public:
  /// `where` is "file: key" or "file:line: column"; `value` as the user wrote it.
  InputError(const std::string& where, const std::string& value, const std::string& expected)
      : std::runtime_error(where + ": got " + value + ", expected " + expected) {}
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

class ModelError : public std::runtime_error {
 public:
  explicit ModelError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace sideswipe::core
