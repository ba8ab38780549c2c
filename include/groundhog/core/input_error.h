#pragma once

#include <memory>
#include <stdexcept>
#include <string>

namespace groundhog {

/// Bad input: a file, a key or a value that the user must fix. The message names where the problem is
/// ("file:line:column: key: what is wrong") and is meant to be printed as it is.
class InputError : public std::runtime_error {
 public:
  /// Where in a document a problem lies when an override, not the file, gave that part of it, so that a
  /// caller that made the override can tell it at its own source.
  struct Given {
    std::string by;            ///< the override's label, as it was given ("--set a.b=1")
    std::string path;          ///< the dotted path of the key or value at fault ("a.b")
    bool unknown_key = false;  ///< the problem is that the document knows no key `path`
  };

  /// The message's control bytes but line breaks and tabs are written \xNN: a NUL or an escape read from a
  /// bad file would cut the message short or reach the terminal.
  explicit InputError(const std::string& message) : std::runtime_error(printable(message)) {}
  InputError(const std::string& message, Given given)
      : std::runtime_error(printable(message)), given_(std::make_shared<const Given>(std::move(given))) {}

  /// "source:line: message", or "source: message" when line is 0.
  static InputError at(const std::string& source, int line, const std::string& message);

  /// The override that gave the part of the document at fault, or null when the file did.
  const Given* given() const { return given_.get(); }

 private:
  static std::string printable(const std::string& message);

  std::shared_ptr<const Given> given_;  // shared, so that copies cannot throw
};

}  // namespace groundhog
