#pragma once

#include <stdexcept>
#include <string>

namespace groundhog {

/// Bad input: a file, a key or a value that the user must fix. The message names where the problem is
/// ("file:line:column: key: what is wrong") and is meant to be printed as it is.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}

  /// "source:line: message", or "source: message" when line is 0.
  static InputError at(const std::string& source, int line, const std::string& message);
};

}  // namespace groundhog
