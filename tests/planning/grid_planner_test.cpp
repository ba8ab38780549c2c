#include <algorithm>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <groundhog/conditioning/memory.h>
#include <groundhog/conditioning/rescorla_wagner_model.h>
#include <groundhog/core/occupancy_grid.h>
#include <groundhog/planning/grid_planner.h>

#include "planner_test_support.h"

namespace groundhog::planning {
namespace {

using conditioning::Memory;
using test::at;
using test::exact_config;
using test::fine_memory;
using test::map_from_rows;

// ---- Status names

// Each status has its own name.
TEST(PlanStatus, Names) {
  EXPECT_STREQ(plan_status_name(PlanStatus::kOk), "ok");
  EXPECT_STREQ(plan_status_name(PlanStatus::kOkThroughForbidden), "ok_through_forbidden");
  EXPECT_STREQ(plan_status_name(PlanStatus::kStartBlocked), "start_blocked");
  EXPECT_STREQ(plan_status_name(PlanStatus::kGoalBlocked), "goal_blocked");
  EXPECT_STREQ(plan_status_name(PlanStatus::kNoPath), "no_path");
}

// Bad settings are named.
TEST(PlannerConfig, FindsProblems) {
  EXPECT_FALSE(find_problem(PlannerConfig{})) << find_problem(PlannerConfig{}).message();
  PlannerConfig config;
  config.resolution = 0.0;
  EXPECT_EQ(find_problem(config).message(), "resolution: must be in [0.01, 10], not 0");
  config = {};
  config.inflation_margin = -0.1;
  EXPECT_EQ(find_problem(config).message(), "inflation_margin: must be in [0, 10], not -0.1");
  config = {};
  config.v_weight = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(find_problem(config).message(), "v_weight: must be in [0, 1000], not nan");
  config = {};
  config.forbid_above = 0.0;
  EXPECT_EQ(find_problem(config).message(), "forbid_above: must be in (0, 1000], not 0");
}

// ---- Start and goal

// A start or goal inside an obstacle, or off the map, is reported as such.
TEST(GridPlanner, StartOrGoalInAnObstacle) {
  GridPlanner planner(map_from_rows({".....", ".#...", "....."}), 0.0, exact_config());
  EXPECT_EQ(planner.plan(at(1, 1), at(4, 1)).status, PlanStatus::kStartBlocked);
  EXPECT_EQ(planner.plan(at(4, 1), at(1, 1)).status, PlanStatus::kGoalBlocked);
  EXPECT_EQ(planner.plan({-0.05, 0.05}, at(4, 1)).status, PlanStatus::kStartBlocked);
  EXPECT_EQ(planner.plan(at(4, 1), {0.05, 0.35}).status, PlanStatus::kGoalBlocked);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(planner.plan({nan, 0.1}, at(4, 1)).status, PlanStatus::kStartBlocked);
}

// A goal in the inflation of a wall is blocked (it is not snapped).
TEST(GridPlanner, GoalInInflationIsBlocked) {
  std::vector<std::string> rows(20, std::string(20, '.'));
  for (std::string& row : rows) row[10] = '#';
  GridPlanner planner(map_from_rows(rows, 0.05), 0.18);
  EXPECT_EQ(planner.plan({0.25, 0.5}, {0.42, 0.5}).status, PlanStatus::kGoalBlocked);
}

// A robot pushed against a wall (its centre one radius from it, inside the inflation) can still plan: the
// start moves to the nearest free cell within the inflation radius, and the path begins at the exact start.
TEST(GridPlanner, SnapsAStartInTheInflationToTheNearestFreeCell) {
  std::vector<std::string> rows(30, std::string(40, '.'));
  for (std::string& row : rows) row[20] = '#';  // a wall over x 1.00..1.05
  GridPlanner planner(map_from_rows(rows, 0.05), 0.18);
  const Eigen::Vector2d start(1.0 - 0.18, 0.75);  // touching the wall
  const PlanResult result = planner.plan(start, {0.3, 0.75});
  ASSERT_EQ(result.status, PlanStatus::kOk);
  EXPECT_EQ(result.path.front(), start);
  EXPECT_TRUE(result.path[1].isApprox(Eigen::Vector2d(0.75, 0.75), 1e-12));  // 0.25 m clear, 0.07 m away
  EXPECT_LE((result.path[1] - start).norm(), planner.inflation_radius());
}

// A start in the inflation with no free cell within the inflation radius stays blocked.
TEST(GridPlanner, StartDeepInANarrowSlotIsBlocked) {
  std::vector<std::string> rows(30, std::string(40, '.'));
  for (std::string& row : rows) row[20] = row[28] = '#';  // a slot 0.35 m wide, closed by inflation
  GridPlanner planner(map_from_rows(rows, 0.05), 0.18);
  EXPECT_EQ(planner.plan({1.225, 0.75}, {0.3, 0.75}).status, PlanStatus::kStartBlocked);
}

// ---- Reach

// reachable_from holds exactly the cells a plan from the start reaches: a region that touches the start's
// only at a corner is not among them, since no plan cuts a corner.
TEST(GridPlanner, ReachableFromIsWhereAPlanCanEnd) {
  GridPlanner planner(map_from_rows({"..#.....", "..#.....", "##......", "...#...."}), 0.0, exact_config());
  const Reach reached = planner.reachable_from(at(7, 0));
  for (int j = 0; j < 4; ++j) {
    for (int i = 0; i < 8; ++i) {
      SCOPED_TRACE("cell " + std::to_string(i) + ", " + std::to_string(j));
      EXPECT_EQ(reached.contains(i, j), planner.plan(at(7, 0), at(i, j)).status == PlanStatus::kOk);
    }
  }
  EXPECT_FALSE(reached.contains(0, 3));  // the top-left room, beside (2, 1) only at a corner
  EXPECT_TRUE(reached.contains(0, 0));   // the bottom row, under the wall's gap
  // Row 0 is ".." "#" "....": two runs, both reached.
  ASSERT_EQ(reached.row(0).size(), 2u);
  EXPECT_EQ(reached.row(0)[0].first, 0);
  EXPECT_EQ(reached.row(0)[0].last, 2);
  EXPECT_EQ(reached.row(0)[1].first, 4);
  EXPECT_EQ(reached.row(0)[1].last, 7);
}

// Runs meet where they share a column, at any row: a comb of walls whose teeth reach down from the top
// leaves one region, found whichever tooth's gap the start is in.
TEST(GridPlanner, ReachableFromJoinsRunsOverManyRows) {
  std::vector<std::string> rows = {".#.#.#.#.", ".#.#.#.#.", ".#.#.#.#.", "........."};
  GridPlanner planner(map_from_rows(rows), 0.0, exact_config());
  for (const int start : {0, 4, 8}) {
    const Reach reached = planner.reachable_from(at(start, 3));
    for (int j = 0; j < 4; ++j) {
      for (int i = 0; i < 9; ++i) {
        SCOPED_TRACE("from " + std::to_string(start) + ", cell " + std::to_string(i) + ", " +
                     std::to_string(j));
        EXPECT_EQ(reached.contains(i, j), !planner.blocked(i, j));
      }
    }
  }
}

// A start in the inflation reaches what a plan from it reaches, from the nearest free cell; a blocked
// start reaches nothing.
TEST(GridPlanner, ReachableFromAStartInTheInflation) {
  std::vector<std::string> rows(30, std::string(40, '.'));
  for (std::string& row : rows) row[20] = '#';  // a wall over x 1.00..1.05, the whole height
  GridPlanner planner(map_from_rows(rows, 0.05), 0.18);
  const Reach pushed = planner.reachable_from({1.0 - 0.18, 0.75});
  const Eigen::Vector2i left = *planner.cell_of({0.3, 0.75});
  const Eigen::Vector2i right = *planner.cell_of({1.7, 0.75});
  EXPECT_TRUE(pushed.contains(left.x(), left.y()));
  EXPECT_FALSE(pushed.contains(right.x(), right.y()));
  EXPECT_TRUE(planner.reachable_from({1.025, 0.75}).empty());
}

// cell_of gives a point's cell, and nothing for a point off the grid, its far edges included.
TEST(GridPlanner, CellOfAPoint) {
  GridPlanner planner(map_from_rows({"....", "...."}), 0.0, exact_config());
  EXPECT_EQ(*planner.cell_of({0.35, 0.15}), Eigen::Vector2i(3, 1));
  EXPECT_FALSE(planner.cell_of({0.4, 0.1}));
  EXPECT_FALSE(planner.cell_of({0.1, 0.2}));
  EXPECT_FALSE(planner.cell_of({-0.01, 0.1}));
}

// ---- Copies

// A copy plans as the original does and keeps tiles of its own: changing it leaves the original as it was.
TEST(GridPlanner, CopyPlansAlikeAndOwnsItsTiles) {
  GridPlanner original(map_from_rows({"........", ".######.", "........"}), 0.0, exact_config());
  const PlanResult before = original.plan(at(0, 0), at(7, 2));
  GridPlanner copy = original;
  EXPECT_EQ(copy.plan(at(0, 0), at(7, 2)).path, before.path);
  Memory memory = fine_memory(8, 3);
  memory.store(0, {1, 1}, conditioning::CellState(100.0));
  copy.set_learned_cost(conditioning::layer_cost_map(memory, 0));
  EXPECT_GT(copy.plan(at(0, 0), at(7, 2)).cost, before.cost - 1e-12);
  const PlanResult again = original.plan(at(0, 0), at(7, 2));
  EXPECT_EQ(again.path, before.path);
  EXPECT_EQ(again.cost, before.cost);
}

}  // namespace
}  // namespace groundhog::planning
