#pragma once

#include <cstddef>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include <groundhog/conditioning/conditioning_config.h>
#include <groundhog/conditioning/grid.h>
#include <groundhog/core/input_error.h>
#include <groundhog/io/text_format.h>

namespace groundhog::io::detail {

/// Reads a line-based text format word by word, every problem an InputError "source:line: what".
class TextReader {
 public:
  TextReader(std::string_view text, const std::string& source) : lines_(text), source_(source) {}

  [[noreturn]] void fail(const std::string& message) const {
    throw InputError::at(source_, lines_.number(), message);
  }

  /// The next line that is not blank or a comment, split into words; fails at the end of the text.
  const std::vector<std::string_view>& next(const char* expected);
  /// The number of the line read last.
  int line() const { return lines_.number(); }
  /// Whether anything but blanks and comments is left.
  bool more() { return lines_.next(); }

  template <typename T>
  T number(std::string_view word, const std::string& what) const {
    return read_number<T>(word, what, [this](const std::string& message) { fail(message); });
  }

  void expect_words(const std::vector<std::string_view>& words, std::size_t count, const char* form) const {
    if (words.size() != count) fail(std::string("expected '") + form + "'");
  }

  /// "grid ORIGIN_X ORIGIN_Y CELL_SIZE COLS ROWS".
  conditioning::Grid grid();
  /// A cell's two indices from words[first], checked to lie on the grid.
  conditioning::CellIndex cell(const std::vector<std::string_view>& words, std::size_t first,
                               const conditioning::Grid& grid) const;
  /// "keying hour_of_day" or "keying weekday_hour".
  conditioning::LayerKeying keying();
  /// The keying line, which must be the scenario's.
  void keying(conditioning::LayerKeying scenarios);
  /// A "layer HOUR" line, or "layer WEEKDAY HOUR" under weekday keying: the layer as
  /// weekday * 24 + hour (the hour alone under hour keying). It becomes the current layer; a layer given
  /// twice in one text fails.
  int layer(const std::vector<std::string_view>& words, conditioning::LayerKeying keying);
  /// The layer of the last layer line, for a `line` ("cell", "cue") that belongs to one; fails before any.
  int current_layer(const char* line) const {
    if (!layer_) fail(std::string("a ") + line + " line before any layer line");
    return *layer_;
  }
  /// "end COUNT", checked against what was read, and nothing after it.
  void end(const std::vector<std::string_view>& words, std::size_t read, const char* what);

 private:
  LineReader lines_;
  const std::string& source_;
  std::optional<int> layer_;  // the current layer
  std::set<int> layers_;      // those given so far
};

/// "X Y", a cell as the memory files write it.
std::string cell_words(conditioning::CellIndex cell);
/// "cell (X, Y) appears twice" and where.
std::string twice(conditioning::CellIndex cell, const char* where = "");

/// "hour_of_day", "weekday_hour".
const char* keying_name(conditioning::LayerKeying keying);
/// "layer 8\n", or "layer Tue 8\n" under weekday keying, of a layer numbered as TextReader::layer's.
std::string layer_line(conditioning::LayerKeying keying, int layer);

}  // namespace groundhog::io::detail
