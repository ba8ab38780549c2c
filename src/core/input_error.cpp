#include <groundhog/core/input_error.h>

namespace groundhog {

InputError InputError::at(const std::string& source, int line, const std::string& message) {
  if (line > 0) return InputError(source + ":" + std::to_string(line) + ": " + message);
  return InputError(source + ": " + message);
}

}  // namespace groundhog
