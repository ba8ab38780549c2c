#pragma once

// Reading a run's output files back in tests.
#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace groundhog::testing {

/// A CSV row by column name.
using CsvRow = std::map<std::string, std::string>;

inline std::string slurp(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The width of a PNG file, from its header [px]; 0 for a file too short to be one.
inline std::uint32_t png_width(const std::filesystem::path& png) {
  const std::string bytes = slurp(png);
  if (bytes.size() < 24) return 0;
  std::uint32_t width = 0;
  for (std::size_t k = 16; k < 20; ++k) width = (width << 8) | static_cast<unsigned char>(bytes[k]);
  return width;
}

/// The rows of a CSV file with a header line (the outputs have no quoted fields).
inline std::vector<CsvRow> read_csv(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  std::stringstream h(line);
  for (std::string cell; std::getline(h, cell, ',');) header.push_back(cell);
  std::vector<CsvRow> rows;
  while (std::getline(in, line)) {
    CsvRow row;
    std::size_t start = 0;
    for (const std::string& name : header) {
      const std::size_t comma = std::min(line.find(',', start), line.size());
      row[name] = line.substr(start, comma - start);
      start = comma + 1;
    }
    rows.push_back(row);
  }
  return rows;
}

/// The conditioning grid of a saved memory, from its "grid X Y SIZE COLS ROWS" line.
struct GridLine {
  double origin_x = 0.0;
  double origin_y = 0.0;
  double cell_size = 0.0;  // 0 when the file has no grid line
};

inline GridLine read_grid_line(const std::filesystem::path& memory_file) {
  std::istringstream memory(slurp(memory_file));
  GridLine grid;
  for (std::string line; std::getline(memory, line);) {
    if (line.starts_with("grid "))
      std::istringstream(line.substr(5)) >> grid.origin_x >> grid.origin_y >> grid.cell_size;
  }
  return grid;
}

}  // namespace groundhog::testing
