#include <algorithm>
#include <cstdint>
#include <map>
#include <numeric>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include <groundhog/conditioning/cell_table.h>
#include <groundhog/conditioning/memory.h>

namespace groundhog::conditioning {
namespace {

// A state whose V and entries tell which key it was made for.
CellState state_for(CellTable::Key key) {
  CellState state;
  state.v = 0.5 * key;
  state.add_entry(static_cast<EventType>(key % kEventTypeCount));
  return state;
}

// Keys in a random order without repeats.
std::vector<CellTable::Key> shuffled_keys(std::size_t count, unsigned seed) {
  std::vector<CellTable::Key> keys(count);
  std::iota(keys.begin(), keys.end(), CellTable::Key{0});
  std::shuffle(keys.begin(), keys.end(), std::mt19937(seed));
  return keys;
}

// Twelve entries, every type twice in no particular order, come back in the order they went in.
TEST(CellState, KeepsTwelveEntriesInOrder) {
  const std::vector<EventType> order = {EventType::kDanger,     EventType::kHitLeft,  EventType::kApproached,
                                        EventType::kHitLeft,    EventType::kApproach, EventType::kHitRight,
                                        EventType::kDanger,     EventType::kHitFront, EventType::kApproach,
                                        EventType::kApproached, EventType::kHitRight, EventType::kHitFront};
  CellState state;
  for (EventType type : order) state.add_entry(type);
  const EntryList entries = state.entries();
  EXPECT_EQ(std::vector<EventType>(entries.begin(), entries.end()), order);
  for (EventType type : kAllEventTypes) EXPECT_EQ(state.count_of(type), 2);
  state.clear_entries();
  EXPECT_TRUE(state.entries().empty());
}

// The first type (code digit 1) and the last are told apart at every position.
TEST(CellState, TellsEntryListsApart) {
  CellState a;
  CellState b;
  a.add_entry(EventType::kHitLeft);
  a.add_entry(EventType::kDanger);
  b.add_entry(EventType::kDanger);
  b.add_entry(EventType::kHitLeft);
  EXPECT_FALSE(a == b);
  CellState c = a;
  EXPECT_TRUE(a == c);
  c.v = 1.0;
  EXPECT_FALSE(a == c);
  CellState empty;
  CellState one;
  one.add_entry(EventType::kHitLeft);
  EXPECT_FALSE(empty == one);
}

// A touched key is found with what was written to it; a key never touched is not.
TEST(CellTable, FindsWhatWasTouched) {
  CellTable table;
  EXPECT_EQ(table.find(7), nullptr);
  table.touch(7) = state_for(7);
  table.touch(0xFF'FFFE).v = 3.0;
  ASSERT_NE(table.find(7), nullptr);
  EXPECT_EQ(*table.find(7), state_for(7));
  EXPECT_EQ(table.find(0xFF'FFFE)->v, 3.0);
  EXPECT_EQ(table.find(8), nullptr);
  EXPECT_EQ(table.size(), 2u);
  // Touching again finds the same cell rather than adding one.
  EXPECT_EQ(table.touch(7), state_for(7));
  EXPECT_EQ(table.size(), 2u);
}

// Assigning a whole state through touch() keeps the cell under its key (the key shares the state's slot).
TEST(CellTable, AssigningAStateKeepsTheKey) {
  CellTable table;
  for (CellTable::Key key = 0; key < 50; ++key) table.touch(key * 977);
  for (CellTable::Key key = 0; key < 50; ++key) table.touch(key * 977) = state_for(key);
  for (CellTable::Key key = 0; key < 50; ++key) {
    ASSERT_NE(table.find(key * 977), nullptr) << key;
    EXPECT_EQ(*table.find(key * 977), state_for(key));
  }
}

// 200,000 keys in a random order: the table grows as it fills and every key keeps its state.
TEST(CellTable, GrowsKeepingEveryCell) {
  CellTable table;
  const std::vector<CellTable::Key> keys = shuffled_keys(200'000, 1);
  std::size_t grew = 0;
  for (CellTable::Key key : keys) {
    const std::size_t before = table.capacity();
    table.touch(key) = state_for(key);
    grew += table.capacity() != before ? 1 : 0;
  }
  EXPECT_GT(grew, 10u);
  EXPECT_EQ(table.size(), keys.size());
  for (CellTable::Key key : keys) {
    const CellState* state = table.find(key);
    ASSERT_NE(state, nullptr) << key;
    EXPECT_EQ(*state, state_for(key));
  }
  EXPECT_EQ(table.find(200'000), nullptr);
}

// A block of cells of a wide grid: keys a row's width apart, as the robot's paths leave them.
TEST(CellTable, HoldsBlocksOfCells) {
  CellTable table;
  constexpr CellTable::Key kCols = 2502;
  for (CellTable::Key y = 1000; y < 1100; ++y) {
    for (CellTable::Key x = 400; x < 500; ++x) table.touch(y * kCols + x) = state_for(y * kCols + x);
  }
  EXPECT_EQ(table.size(), 10'000u);
  for (CellTable::Key y = 1000; y < 1100; ++y) {
    for (CellTable::Key x = 400; x < 500; ++x)
      EXPECT_EQ(*table.find(y * kCols + x), state_for(y * kCols + x));
  }
  EXPECT_EQ(table.find(1000 * kCols + 399), nullptr);
}

// Erasing forgets only the key erased, whatever the others' slots, and a key erased can come back.
TEST(CellTable, EraseForgetsOneKey) {
  CellTable table;
  const std::vector<CellTable::Key> keys = shuffled_keys(20'000, 2);
  for (CellTable::Key key : keys) table.touch(key) = state_for(key);
  for (std::size_t i = 0; i < keys.size(); i += 2) EXPECT_TRUE(table.erase(keys[i]));
  EXPECT_FALSE(table.erase(keys[0]));
  EXPECT_FALSE(table.erase(123'456));
  EXPECT_EQ(table.size(), keys.size() / 2);
  for (std::size_t i = 0; i < keys.size(); ++i) {
    if (i % 2 == 0) {
      EXPECT_EQ(table.find(keys[i]), nullptr) << keys[i];
    } else {
      ASSERT_NE(table.find(keys[i]), nullptr) << keys[i];
      EXPECT_EQ(*table.find(keys[i]), state_for(keys[i]));
    }
  }
  EXPECT_TRUE(table.touch(keys[0]).entries().empty());
  EXPECT_EQ(table.size(), keys.size() / 2 + 1);
}

// Erasing every key leaves an empty table that still takes keys.
TEST(CellTable, EmptiesAndRefills) {
  CellTable table;
  for (CellTable::Key key = 0; key < 1000; ++key) table.touch(key);
  for (CellTable::Key key = 0; key < 1000; ++key) EXPECT_TRUE(table.erase(key));
  EXPECT_EQ(table.size(), 0u);
  int visited = 0;
  table.for_each([&](CellTable::Key, const CellState&) { ++visited; });
  EXPECT_EQ(visited, 0);
  table.touch(5).v = 1.0;
  EXPECT_EQ(table.find(5)->v, 1.0);
}

// Erasing gives the slots back: all of them once the table is empty, most once it is a tenth full.
TEST(CellTable, GivesSlotsBackAsItEmpties) {
  CellTable table;
  for (CellTable::Key key = 0; key < 10'000; ++key) table.touch(key * 7).v = key;
  const std::size_t full = table.allocated_bytes();
  for (CellTable::Key key = 1'000; key < 10'000; ++key) ASSERT_TRUE(table.erase(key * 7));
  EXPECT_LT(table.allocated_bytes(), full / 5);
  for (CellTable::Key key = 0; key < 1'000; ++key) ASSERT_EQ(table.find(key * 7)->v, key);
  for (CellTable::Key key = 0; key < 1'000; ++key) ASSERT_TRUE(table.erase(key * 7));
  EXPECT_EQ(table.allocated_bytes(), 0u);
}

// for_each visits every stored key once, with its state.
TEST(CellTable, VisitsEveryCellOnce) {
  CellTable table;
  const std::vector<CellTable::Key> keys = shuffled_keys(5'000, 3);
  for (CellTable::Key key : keys) table.touch(key * 3) = state_for(key * 3);
  std::map<CellTable::Key, int> seen;
  table.for_each([&](CellTable::Key key, const CellState& state) {
    ++seen[key];
    EXPECT_EQ(state, state_for(key));
  });
  EXPECT_EQ(seen.size(), keys.size());
  for (const auto& [key, times] : seen) EXPECT_EQ(times, 1) << key;
}

// Two tables with the same cells are equal whatever order the cells went in or left.
TEST(CellTable, EqualityIgnoresOrder) {
  CellTable a;
  CellTable b;
  const std::vector<CellTable::Key> keys = shuffled_keys(3'000, 4);
  for (CellTable::Key key : keys) a.touch(key) = state_for(key);
  for (auto it = keys.rbegin(); it != keys.rend(); ++it) b.touch(*it) = state_for(*it);
  b.touch(9'999);
  EXPECT_FALSE(a == b);
  b.erase(9'999);
  EXPECT_TRUE(a == b);
  b.touch(keys[0]).v += 1.0;
  EXPECT_FALSE(a == b);
}

// Cells come out in row-major order whatever order they went in: the same list for two insertion orders.
TEST(Memory, SortedCellsDoNotDependOnInsertionOrder) {
  const Grid grid({0.0, 0.0}, 0.4, 300, 200);
  Memory forward(grid, LayerKeying::kHourOfDay);
  Memory backward(grid, LayerKeying::kHourOfDay);
  std::vector<CellIndex> cells;
  std::mt19937 rng(5);
  std::uniform_int_distribution<std::int32_t> x(0, 299), y(0, 199);
  for (int i = 0; i < 4'000; ++i) cells.push_back({x(rng), y(rng)});
  for (const CellIndex& cell : cells) forward.store(7, cell, CellState(cell.x + 1000.0 * cell.y));
  for (auto it = cells.rbegin(); it != cells.rend(); ++it)
    backward.store(7, *it, CellState(it->x + 1000.0 * it->y));
  const auto a = forward.sorted_cells(7);
  const auto b = backward.sorted_cells(7);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].first, b[i].first);
    EXPECT_EQ(*a[i].second, *b[i].second);
    if (i > 0) {
      EXPECT_TRUE(a[i - 1].first < a[i].first);
    }
  }
  EXPECT_TRUE(forward == backward);
}

// A grid of more cells than a table's key tells apart (a million a side) keeps cells at both ends, in order.
TEST(Memory, HoldsCellsOfFarPages) {
  const Grid grid({0.0, 0.0}, 0.4, 1'000'000, 1'000'000);
  Memory memory(grid, LayerKeying::kWeekdayHour);
  const CellIndex first{0, 0};
  const CellIndex last{999'999, 999'999};
  const CellIndex middle{967'296, 4'294};  // linear index 2^32: page 256's first cell
  memory.store(100, last, CellState(3.0));
  memory.store(100, first, CellState(1.0));
  memory.store(100, middle, CellState(2.0));
  EXPECT_EQ(memory.cell_count(100), 3u);
  EXPECT_EQ(memory.cell_count(99), 0u);
  EXPECT_EQ(memory.v(100, last), 3.0);
  EXPECT_EQ(memory.v(99, last), 0.0);
  // The same key as `last`, another page: not the same cell.
  const std::int64_t alias = grid.linear(last) - (std::int64_t{1} << 32);
  EXPECT_EQ(memory.find(100, grid.from_linear(alias)), nullptr);
  const auto sorted = memory.sorted_cells(100);
  ASSERT_EQ(sorted.size(), 3u);
  EXPECT_EQ(sorted[0].first, first);
  EXPECT_EQ(sorted[1].first, middle);
  EXPECT_EQ(sorted[2].first, last);
  std::vector<CellIndex> visited;
  memory.for_each_cell(100, [&](CellIndex cell, const CellState&) { visited.push_back(cell); });
  EXPECT_EQ(visited.size(), 3u);
  // A memory that never reached the far pages equals one whose cells there were erased.
  Memory near(grid, LayerKeying::kWeekdayHour);
  near.store(100, first, CellState(1.0));
  memory.erase(100, last);
  memory.erase(100, middle);
  EXPECT_TRUE(memory == near);
  EXPECT_TRUE(near == memory);
}

// The heap a layer takes stays within 20 to 23 B a stored cell from a thousand cells on, and 10,000 cells
// in each of 24 layers (the 1 km measurement's memory) within 23 B a cell all told.
TEST(Memory, BytesPerCellStayWithinTwentyThreeBytes) {
  const Grid grid({0.0, 0.0}, 0.4, 2502, 2502);
  Memory one_layer(grid, LayerKeying::kHourOfDay);
  const std::size_t fixed = one_layer.allocated_bytes();  // the empty tables
  std::mt19937 rng(6);
  std::uniform_int_distribution<std::int64_t> index(0, grid.cell_count() - 1);
  while (one_layer.cell_count() < 100'000) {
    one_layer.store(3, grid.from_linear(index(rng)), CellState());
    const std::size_t n = one_layer.cell_count();
    if (n < 1'000) continue;
    const double per_cell = static_cast<double>(one_layer.allocated_bytes() - fixed) / static_cast<double>(n);
    ASSERT_LE(per_cell, 23.0) << n << " cells";
    ASSERT_GE(per_cell, 20.0) << n << " cells";
  }
  Memory all(grid, LayerKeying::kHourOfDay);
  for (int layer = 0; layer < all.layer_count(); ++layer) {
    while (all.cell_count(layer) < 10'000) all.store(layer, grid.from_linear(index(rng)), CellState());
  }
  EXPECT_LE(static_cast<double>(all.allocated_bytes()) / static_cast<double>(all.cell_count()), 23.0);
}

}  // namespace
}  // namespace groundhog::conditioning
