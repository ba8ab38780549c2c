#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace groundhog::io {

/// Writes a whole file so that a reader, or a crash at any moment, sees either the old file or the new one:
/// the bytes go to a temporary file beside it, are flushed to disk, and the temporary is renamed over the
/// target. Throws std::runtime_error naming the file when the system refuses.
void write_file_atomically(const std::filesystem::path& path, std::string_view content);

/// Reads a whole file; throws InputError naming it when it cannot be read.
std::string read_file(const std::filesystem::path& path);

}  // namespace groundhog::io
