#include <filesystem>
#include <fstream>
#include <sstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <groundhog/core/input_error.h>
#include <groundhog/io/atomic_file.h>
#include <groundhog/io/memory_file.h>

namespace groundhog::io {
namespace {

using conditioning::CellState;
using conditioning::EventType;
using conditioning::Grid;
using conditioning::LayerKeying;
using conditioning::Memory;

Memory sample_memory(LayerKeying keying) {
  Memory memory(Grid({-1.5, 0.25}, 0.4, 20, 12), keying);
  CellState hit;
  hit.v = 100.0 / 3.0;  // needs all 17 digits to read back exactly
  hit.add_entry(EventType::kHitRight);
  hit.add_entry(EventType::kHitRight);
  memory.store(memory.layer_of(Weekday::kTuesday, 12), {4, 5}, hit);
  CellState danger;
  danger.v = 40;
  danger.add_entry(EventType::kDanger);
  danger.add_entry(EventType::kHitLeft);
  memory.store(memory.layer_of(Weekday::kFriday, 8), {19, 11}, danger);
  memory.store(memory.layer_of(Weekday::kTuesday, 12), {0, 0}, danger);
  return memory;
}

// Saved, loaded and saved again, a memory gives the same bytes and the same values.
TEST(MemoryFile, RoundTripIsExact) {
  for (LayerKeying keying : {LayerKeying::kHourOfDay, LayerKeying::kWeekdayHour}) {
    const Memory memory = sample_memory(keying);
    const std::string text = format_memory(memory);
    const Memory loaded = parse_memory(text, "memory");
    EXPECT_EQ(loaded, memory);
    EXPECT_EQ(format_memory(loaded), text);
  }
}

// The text is the documented one: header, grid, keying, layers in order, cells row-major, end count.
TEST(MemoryFile, WritesTheDocumentedFormat) {
  const std::string text = format_memory(sample_memory(LayerKeying::kHourOfDay));
  EXPECT_EQ(text,
            "# groundhog conditioning memory: V per cell and hour layer (docs/memory-format.md)\n"
            "groundhog-memory 1\n"
            "grid -1.5 0.25 0.4 20 12\n"
            "keying hour_of_day\n"
            "layer 8\n"
            "cell 19 11 40 danger hit_left\n"
            "layer 12\n"
            "cell 0 0 40 danger hit_left\n"
            "cell 4 5 33.333333333333336 hit_right hit_right\n"
            "end 3\n");
}

// Weekday keying names the weekday of each layer.
TEST(MemoryFile, WeekdayLayersNameTheirDay) {
  const std::string text = format_memory(sample_memory(LayerKeying::kWeekdayHour));
  EXPECT_THAT(text, ::testing::HasSubstr("layer Tue 12\n"));
  EXPECT_THAT(text, ::testing::HasSubstr("layer Fri 8\n"));
}

// An empty memory is a valid file.
TEST(MemoryFile, EmptyMemoryRoundTrips) {
  const Memory memory(Grid({0, 0}, 0.4, 3, 3), LayerKeying::kHourOfDay);
  EXPECT_EQ(parse_memory(format_memory(memory), "m"), memory);
}

// Every file in tests/data/memory_invalid is refused with the message its first line names.
TEST(MemoryFile, RefusesEachCorruptFileWithItsOwnMessage) {
  const std::filesystem::path dir = std::filesystem::path(GROUNDHOG_TEST_DATA_DIR) / "memory_invalid";
  int checked = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    SCOPED_TRACE(entry.path().filename().string());
    const std::string text = read_file(entry.path());
    const std::string first_line = text.substr(0, text.find('\n'));
    ASSERT_TRUE(first_line.starts_with("# error: ")) << "the file must name its expected error";
    const std::string expected = first_line.substr(9);
    try {
      parse_memory(text, "memory");
      ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()), expected);
    }
    ++checked;
  }
  EXPECT_GE(checked, 15);
}

// An empty file is truncated before its header.
TEST(MemoryFile, RefusesAnEmptyFile) {
  try {
    parse_memory("", "memory");
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "memory: truncated: expected the header but the file ends");
  }
}

// Loading a file that does not exist names the file.
TEST(MemoryFile, MissingFileIsAnInputError) {
  try {
    load_memory("no/such/memory.txt");
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), ::testing::StartsWith("no/such/memory.txt: cannot open"));
  }
}

// save_memory then load_memory through a real file.
TEST(MemoryFile, SavesAndLoadsFiles) {
  const std::filesystem::path path =
      std::filesystem::path(::testing::TempDir()) / "groundhog_memory_test.txt";
  const Memory memory = sample_memory(LayerKeying::kHourOfDay);
  save_memory(memory, path);
  EXPECT_EQ(load_memory(path), memory);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace groundhog::io
