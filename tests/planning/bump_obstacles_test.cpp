#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <groundhog/core/occupancy_grid.h>
#include <groundhog/planning/grid_planner.h>

#include "planner_test_support.h"

namespace groundhog::planning {
namespace {

using test::at;
using test::exact_config;
using test::kCorridor;
using test::map_from_rows;
using test::visits;

// The cells whose centre lies within the obstacle's radius plus the inflation radius are avoided, and only
// they; the learned cost is untouched, and clearing takes them all out.
TEST(GridPlanner, TemporaryObstacleMarksCellsWithinItsRadiusPlusInflation) {
  GridPlanner planner(map_from_rows(std::vector<std::string>(20, std::string(20, '.'))), 0.1, exact_config());
  const Eigen::Vector2d bump(1.0, 1.0);
  planner.add_temporary_obstacle(bump, 0.2);  // reach 0.3 m; no centre lies exactly at it
  int avoided = 0;
  for (int j = 0; j < 20; ++j) {
    for (int i = 0; i < 20; ++i) {
      EXPECT_EQ(planner.avoided(i, j), (at(i, j) - bump).norm() <= 0.3) << i << ", " << j;
      EXPECT_EQ(planner.learned(i, j), 0.0f);
      EXPECT_FALSE(planner.forbidden(i, j));
      avoided += planner.avoided(i, j) ? 1 : 0;
    }
  }
  EXPECT_GT(avoided, 20);
  planner.clear_temporary_obstacles();
  for (int j = 0; j < 20; ++j) {
    for (int i = 0; i < 20; ++i) EXPECT_FALSE(planner.avoided(i, j)) << i << ", " << j;
  }
}

// A temporary obstacle on the straight way sends the path round by the detour, though it costs more.
TEST(GridPlanner, TemporaryObstacleIsAvoidedWhenThereIsAnotherWay) {
  GridPlanner planner(map_from_rows(kCorridor), 0.0, exact_config());
  planner.add_temporary_obstacle(at(4, 2), 0.05);
  const PlanResult result = planner.plan(at(0, 2), at(8, 2));
  ASSERT_EQ(result.status, PlanStatus::kOk);
  EXPECT_NEAR(result.cost, 1.2, 1e-9);
  EXPECT_FALSE(visits(result, 4, 2));
}

// When the only way passes a temporary obstacle, the path takes it and says so; cleared, the way is open.
TEST(GridPlanner, TemporaryObstacleIsCrossedWhenThereIsNoOtherWay) {
  GridPlanner planner(map_from_rows({"#########", ".........", "#########"}), 0.0, exact_config());
  planner.add_temporary_obstacle(at(4, 1), 0.05);
  const PlanResult result = planner.plan(at(0, 1), at(8, 1));
  ASSERT_EQ(result.status, PlanStatus::kOkThroughForbidden);
  EXPECT_NEAR(result.cost, 0.8, 1e-9);
  planner.clear_temporary_obstacles();
  EXPECT_EQ(planner.plan(at(0, 1), at(8, 1)).status, PlanStatus::kOk);
}

// A goal near a temporary obstacle is reached through it.
TEST(GridPlanner, GoalNearATemporaryObstacleIsReachedThroughIt) {
  GridPlanner planner(map_from_rows({".....", "....."}), 0.0, exact_config());
  planner.add_temporary_obstacle(at(4, 0), 0.05);
  EXPECT_EQ(planner.plan(at(0, 0), at(4, 0)).status, PlanStatus::kOkThroughForbidden);
}

}  // namespace
}  // namespace groundhog::planning
