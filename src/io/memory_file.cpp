#include <charconv>
#include <cmath>
#include <optional>
#include <vector>

#include <groundhog/core/input_error.h>
#include <groundhog/io/atomic_file.h>
#include <groundhog/io/memory_file.h>
#include <groundhog/io/text_format.h>

#include "model_formats.h"
#include "text_reader.h"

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

class Parser {
 public:
  Parser(std::string_view text, const std::string& source) : in_(text, source) {}

  Memory parse() {
    expect_header();
    const Grid grid = in_.grid();
    const LayerKeying keying = in_.keying();
    Memory memory(grid, keying);
    parse_body(memory);
    return memory;
  }

 private:
  [[noreturn]] void fail(const std::string& message) const { in_.fail(message); }
  const std::vector<std::string_view>& next(const char* expected) { return in_.next(expected); }
  template <typename T>
  T number(std::string_view word, const char* what) const {
    return in_.number<T>(word, what);
  }
  void expect_words(const std::vector<std::string_view>& words, std::size_t count, const char* form) const {
    in_.expect_words(words, count, form);
  }

  void expect_header() {
    const auto& words = next("the header");
    if (words.size() != 2 || words[0] != kMagic) {
      if (!words.empty() && words[0] == kModelMagic) {
        fail("this is a memory of model " + std::string(words.size() > 1 ? words[1] : "?") +
             ", not of the thesis's rescorla_wagner");
      }
      fail("not a groundhog memory file: the first line must be '" + std::string(kMagic) + " " +
           std::to_string(kMemoryFormatVersion) + "'");
    }
    const int version = number<int>(words[1], "the format version");
    if (version != kMemoryFormatVersion) {
      fail("unsupported memory format version " + std::to_string(version) + " (this build reads version " +
           std::to_string(kMemoryFormatVersion) + ")");
    }
  }

  void parse_cell(Memory& memory, int layer, const std::vector<std::string_view>& words) const {
    if (words.size() < 5) fail("expected 'cell X Y V EVENT...' with at least one event");
    const CellIndex cell = in_.cell(words, 1, memory.grid());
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
    memory.store(layer, cell, state);
  }

  void parse_body(Memory& memory) {
    std::size_t cells = 0;
    while (true) {
      const auto& words = next("'end'");
      if (words[0] == "layer") {
        in_.layer(words, memory.keying());
      } else if (words[0] == "cell") {
        parse_cell(memory, in_.current_layer("cell"), words);
        ++cells;
      } else if (words[0] == "end") {
        expect_words(words, 2, "end CELL_COUNT");
        const auto count = number<std::int64_t>(words[1], "cell count");
        if (count < 0 || static_cast<std::size_t>(count) != cells) {
          fail("the end line counts " + std::string(words[1]) + " cells but the file holds " +
               std::to_string(cells));
        }
        if (in_.more()) fail("text after the end line");
        return;
      } else {
        fail("unknown line '" + std::string(words[0]) + "' (expected layer, cell or end)");
      }
    }
  }

  detail::TextReader in_;
};

}  // namespace

std::string format_memory(const Memory& memory) {
  const Grid& grid = memory.grid();
  std::string out;
  out += "# groundhog conditioning memory: V per cell and hour layer (docs/memory-format.md)\n";
  out += std::string(kMagic) + " " + std::to_string(kMemoryFormatVersion) + "\n";
  out += detail::grid_line(grid);
  out += "keying " + std::string(detail::keying_name(memory.keying())) + "\n";
  std::size_t cells = 0;
  for (int layer = 0; layer < memory.layer_count(); ++layer) {
    const auto sorted = memory.sorted_cells(layer);
    if (sorted.empty()) continue;
    out += detail::layer_line(memory.keying(), layer);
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
