#include <charconv>
#include <cmath>
#include <optional>
#include <set>
#include <vector>

#include <groundhog/core/input_error.h>
#include <groundhog/io/atomic_file.h>
#include <groundhog/io/memory_file.h>
#include <groundhog/io/text_format.h>

namespace groundhog::io {
namespace {

using conditioning::CellIndex;
using conditioning::CellState;
using conditioning::EventType;
using conditioning::Grid;
using conditioning::LayerKeying;
using conditioning::Memory;

constexpr std::string_view kMagic = "groundhog-memory";
constexpr double kVMin = 0.0;
constexpr double kVMax = 100.0;
// Grids beyond this many cells a side are refused as implausible (400 km at 0.4 m).
constexpr std::int64_t kMaxCellsPerSide = 1'000'000;

std::string_view keying_name(LayerKeying keying) {
  return keying == LayerKeying::kHourOfDay ? "hour_of_day" : "weekday_hour";
}

void append_layer_header(std::string& out, const Memory& memory, int layer) {
  out += "layer ";
  if (memory.keying() == LayerKeying::kWeekdayHour) {
    out += weekday_name(memory.weekday_of_layer(layer));
    out += ' ';
  }
  out += std::to_string(memory.hour_of_layer(layer));
  out += '\n';
}

class Parser {
 public:
  Parser(std::string_view text, const std::string& source) : lines_(text), source_(source) {}

  Memory parse() {
    expect_header();
    const Grid grid = parse_grid();
    const LayerKeying keying = parse_keying();
    Memory memory(grid, keying);
    parse_body(memory);
    return memory;
  }

 private:
  [[noreturn]] void fail(const std::string& message) const {
    throw InputError::at(source_, lines_.number(), message);
  }

  // The next line that is not blank or a comment, split into words; fails at the end of the text.
  const std::vector<std::string_view>& next(const char* expected) {
    if (!lines_.next()) {
      throw InputError::at(source_, lines_.number(),
                           std::string("truncated: expected ") + expected + " but the file ends");
    }
    return lines_.words();
  }

  template <typename T>
  T number(std::string_view word, const char* what) const {
    const std::optional<T> value = parse_number<T>(word);
    if (!value) fail(std::string(what) + " is not a number: '" + std::string(word) + "'");
    if constexpr (std::is_floating_point_v<T>) {
      if (!std::isfinite(*value)) fail(std::string(what) + " must be finite, not " + std::string(word));
    }
    return *value;
  }

  void expect_words(const std::vector<std::string_view>& words, std::size_t count, const char* form) const {
    if (words.size() != count) fail(std::string("expected '") + form + "'");
  }

  void expect_header() {
    const auto& words = next("the header");
    if (words.size() != 2 || words[0] != kMagic) {
      fail("not a groundhog memory file: the first line must be '" + std::string(kMagic) + " " +
           std::to_string(kMemoryFormatVersion) + "'");
    }
    const int version = number<int>(words[1], "the format version");
    if (version != kMemoryFormatVersion) {
      fail("unsupported memory format version " + std::to_string(version) + " (this build reads version " +
           std::to_string(kMemoryFormatVersion) + ")");
    }
  }

  Grid parse_grid() {
    const auto& words = next("the grid line");
    if (words.empty() || words[0] != "grid")
      fail("expected the grid line 'grid ORIGIN_X ORIGIN_Y CELL_SIZE COLS ROWS'");
    expect_words(words, 6, "grid ORIGIN_X ORIGIN_Y CELL_SIZE COLS ROWS");
    const double x = number<double>(words[1], "grid origin x");
    const double y = number<double>(words[2], "grid origin y");
    const double cell = number<double>(words[3], "grid cell size");
    const std::int64_t cols = number<std::int64_t>(words[4], "grid columns");
    const std::int64_t rows = number<std::int64_t>(words[5], "grid rows");
    if (!(cell > 0.0)) fail("grid cell size must be > 0");
    if (cols < 1 || rows < 1 || cols > kMaxCellsPerSide || rows > kMaxCellsPerSide)
      fail("grid columns and rows must be in 1.." + std::to_string(kMaxCellsPerSide));
    return Grid({x, y}, cell, static_cast<std::int32_t>(cols), static_cast<std::int32_t>(rows));
  }

  LayerKeying parse_keying() {
    const auto& words = next("the keying line");
    if (words.size() != 2 || words[0] != "keying")
      fail("expected 'keying hour_of_day' or 'keying weekday_hour'");
    if (words[1] == "hour_of_day") return LayerKeying::kHourOfDay;
    if (words[1] == "weekday_hour") return LayerKeying::kWeekdayHour;
    fail("unknown keying '" + std::string(words[1]) + "' (expected hour_of_day or weekday_hour)");
  }

