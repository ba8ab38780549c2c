#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include <groundhog/conditioning/memory.h>

namespace groundhog::io {

/// The version of the memory text format that this build writes and reads (docs/memory-format.md).
inline constexpr int kMemoryFormatVersion = 1;
/// The first word of every other model's file, followed by the model's name and its format's version
/// (io/model_file.h); the thesis rule's file begins "groundhog-memory 1" and names no model.
inline constexpr std::string_view kModelMagic = "groundhog-model";

/// The memory as text: a header, the grid, the keying, then a section per non-empty layer with one line a
/// cell (row-major), and an end line with the cell count. Doubles are written in their shortest exact form,
/// so that save, load and save again gives the same bytes.
std::string format_memory(const conditioning::Memory& memory);

/// Reads a memory written by format_memory. Everything is checked; a problem throws InputError
/// "source:line: what is wrong", and nothing half-read is returned.
conditioning::Memory parse_memory(std::string_view text, const std::string& source);

/// format_memory written atomically to a file.
void save_memory(const conditioning::Memory& memory, const std::filesystem::path& path);
/// parse_memory of a file; a missing or unreadable file is an InputError too.
conditioning::Memory load_memory(const std::filesystem::path& path);

}  // namespace groundhog::io
