#include "text_reader.h"

namespace groundhog::io::detail {
namespace {

// Grids beyond this many cells a side are refused as implausible (400 km at 0.4 m).
constexpr std::int64_t kMaxCellsPerSide = 1'000'000;

}  // namespace

const std::vector<std::string_view>& TextReader::next(const char* expected) {
  if (!lines_.next()) {
    throw InputError::at(source_, lines_.number(),
                         std::string("truncated: expected ") + expected + " but the file ends");
  }
  return lines_.words();
}

conditioning::Grid TextReader::grid() {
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
  return conditioning::Grid({x, y}, cell, static_cast<std::int32_t>(cols), static_cast<std::int32_t>(rows));
}

conditioning::CellIndex TextReader::cell(const std::vector<std::string_view>& words, std::size_t first,
                                         const conditioning::Grid& grid) const {
  const conditioning::CellIndex c{number<std::int32_t>(words[first], "cell x"),
                                  number<std::int32_t>(words[first + 1], "cell y")};
  if (!grid.contains(c)) {
    fail("cell (" + std::to_string(c.x) + ", " + std::to_string(c.y) + ") is outside the " +
         std::to_string(grid.cols()) + " x " + std::to_string(grid.rows()) + " grid");
  }
  return c;
}

conditioning::LayerKeying TextReader::keying() {
  const auto& words = next("the keying line");
  if (words.size() != 2 || words[0] != "keying")
    fail("expected 'keying hour_of_day' or 'keying weekday_hour'");
  if (words[1] == "hour_of_day") return conditioning::LayerKeying::kHourOfDay;
  if (words[1] == "weekday_hour") return conditioning::LayerKeying::kWeekdayHour;
  fail("unknown keying '" + std::string(words[1]) + "' (expected hour_of_day or weekday_hour)");
}

void TextReader::keying(conditioning::LayerKeying scenarios) {
  const conditioning::LayerKeying held = keying();
  if (held != scenarios) {
    fail(std::string("the memory is keyed ") + keying_name(held) +
         ", the scenario's conditioning.keying is " + keying_name(scenarios));
  }
}

int TextReader::layer(const std::vector<std::string_view>& words, conditioning::LayerKeying keying) {
  const bool by_weekday = keying == conditioning::LayerKeying::kWeekdayHour;
  expect_words(words, by_weekday ? 3 : 2, by_weekday ? "layer WEEKDAY HOUR" : "layer HOUR");
  Weekday weekday = Weekday::kMonday;
  if (by_weekday) {
    const std::optional<Weekday> parsed = parse_weekday(words[1]);
    if (!parsed) fail("unknown weekday '" + std::string(words[1]) + "' (expected Mon..Fri)");
    weekday = *parsed;
  }
  const int hour = number<int>(words.back(), "layer hour");
  if (hour < 0 || hour >= kHoursPerDay) fail("layer hour must be in 0..23, not " + std::to_string(hour));
  layer_ = conditioning::layer_index(keying, weekday, hour);
  if (!layers_.insert(*layer_).second) fail("layer appears twice");
  return *layer_;
}

std::string cell_words(conditioning::CellIndex cell) {
  return std::to_string(cell.x) + " " + std::to_string(cell.y);
}

std::string twice(conditioning::CellIndex cell, const char* where) {
  return "cell (" + std::to_string(cell.x) + ", " + std::to_string(cell.y) + ") appears twice" + where;
}

const char* keying_name(conditioning::LayerKeying keying) {
  return keying == conditioning::LayerKeying::kHourOfDay ? "hour_of_day" : "weekday_hour";
}

std::string layer_line(conditioning::LayerKeying keying, int layer) {
  std::string line = "layer ";
  if (keying == conditioning::LayerKeying::kWeekdayHour) {
    line += weekday_name(static_cast<Weekday>(layer / kHoursPerDay));
    line += ' ';
  }
  return line + std::to_string(layer % kHoursPerDay) + "\n";
}

void TextReader::end(const std::vector<std::string_view>& words, std::size_t read, const char* what) {
  expect_words(words, 2, (std::string("end ") + what).c_str());
  const auto count = number<std::int64_t>(words[1], "the end line's count");
  if (count < 0 || static_cast<std::size_t>(count) != read) {
    fail("the end line counts " + std::string(words[1]) + " but the file holds " + std::to_string(read));
  }
  if (lines_.next()) fail("text after the end line");
}

}  // namespace groundhog::io::detail
