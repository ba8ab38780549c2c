#pragma once

// The message a file of tests/data/invalid expects, as its first line gives it.
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>

namespace groundhog::testing {

/// The first line of "# error: MESSAGE" with every $FILE in MESSAGE replaced by the file's path, or nothing
/// when the line is not of that form.
inline std::optional<std::string> expected_error(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  const std::string marker = "# error: ";
  if (!line.starts_with(marker + "$FILE")) return std::nullopt;
  std::string message = line.substr(marker.size());
  const std::string path = file.string();
  for (std::size_t at = message.find("$FILE"); at != std::string::npos;
       at = message.find("$FILE", at + path.size()))
    message.replace(at, 5, path);
  return message;
}

}  // namespace groundhog::testing
