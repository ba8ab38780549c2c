#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <groundhog/core/occupancy_grid.h>
#include <groundhog/sim/static_geometry.h>

namespace groundhog::sim {
namespace {

constexpr Occupancy F = Occupancy::kFree;
constexpr Occupancy O = Occupancy::kOccupied;
constexpr Occupancy U = Occupancy::kUnknown;

// A grid from rows written top row first, as one would draw it.
OccupancyGrid grid_from_rows(const std::vector<std::vector<Occupancy>>& top_first, double resolution = 1.0,
                             Eigen::Vector2d origin = Eigen::Vector2d::Zero()) {
  const int height = static_cast<int>(top_first.size());
  const int width = static_cast<int>(top_first.front().size());
  std::vector<Occupancy> cells;
  for (int j = 0; j < height; ++j) {
    const auto& row = top_first[static_cast<std::size_t>(height - 1 - j)];
    cells.insert(cells.end(), row.begin(), row.end());
  }
  return OccupancyGrid(width, height, resolution, origin, std::move(cells));
}

// The cell index a rectangle corner lies on, checked to be a cell boundary.
int boundary_index(double world, double origin, double resolution) {
  const double index = (world - origin) / resolution;
  EXPECT_NEAR(index, std::round(index), 1e-9) << "a rectangle corner is not on a cell boundary";
  return static_cast<int>(std::lround(index));
}

// How many rectangles cover each cell, row-major from the bottom.
std::vector<int> coverage(const OccupancyGrid& grid, const std::vector<Rect>& rects) {
  std::vector<int> count(grid.cells().size(), 0);
  for (const Rect& rect : rects) {
    const int i0 = boundary_index(rect.min.x(), grid.origin().x(), grid.resolution());
    const int j0 = boundary_index(rect.min.y(), grid.origin().y(), grid.resolution());
    const int i1 = boundary_index(rect.max.x(), grid.origin().x(), grid.resolution());
    const int j1 = boundary_index(rect.max.y(), grid.origin().y(), grid.resolution());
    EXPECT_TRUE(i0 >= 0 && j0 >= 0 && i0 < i1 && j0 < j1 && i1 <= grid.width() && j1 <= grid.height())
        << "rectangle outside the grid or empty";
    for (int j = std::max(j0, 0); j < std::min(j1, grid.height()); ++j) {
      for (int i = std::max(i0, 0); i < std::min(i1, grid.width()); ++i)
        ++count[static_cast<std::size_t>(j) * grid.width() + i];
    }
  }
  return count;
}

// A map's summary counts its cells by kind and the rectangles that make its blocked cells solid.
TEST(StaticGeometry, SummaryCountsCellsAndRectangles) {
  const MapSummary summary = summarize_map(grid_from_rows({{F, F, O}, {U, U, O}, {F, F, F}}));
  EXPECT_EQ(summary.free, 5);
  EXPECT_EQ(summary.occupied, 2);
  EXPECT_EQ(summary.unknown, 2);
  // The blocked cells, an L of unknown and occupied, take two rectangles.
  EXPECT_EQ(summary.solid_rectangles, 2u);
}

// With unknown space passable, only the occupied cells become solid.
TEST(StaticGeometry, UnknownCellsPassWhenAsked) {
  const OccupancyGrid grid = grid_from_rows({{U, U, O}, {F, U, O}});
  const std::vector<Rect> rects = merge_blocked_cells(grid, false);
  std::vector<int> expected(6, 0);
  expected[2] = expected[5] = 1;  // the occupied column on the right
  EXPECT_EQ(coverage(grid, rects), expected);
}

// A grid with no blocked cell needs no rectangle.
TEST(StaticGeometry, FreeGridHasNoRectangles) {
  const OccupancyGrid grid(5, 4, 0.05, Eigen::Vector2d::Zero(), std::vector<Occupancy>(20, F));
  EXPECT_TRUE(merge_blocked_cells(grid).empty());
}

// A grid blocked everywhere is one rectangle over its whole extent.
TEST(StaticGeometry, FullyBlockedGridIsOneRectangle) {
  const OccupancyGrid grid(7, 3, 0.5, Eigen::Vector2d(-1.0, 2.0), std::vector<Occupancy>(21, O));
  const std::vector<Rect> rects = merge_blocked_cells(grid);
  ASSERT_EQ(rects.size(), 1u);
  EXPECT_EQ(rects[0].min, Eigen::Vector2d(-1.0, 2.0));
  EXPECT_EQ(rects[0].max, Eigen::Vector2d(2.5, 3.5));
}

// Unknown cells are not traversable, so they are blocked like occupied ones.
TEST(StaticGeometry, UnknownCellsAreBlocked) {
  const OccupancyGrid grid = grid_from_rows({{F, U, F}});
  const std::vector<Rect> rects = merge_blocked_cells(grid);
  ASSERT_EQ(rects.size(), 1u);
  EXPECT_EQ(rects[0].min, Eigen::Vector2d(1.0, 0.0));
  EXPECT_EQ(rects[0].max, Eigen::Vector2d(2.0, 1.0));
}

// A cell's rectangle is placed with the grid's origin and resolution.
TEST(StaticGeometry, RectanglesAreInWorldCoordinates) {
  const OccupancyGrid grid = grid_from_rows({{F, F, F}, {F, F, O}}, 0.25, Eigen::Vector2d(10.0, -3.0));
  const std::vector<Rect> rects = merge_blocked_cells(grid);
  ASSERT_EQ(rects.size(), 1u);
  EXPECT_EQ(rects[0].min, Eigen::Vector2d(10.5, -3.0));
  EXPECT_EQ(rects[0].max, Eigen::Vector2d(10.75, -2.75));
}

// The scan is greedy and row-major from the bottom: a run takes the whole row, then grows up only while
// the rows above are blocked along its whole width.
TEST(StaticGeometry, GreedyRunsGrowRightThenUp) {
  const OccupancyGrid grid = grid_from_rows({
      {O, O, F, F},
      {O, O, F, O},
      {O, O, O, O},
  });
  const std::vector<Rect> rects = merge_blocked_cells(grid);
  ASSERT_EQ(rects.size(), 3u);
  EXPECT_EQ(rects[0].min, Eigen::Vector2d(0, 0));  // the bottom row, which the row above cannot extend
  EXPECT_EQ(rects[0].max, Eigen::Vector2d(4, 1));
  EXPECT_EQ(rects[1].min, Eigen::Vector2d(0, 1));  // the 2 x 2 block above it
  EXPECT_EQ(rects[1].max, Eigen::Vector2d(2, 3));
  EXPECT_EQ(rects[2].min, Eigen::Vector2d(3, 1));  // the lone cell on the right
  EXPECT_EQ(rects[2].max, Eigen::Vector2d(4, 2));
}

// A solid block several rows high is one rectangle, not one per row.
TEST(StaticGeometry, SolidBlockIsOneRectangle) {
  const OccupancyGrid grid = grid_from_rows({
      {F, F, F, F, F},
      {F, O, O, O, F},
      {F, O, O, O, F},
      {F, O, O, O, F},
      {F, F, F, F, F},
  });
  const std::vector<Rect> rects = merge_blocked_cells(grid);
  ASSERT_EQ(rects.size(), 1u);
  EXPECT_EQ(rects[0].min, Eigen::Vector2d(1, 1));
  EXPECT_EQ(rects[0].max, Eigen::Vector2d(4, 4));
}

// On random grids the rectangles cover every blocked cell exactly once and no free cell.
TEST(StaticGeometry, RandomGridsAreCoveredExactlyWithoutOverlap) {
  std::mt19937 rng(20240611);  // fixed seed: the same grids on every run
  std::uniform_int_distribution<int> side(1, 40);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    SCOPED_TRACE("trial " + std::to_string(trial));
    const int width = side(rng);
    const int height = side(rng);
    const double blocked_share = unit(rng);
    std::vector<Occupancy> cells(static_cast<std::size_t>(width) * height);
    for (Occupancy& cell : cells) {
      const double draw = unit(rng);
      cell = draw >= blocked_share ? F : (draw < 0.5 * blocked_share ? O : U);
    }
    const OccupancyGrid grid(width, height, 0.05, Eigen::Vector2d(-1.25, 0.75), cells);
    const std::vector<Rect> rects = merge_blocked_cells(grid);
    const std::vector<int> count = coverage(grid, rects);
    for (int j = 0; j < height; ++j) {
      for (int i = 0; i < width; ++i) {
        ASSERT_EQ(count[static_cast<std::size_t>(j) * width + i], grid.traversable(i, j) ? 0 : 1)
            << "cell (" << i << ", " << j << ")";
      }
    }
  }
}

}  // namespace
}  // namespace groundhog::sim
