#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <random>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include <groundhog/conditioning/memory.h>

namespace groundhog::conditioning {
namespace {

// A 1 km x 1 km map at 0.4 m cells with 24 layers stores nothing until cells are touched.
TEST(Memory, IsSparse) {
  Memory memory(Grid({0.0, 0.0}, 0.4, 2500, 2500), LayerKeying::kHourOfDay);
  EXPECT_EQ(memory.cell_count(), 0u);
  EXPECT_EQ(memory.v(12, {2499, 2499}), 0.0);
  memory.store(12, {2499, 2499}, CellState(30.0));
  EXPECT_EQ(memory.cell_count(), 1u);
  EXPECT_EQ(memory.cell_count(11), 0u);
}

// Hour-of-day keying shares a layer between weekdays; weekday keying does not.
TEST(Memory, LayerKeying) {
  const Grid grid({0.0, 0.0}, 0.4, 4, 4);
  const Memory by_hour(grid, LayerKeying::kHourOfDay);
  const Memory by_weekday(grid, LayerKeying::kWeekdayHour);
  EXPECT_EQ(by_hour.layer_count(), 24);
  EXPECT_EQ(by_weekday.layer_count(), 120);
  EXPECT_EQ(by_hour.layer_of(Weekday::kMonday, 12), by_hour.layer_of(Weekday::kTuesday, 12));
  EXPECT_NE(by_weekday.layer_of(Weekday::kMonday, 12), by_weekday.layer_of(Weekday::kTuesday, 12));
  const int tuesday_noon = by_weekday.layer_of(Weekday::kTuesday, 12);
  EXPECT_EQ(by_weekday.hour_of_layer(tuesday_noon), 12);
  EXPECT_EQ(by_weekday.weekday_of_layer(tuesday_noon), Weekday::kTuesday);
}

// Cells come out row by row, whatever order they went in.
TEST(Memory, SortedCellsAreRowMajor) {
  Memory memory(Grid({0.0, 0.0}, 0.4, 4, 4), LayerKeying::kHourOfDay);
  memory.store(3, {2, 3}, CellState(1));
  memory.store(3, {3, 0}, CellState(2));
  memory.store(3, {0, 3}, CellState(3));
  const auto sorted = memory.sorted_cells(3);
  ASSERT_EQ(sorted.size(), 3u);
  EXPECT_EQ(sorted[0].first, (CellIndex{3, 0}));
  EXPECT_EQ(sorted[1].first, (CellIndex{0, 3}));
  EXPECT_EQ(sorted[2].first, (CellIndex{2, 3}));
}

// Erasing forgets the cell at that layer only.
TEST(Memory, EraseForgetsOneLayer) {
  Memory memory(Grid({0.0, 0.0}, 0.4, 4, 4), LayerKeying::kHourOfDay);
  memory.store(3, {1, 1}, CellState(40));
  memory.store(4, {1, 1}, CellState(50));
  memory.erase(3, {1, 1});
  EXPECT_EQ(memory.find(3, {1, 1}), nullptr);
  EXPECT_EQ(memory.v(4, {1, 1}), 50.0);
}

const Grid kSmall({0.0, 0.0}, 0.4, 4, 4);

// Keyed by weekday and hour, the weekdays of an hour that hold a cell's same state share one copy of it.
TEST(Memory, WeekdaysHoldingTheSameStateShareIt) {
  Memory memory(kSmall, LayerKeying::kWeekdayHour);
  for (int d = 0; d < kWeekdayCount; ++d)
    memory.store(memory.layer_of(static_cast<Weekday>(d), 12), {1, 2},
                 CellState(30.0, {EventType::kHitLeft}));
  EXPECT_EQ(memory.cell_count(), 5u);
  EXPECT_EQ(memory.state_count(), 1u);
  EXPECT_EQ(memory.cell_count(memory.layer_of(Weekday::kWednesday, 12)), 1u);
  EXPECT_EQ(memory.v(memory.layer_of(Weekday::kFriday, 12), {1, 2}), 30.0);
  EXPECT_EQ(memory.find(memory.layer_of(Weekday::kFriday, 11), {1, 2}), nullptr);
}

// A weekday whose state changes holds its own copy until the others hold the same again.
TEST(Memory, AWeekdayThatChangesHoldsItsOwnState) {
  Memory memory(kSmall, LayerKeying::kWeekdayHour);
  const auto layer = [&](int d) { return memory.layer_of(static_cast<Weekday>(d), 9); };
  for (int d = 0; d < kWeekdayCount; ++d) memory.store(layer(d), {0, 0}, CellState(30.0));
  memory.store(layer(0), {0, 0}, CellState(51.0));
  EXPECT_EQ(memory.state_count(), 2u);
  EXPECT_EQ(memory.v(layer(0), {0, 0}), 51.0);
  EXPECT_EQ(memory.v(layer(1), {0, 0}), 30.0);
  for (int d = 1; d < kWeekdayCount; ++d) memory.store(layer(d), {0, 0}, CellState(51.0));
  EXPECT_EQ(memory.state_count(), 1u);
  EXPECT_EQ(memory.cell_count(), 5u);
}

// Erasing a weekday's cell leaves the other weekdays' alone; erasing every one leaves nothing allocated.
TEST(Memory, ErasingAWeekdayKeepsTheOthers) {
  Memory memory(kSmall, LayerKeying::kWeekdayHour);
  const std::size_t empty = memory.allocated_bytes();
  const auto layer = [&](int d) { return memory.layer_of(static_cast<Weekday>(d), 9); };
  for (int d = 0; d < kWeekdayCount; ++d) memory.store(layer(d), {3, 3}, CellState(d < 2 ? 10.0 : 20.0));
  memory.erase(layer(1), {3, 3});
  EXPECT_EQ(memory.find(layer(1), {3, 3}), nullptr);
  EXPECT_EQ(memory.v(layer(0), {3, 3}), 10.0);
  EXPECT_EQ(memory.v(layer(4), {3, 3}), 20.0);
  EXPECT_EQ(memory.cell_count(), 4u);
  for (int d = 0; d < kWeekdayCount; ++d) memory.erase(layer(d), {3, 3});
  EXPECT_EQ(memory.cell_count(), 0u);
  EXPECT_EQ(memory.state_count(), 0u);
  EXPECT_EQ(memory.allocated_bytes(), empty);
}

// Random stores and erases of five states over 400 cells read back as a plain map of every layer and cell
// would, layer by layer in row-major order, while the group tables grow, shift and shrink; an hour's cell
// holds each distinct state of its weekdays once, and a memory emptied again holds no slot.
TEST(Memory, SharedWeekdayStatesReadAsSeparateLayers) {
  const Grid grid({0.0, 0.0}, 0.4, 20, 20);
  Memory memory(grid, LayerKeying::kWeekdayHour);
  const std::size_t empty = memory.allocated_bytes();
  std::map<std::pair<int, std::int64_t>, CellState> expected;  // by layer and linear index
  const auto matches = [&](int step) {
    std::map<std::pair<int, std::int64_t>, std::vector<CellState>> distinct;  // by hour and cell
    for (const auto& [where, state] : expected) {
      std::vector<CellState>& seen = distinct[{memory.hour_of_layer(where.first), where.second}];
      if (std::find(seen.begin(), seen.end(), state) == seen.end()) seen.push_back(state);
    }
    std::size_t distinct_count = 0;
    for (const auto& [where, seen] : distinct) distinct_count += seen.size();
    EXPECT_EQ(memory.state_count(), distinct_count) << "step " << step;
    EXPECT_EQ(memory.cell_count(), expected.size()) << "step " << step;
    for (int layer = 0; layer < memory.layer_count(); ++layer) {
      std::vector<std::pair<CellIndex, CellState>> want;
      for (auto it = expected.lower_bound({layer, 0}); it != expected.end() && it->first.first == layer; ++it)
        want.emplace_back(grid.from_linear(it->first.second), it->second);
      const auto held = memory.sorted_cells(layer);
      EXPECT_EQ(memory.cell_count(layer), want.size()) << "step " << step << ", layer " << layer;
      if (held.size() != want.size()) return false;
      for (std::size_t i = 0; i < held.size(); ++i) {
        EXPECT_EQ(held[i].first, want[i].first) << "step " << step << ", layer " << layer;
        EXPECT_EQ(*held[i].second, want[i].second) << "step " << step << ", layer " << layer;
        if (held[i].first != want[i].first || !(*held[i].second == want[i].second)) return false;
      }
    }
    return !::testing::Test::HasFailure();
  };
  std::mt19937 rng(11);
  const CellState states[] = {CellState(30.0), CellState(30.0, {EventType::kDanger}), CellState(51.0),
                              CellState(0.5), CellState(100.0)};  // five: every weekday its own
  for (int step = 0; step < 40'000; ++step) {
    const int layer =
        memory.layer_of(static_cast<Weekday>(rng() % kWeekdayCount), static_cast<int>(rng() % 2));
    const CellIndex cell = grid.from_linear(static_cast<std::int64_t>(rng() % 400));
    if (rng() % 4 == 0) {
      memory.erase(layer, cell);
      expected.erase({layer, grid.linear(cell)});
    } else {
      const CellState& state = states[rng() % 5];
      memory.store(layer, cell, state);
      expected[{layer, grid.linear(cell)}] = state;
    }
    if (step % 1'000 == 0) {
      ASSERT_TRUE(matches(step));
    }
  }
  ASSERT_TRUE(matches(40'000));
  // Emptied in another order than filled, looking on the way down.
  std::vector<std::pair<int, std::int64_t>> left;
  for (const auto& [where, state] : expected) left.push_back(where);
  std::shuffle(left.begin(), left.end(), rng);
  for (std::size_t i = 0; i < left.size(); ++i) {
    memory.erase(left[i].first, grid.from_linear(left[i].second));
    expected.erase(left[i]);
    if (i % 500 == 0) {
      ASSERT_TRUE(matches(static_cast<int>(40'000 + i)));
    }
  }
  EXPECT_EQ(memory.cell_count(), 0u);
  EXPECT_EQ(memory.allocated_bytes(), empty);
}

// V equal as numbers but not to the bit, 0 and -0, are not shared: each weekday reads back what it stored.
TEST(Memory, ZeroAndMinusZeroAreNotShared) {
  Memory memory(kSmall, LayerKeying::kWeekdayHour);
  memory.store(memory.layer_of(Weekday::kMonday, 8), {1, 1}, CellState(0.0, {EventType::kHitFront}));
  memory.store(memory.layer_of(Weekday::kTuesday, 8), {1, 1}, CellState(-0.0, {EventType::kHitFront}));
  EXPECT_EQ(memory.state_count(), 2u);
  EXPECT_FALSE(std::signbit(memory.v(memory.layer_of(Weekday::kMonday, 8), {1, 1})));
  EXPECT_TRUE(std::signbit(memory.v(memory.layer_of(Weekday::kTuesday, 8), {1, 1})));
}

// Two weekday memories are equal when every layer reads the same, whichever weekday came first.
TEST(Memory, EqualityIgnoresTheOrderWeekdaysCameIn) {
  Memory a(kSmall, LayerKeying::kWeekdayHour);
  Memory b(kSmall, LayerKeying::kWeekdayHour);
  const int monday = a.layer_of(Weekday::kMonday, 8);
  const int tuesday = a.layer_of(Weekday::kTuesday, 8);
  a.store(monday, {2, 2}, CellState(30.0));
  a.store(tuesday, {2, 2}, CellState(51.0));
  b.store(tuesday, {2, 2}, CellState(51.0));
  b.store(monday, {2, 2}, CellState(30.0));
  EXPECT_TRUE(a == b);
  b.store(monday, {2, 2}, CellState(51.0));
  EXPECT_FALSE(a == b);
}

// A cell's entries count per type.
TEST(CellState, CountsEntriesByType) {
  CellState state;
  state.add_entry(EventType::kHitRight);
  state.add_entry(EventType::kHitLeft);
  state.add_entry(EventType::kHitRight);
  EXPECT_EQ(state.count_of(EventType::kHitRight), 2);
  EXPECT_EQ(state.count_of(EventType::kHitLeft), 1);
  EXPECT_EQ(state.count_of(EventType::kDanger), 0);
  EXPECT_EQ(state.entries().size(), 3u);
}

// A grid that differs only in its origin or its cell size, by less than six decimals show, is named for that,
// with numbers that differ; several differences are each named.
TEST(Memory, MismatchNamesWhatDiffers) {
  const Memory memory(Grid({0.0, 0.0}, 0.4, 12, 8), LayerKeying::kHourOfDay);
  EXPECT_EQ(find_mismatch(memory, Grid({1e-7, 0.0}, 0.4, 12, 8), std::nullopt),
            "the memory's grid has its origin at (0, 0), the scenario's at (1e-07, 0)");
  EXPECT_EQ(find_mismatch(memory, Grid({0.0, 0.0}, 0.4000001, 12, 8), std::nullopt),
            "the memory's grid has cells of 0.4 m, the scenario's of 0.4000001 m");
  EXPECT_EQ(find_mismatch(memory, Grid({0.0, 0.5}, 0.5, 12, 8), std::nullopt),
            "the memory's grid has its origin at (0, 0), the scenario's at (0, 0.5); it has cells of 0.4 m, "
            "the scenario's of 0.5 m");
}

// A memory fits a grid that is the same in origin, cell size and extent, and, when asked, the same keying.
TEST(Memory, FitsOnlyItsOwnGridAndKeying) {
  const Grid grid({0.0, 0.0}, 0.4, 10, 10);
  const Memory memory(grid, LayerKeying::kHourOfDay);
  EXPECT_EQ(find_mismatch(memory, grid, LayerKeying::kHourOfDay), "");
  EXPECT_EQ(find_mismatch(memory, grid, std::nullopt), "");
  EXPECT_EQ(find_mismatch(memory, Grid({0.0, 0.0}, 0.4, 12, 10), std::nullopt),
            "the memory's grid is 10 x 10 cells, the scenario's 12 x 10");
  EXPECT_NE(find_mismatch(memory, Grid({-0.4, 0.0}, 0.4, 10, 10), std::nullopt), "");
  EXPECT_EQ(find_mismatch(memory, grid, LayerKeying::kWeekdayHour),
            "the memory's keying (hour_of_day) is not the scenario's (weekday_hour)");
}

}  // namespace
}  // namespace groundhog::conditioning
