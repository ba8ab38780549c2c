#include <algorithm>

#include <groundhog/core/input_error.h>

namespace groundhog {

std::string InputError::printable(const std::string& message) {
  const auto control = [](unsigned char c) { return (c < 0x20 && c != '\n' && c != '\t') || c == 0x7f; };
  if (std::none_of(message.begin(), message.end(), control)) return message;
  std::string out;
  for (const char c : message) {
    if (!control(static_cast<unsigned char>(c))) {
      out += c;
      continue;
    }
    static constexpr char kHex[] = "0123456789abcdef";
    const auto byte = static_cast<unsigned char>(c);
    out += "\\x";
    out += kHex[byte >> 4];
    out += kHex[byte & 15];
  }
  return out;
}

InputError InputError::at(const std::string& source, int line, const std::string& message) {
  if (line > 0) return InputError(source + ":" + std::to_string(line) + ": " + message);
  return InputError(source + ": " + message);
}

}  // namespace groundhog
