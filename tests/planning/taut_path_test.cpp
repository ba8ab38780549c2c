#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <groundhog/conditioning/memory.h>
#include <groundhog/conditioning/rescorla_wagner_model.h>
#include <groundhog/core/occupancy_grid.h>
#include <groundhog/planning/grid_planner.h>
#include <groundhog/planning/taut_path.h>

#include "planner_test_support.h"

namespace groundhog::planning {
namespace {

using conditioning::Grid;
using conditioning::LayerKeying;
using conditioning::Memory;
using test::exact_config;
using test::map_from_rows;

// A room 2 m square with a wall from the west edge to x = 1.2 at y 0.9..1.1: the way from the south-west to
// the north-west bends round the wall's east end.
OccupancyGrid room_with_wall() {
  std::vector<std::string> rows(20, std::string(20, '.'));
  for (int j = 9; j <= 10; ++j) {
    for (int i = 0; i < 12; ++i) rows[static_cast<std::size_t>(19 - j)][static_cast<std::size_t>(i)] = '#';
  }
  return map_from_rows(rows);
}

double length(const std::vector<Eigen::Vector2d>& path) {
  double sum = 0.0;
  for (std::size_t k = 1; k < path.size(); ++k) sum += (path[k] - path[k - 1]).norm();
  return sum;
}

// A grid path round a corner is pulled into a few straight segments, each clear, no longer than the grid
// path, with the same ends.
TEST(TautPath, PullsAGridPathIntoClearStraightSegments) {
  GridPlanner planner(room_with_wall(), 0.15, exact_config());
  const PlanResult grid = planner.plan({0.3, 0.3}, {0.3, 1.7});
  ASSERT_TRUE(grid.ok());
  const std::vector<Eigen::Vector2d> taut = pull_taut(planner, grid.path);
  EXPECT_LT(taut.size(), grid.path.size() / 3);
  EXPECT_LE(length(taut), length(grid.path) + 1e-12);
  EXPECT_EQ(taut.front(), grid.path.front());
  EXPECT_EQ(taut.back(), grid.path.back());
  for (std::size_t k = 1; k < taut.size(); ++k) EXPECT_TRUE(segment_clear(planner, taut[k - 1], taut[k], {}));
  // It bends at the wall's end (x = 1.2) at the robot's radius, not further out.
  double east = 0.0;
  for (const Eigen::Vector2d& p : taut) east = std::max(east, p.x());
  EXPECT_GT(east, 1.2 + 0.15 - 0.1);
  EXPECT_LT(east, 1.2 + 0.15 + 0.15);
}

// A segment through a blocked cell is not clear; one that only passes near it is.
TEST(TautPath, SegmentThroughTheWallIsNotClear) {
  GridPlanner planner(room_with_wall(), 0.15, exact_config());
  EXPECT_FALSE(segment_clear(planner, {0.3, 0.3}, {0.3, 1.7}, {}));
  EXPECT_TRUE(segment_clear(planner, {1.65, 0.3}, {1.65, 1.7}, {}));
}

// A shortcut may not cut through learned cost that the grid path went round.
TEST(TautPath, DoesNotCutThroughLearnedCost) {
  PlannerConfig config = exact_config();
  config.forbid_above = 10.0;  // every remembered cell is avoided while a way round exists
  GridPlanner planner(map_from_rows(std::vector<std::string>(20, std::string(20, '.'))), 0.15, config);
  Memory memory(Grid({0.0, 0.0}, 0.4, 5, 5), LayerKeying::kHourOfDay);
  memory.store(0, {2, 2}, conditioning::CellState(30.0));  // the middle of the room, on the straight way
  planner.set_learned_cost(conditioning::layer_cost_map(memory, 0));
  const PlanResult grid = planner.plan({1.0, 0.2}, {1.0, 1.8});
  ASSERT_TRUE(grid.ok());
  const std::vector<Eigen::Vector2d> taut = pull_taut(planner, grid.path);
  for (std::size_t k = 1; k < taut.size(); ++k) {
    const Eigen::Vector2d a = taut[k - 1];
    const Eigen::Vector2d b = taut[k];
    for (double u = 0.0; u <= 1.0; u += 0.01) {
      const Eigen::Vector2d p = a + u * (b - a);
      EXPECT_FALSE(p.x() > 0.8 && p.x() < 1.2 && p.y() > 0.8 && p.y() < 1.2) << p.transpose();
    }
  }
}

}  // namespace
}  // namespace groundhog::planning
