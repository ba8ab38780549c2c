#include <gtest/gtest.h>

#include <groundhog/conditioning/memory.h>

namespace groundhog::conditioning {
namespace {

// A 1 km x 1 km map at 0.4 m cells with 24 layers stores nothing until cells are touched.
TEST(Memory, IsSparse) {
  Memory memory(Grid({0.0, 0.0}, 0.4, 2500, 2500), LayerKeying::kHourOfDay);
  EXPECT_EQ(memory.cell_count(), 0u);
  EXPECT_EQ(memory.v(12, {2499, 2499}), 0.0);
  memory.touch(12, {2499, 2499}).v = 30.0;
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
  memory.touch(3, {2, 3}).v = 1;
  memory.touch(3, {3, 0}).v = 2;
  memory.touch(3, {0, 3}).v = 3;
  const auto sorted = memory.sorted_cells(3);
  ASSERT_EQ(sorted.size(), 3u);
  EXPECT_EQ(sorted[0].first, (CellIndex{3, 0}));
  EXPECT_EQ(sorted[1].first, (CellIndex{0, 3}));
  EXPECT_EQ(sorted[2].first, (CellIndex{2, 3}));
}

// Erasing forgets the cell at that layer only.
TEST(Memory, EraseForgetsOneLayer) {
  Memory memory(Grid({0.0, 0.0}, 0.4, 4, 4), LayerKeying::kHourOfDay);
  memory.touch(3, {1, 1}).v = 40;
  memory.touch(4, {1, 1}).v = 50;
  memory.erase(3, {1, 1});
  EXPECT_EQ(memory.find(3, {1, 1}), nullptr);
  EXPECT_EQ(memory.v(4, {1, 1}), 50.0);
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