  int parse_layer(const Memory& memory, const std::vector<std::string_view>& words) const {
    const bool by_weekday = memory.keying() == LayerKeying::kWeekdayHour;
    expect_words(words, by_weekday ? 3 : 2, by_weekday ? "layer WEEKDAY HOUR" : "layer HOUR");
    Weekday weekday = Weekday::kMonday;
    if (by_weekday) {
      const std::optional<Weekday> parsed = parse_weekday(words[1]);
      if (!parsed) fail("unknown weekday '" + std::string(words[1]) + "' (expected Mon..Fri)");
      weekday = *parsed;
    }
    const int hour = number<int>(words.back(), "layer hour");
    if (hour < 0 || hour >= kHoursPerDay) fail("layer hour must be in 0..23, not " + std::to_string(hour));
    return memory.layer_of(weekday, hour);
  }

  void parse_cell(Memory& memory, int layer, const std::vector<std::string_view>& words) const {
    if (words.size() < 5) fail("expected 'cell X Y V EVENT...' with at least one event");
    const CellIndex cell{number<std::int32_t>(words[1], "cell x"), number<std::int32_t>(words[2], "cell y")};
    if (!memory.grid().contains(cell)) {
      fail("cell (" + std::to_string(cell.x) + ", " + std::to_string(cell.y) + ") is outside the " +
           std::to_string(memory.grid().cols()) + " x " + std::to_string(memory.grid().rows()) + " grid");
    }
    const double v = number<double>(words[3], "V");
    if (v < kVMin || v > kVMax) fail("V must be in 0..100, not " + std::string(words[3]));
    if (memory.find(layer, cell) != nullptr) {
      fail("cell (" + std::to_string(cell.x) + ", " + std::to_string(cell.y) +
           ") appears twice in this layer");
    }
    CellState state;
    state.v = v;
    for (std::size_t i = 4; i < words.size(); ++i) {
      const std::optional<EventType> type = conditioning::parse_event_name(words[i]);
      if (!type) fail("unknown event '" + std::string(words[i]) + "'");
      if (state.count_of(*type) >= 2) fail("event " + std::string(words[i]) + " is stored more than twice");
      state.add_entry(*type);
    }
    memory.touch(layer, cell) = state;
  }

  void parse_body(Memory& memory) {
    std::optional<int> layer;
    std::set<int> seen_layers;
    std::size_t cells = 0;
    while (true) {
      const auto& words = next("'end'");
      if (words[0] == "layer") {
        layer = parse_layer(memory, words);
        if (!seen_layers.insert(*layer).second) fail("layer appears twice");
      } else if (words[0] == "cell") {
        if (!layer) fail("a cell line before any layer line");
        parse_cell(memory, *layer, words);
        ++cells;
      } else if (words[0] == "end") {
        expect_words(words, 2, "end CELL_COUNT");
        const auto count = number<std::int64_t>(words[1], "cell count");
        if (count < 0 || static_cast<std::size_t>(count) != cells) {
          fail("the end line counts " + std::string(words[1]) + " cells but the file holds " +
               std::to_string(cells));
        }
        if (lines_.next()) fail("text after the end line");
        return;
      } else {
        fail("unknown line '" + std::string(words[0]) + "' (expected layer, cell or end)");
      }
    }
  }

  LineReader lines_;
  const std::string& source_;
};

}  // namespace

std::string format_memory(const Memory& memory) {
  const Grid& grid = memory.grid();
  std::string out;
  out += "# groundhog conditioning memory: V per cell and hour layer (docs/memory-format.md)\n";
  out += std::string(kMagic) + " " + std::to_string(kMemoryFormatVersion) + "\n";
  out += "grid " + format_number(grid.origin().x()) + " " + format_number(grid.origin().y()) + " " +
         format_number(grid.cell_size()) + " " + std::to_string(grid.cols()) + " " +
         std::to_string(grid.rows()) + "\n";
  out += "keying " + std::string(keying_name(memory.keying())) + "\n";
  std::size_t cells = 0;
  for (int layer = 0; layer < memory.layer_count(); ++layer) {
    const auto sorted = memory.sorted_cells(layer);
    if (sorted.empty()) continue;
    append_layer_header(out, memory, layer);
    for (const auto& [cell, state] : sorted) {
      out += "cell " + std::to_string(cell.x) + " " + std::to_string(cell.y) + " " + format_number(state->v);
      for (EventType type : state->entries()) {
        out += ' ';
        out += conditioning::event_name(type);
      }
      out += '\n';
    }
    cells += sorted.size();
  }
  out += "end " + std::to_string(cells) + "\n";
  return out;
}

Memory parse_memory(std::string_view text, const std::string& source) { return Parser(text, source).parse(); }

void save_memory(const Memory& memory, const std::filesystem::path& path) {
  write_file_atomically(path, format_memory(memory));
}

Memory load_memory(const std::filesystem::path& path) { return parse_memory(read_file(path), path.string()); }

}  // namespace groundhog::io
