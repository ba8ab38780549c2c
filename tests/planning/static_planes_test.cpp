#include <cmath>
#include <memory>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include <groundhog/core/occupancy_grid.h>
#include <groundhog/planning/grid_planner.h>
#include <groundhog/planning/world_raster.h>

#include "planner_test_support.h"

namespace groundhog::planning {
namespace {

using test::at;
using test::clearance;
using test::exact_config;
using test::map_from_rows;

// ---- The planning grid: resampling, the map's edge, inflation

// One occupied 5 cm map cell blocks the one 10 cm planning cell holding it, and four 2.5 cm ones.
TEST(GridPlanner, PlanningCellBlockedWhenAnyMapCellItCoversIsNot) {
  const OccupancyGrid map = map_from_rows({"....", "....", "..#.", "...."}, 0.05);
  const GridPlanner coarse(map, 0.0, exact_config());
  ASSERT_EQ(coarse.width(), 2);
  EXPECT_TRUE(coarse.blocked(1, 0));
  EXPECT_FALSE(coarse.blocked(0, 0) || coarse.blocked(0, 1) || coarse.blocked(1, 1));
  PlannerConfig fine_config = exact_config();
  fine_config.resolution = 0.025;
  const GridPlanner fine(map, 0.0, fine_config);
  ASSERT_EQ(fine.width(), 8);
  int count = 0;
  for (int j = 0; j < 8; ++j) {
    for (int i = 0; i < 8; ++i) count += fine.blocked(i, j) ? 1 : 0;
  }
  EXPECT_EQ(count, 4);
  EXPECT_TRUE(fine.blocked(4, 2) && fine.blocked(5, 2) && fine.blocked(4, 3) && fine.blocked(5, 3));
}

// A last planning cell that reaches beyond the map is blocked; so is everything beyond the grid.
TEST(GridPlanner, BeyondTheMapIsBlocked) {
  const OccupancyGrid map = map_from_rows({".....", "....."}, 0.05);  // 0.25 m x 0.1 m
  const GridPlanner planner(map, 0.0, exact_config());
  ASSERT_EQ(planner.width(), 3);
  EXPECT_FALSE(planner.blocked(1, 0));
  EXPECT_TRUE(planner.blocked(2, 0));
  EXPECT_TRUE(planner.blocked(-1, 0) && planner.blocked(3, 0) && planner.blocked(0, 1));
}

// A planning cell is blocked exactly when it overlaps a map cell that is not free, reaches beyond the map,
// or has its centre closer than the inflation radius to either; at resolutions finer, coarser and not a
// multiple of the map's.
TEST(GridPlanner, InflationMatchesBruteForce) {
  std::mt19937 rng(7);
  // Tall enough for the planning grid to be built in several bands of rows.
  std::vector<Occupancy> cells(40 * 90, Occupancy::kFree);
  for (Occupancy& c : cells) c = rng() % 25 == 0 ? Occupancy::kOccupied : Occupancy::kFree;
  const OccupancyGrid map(40, 90, 0.05, {1.0, -2.0}, cells);
  for (const double resolution : {0.03, 0.05, 0.07, 0.1}) {
    PlannerConfig config;
    config.resolution = resolution;
    const GridPlanner planner(map, 0.18, config);
    const double radius = 0.23;
    for (int j = 0; j < planner.height(); ++j) {
      for (int i = 0; i < planner.width(); ++i) {
        const Eigen::Vector2d lo = Eigen::Vector2d(i, j) * resolution;
        const Eigen::Vector2d hi = lo + Eigen::Vector2d::Constant(resolution);
        bool overlaps = hi.x() > 2.0 + 1e-9 || hi.y() > 4.5 + 1e-9;
        for (int b = 0; b < 90 && !overlaps; ++b) {
          for (int a = 0; a < 40 && !overlaps; ++a) {
            if (map.traversable(a, b)) continue;
            overlaps = std::min(hi.x(), 0.05 * (a + 1)) - std::max(lo.x(), 0.05 * a) > 1e-9 &&
                       std::min(hi.y(), 0.05 * (b + 1)) - std::max(lo.y(), 0.05 * b) > 1e-9;
          }
        }
        const double d = clearance(map, map.origin() + 0.5 * (lo + hi));
        if (!overlaps && std::abs(d - radius) < 1e-9) continue;  // a tie, settled by rounding
        EXPECT_EQ(planner.blocked(i, j), overlaps || d < radius)
            << "cell " << i << ", " << j << " at resolution " << resolution;
      }
    }
  }
}

// With a robot of 0.18 m and a 0.05 m margin, every cell centre of a path round a wall is 0.23 m clear of
// it and of the map's edge.
TEST(GridPlanner, InflationKeepsPathsClearOfWalls) {
  std::vector<std::string> rows(40, std::string(40, '.'));
  for (int j = 10; j < 40; ++j)
    rows[static_cast<std::size_t>(j)][20] = '#';  // a wall from the bottom up to y 1.5
  const OccupancyGrid map = map_from_rows(rows, 0.05);
  GridPlanner planner(map, 0.18);
  const PlanResult result = planner.plan({0.45, 0.45}, {1.55, 0.45});
  ASSERT_EQ(result.status, PlanStatus::kOk);
  EXPECT_GT(result.length, 2.0);  // round the wall's end, not through it
  for (std::size_t k = 1; k + 1 < result.path.size(); ++k) {
    EXPECT_GE(clearance(map, result.path[k]), 0.23 - 1e-9) << "point " << k;
  }
}

// A gap narrower than twice the inflation radius is closed; a wider one is open.
TEST(GridPlanner, InflationClosesNarrowGaps) {
  const auto gap_map = [](int gap_cells) {
    std::vector<std::string> rows(30, std::string(40, '.'));
    for (int j = 0; j < 30; ++j) {
      if (j < 15 - gap_cells / 2 || j >= 15 - gap_cells / 2 + gap_cells)
        rows[static_cast<std::size_t>(j)][20] = '#';
    }
    return map_from_rows(rows, 0.05);
  };
  GridPlanner narrow(gap_map(8), 0.18);  // 0.40 m < 0.46 m
  EXPECT_EQ(narrow.plan({0.3, 0.75}, {1.7, 0.75}).status, PlanStatus::kNoPath);
  GridPlanner wide(gap_map(12), 0.18);  // 0.60 m
  EXPECT_EQ(wide.plan({0.3, 0.75}, {1.7, 0.75}).status, PlanStatus::kOk);
}

// Unknown map cells block like occupied ones.
TEST(GridPlanner, UnknownCellsBlock) {
  GridPlanner planner(map_from_rows({"..?..", "..?..", "..?.."}), 0.0, exact_config());
  EXPECT_EQ(planner.plan(at(0, 1), at(4, 1)).status, PlanStatus::kNoPath);
}

// Built from the world band by band, the planner is the one built from the world's whole raster: the same
// blocked cells and the same plans, also from a start pushed into the inflation.
TEST(GridPlanner, BuiltFromTheWorldMatchesItsRaster) {
  sim::WorldConfig world;
  std::mt19937 rng(5);
  std::vector<Occupancy> cells(60 * 200, Occupancy::kFree);
  for (Occupancy& c : cells) c = rng() % 400 == 0 ? Occupancy::kOccupied : Occupancy::kFree;
  world.map = std::make_shared<const OccupancyGrid>(60, 200, 0.1, Eigen::Vector2d(0.3, -0.2), cells);
  world.walls = {{{0.5, 1.0}, {5.5, 17.3}}, {{1.0, 12.0}, {4.0, 12.0}}};
  world.obstacles.push_back({{{2.0, 6.0}, {3.1, 6.4}, {2.6, 7.5}}});
  const Eigen::AlignedBox2d bounds(Eigen::Vector2d(0.0, -0.5), Eigen::Vector2d(6.5, 20.1));
  const GridPlanner raster(rasterize_static_world(world, bounds, 0.1), 0.18);
  GridPlanner banded(world, bounds, 0.18);
  ASSERT_EQ(banded.width(), raster.width());
  ASSERT_EQ(banded.height(), raster.height());
  ASSERT_GT(banded.height(), 128);  // several bands
  for (int j = -1; j <= banded.height(); ++j) {
    for (int i = -1; i <= banded.width(); ++i)
      ASSERT_EQ(banded.blocked(i, j), raster.blocked(i, j)) << i << ", " << j;
  }
  GridPlanner copy = raster;
  std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> requests = {
      {{1.0, 0.5}, {5.0, 19.0}}, {{3.2, 9.9}, {1.1, 2.2}}, {{2.05, 6.0}, {4.0, 15.0}}};
  // Starts across a wall: in it (blocked), in its inflation (snapped to a free cell) and clear of it.
  for (double y = 11.6; y < 12.4; y += 0.05) requests.push_back({{2.53, y}, {5.0, 19.0}});
  int blocked_starts = 0;
  int snapped_starts = 0;
  for (const auto& [start, goal] : requests) {
    const PlanResult a = banded.plan(start, goal);
    const PlanResult b = copy.plan(start, goal);
    EXPECT_EQ(a.status, b.status);
    EXPECT_EQ(a.path, b.path);
    EXPECT_EQ(a.cost, b.cost);
    blocked_starts += a.status == PlanStatus::kStartBlocked ? 1 : 0;
    snapped_starts += a.ok() && a.path.size() > 1 && (a.path[1] - start).norm() > 0.08 ? 1 : 0;
  }
  EXPECT_GT(blocked_starts, 0);
  EXPECT_GT(snapped_starts, 0);
}

}  // namespace
}  // namespace groundhog::planning
