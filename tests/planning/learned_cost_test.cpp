#include <algorithm>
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

using conditioning::Grid;
using conditioning::LayerKeying;
using conditioning::Memory;
using test::at;
using test::exact_config;
using test::fine_memory;
using test::kCorridor;
using test::map_from_rows;
using test::visits;

// A memory cell of 0.4 m stamps v_weight * V / lambda_present (100) into the 16 planning cells whose centres
// it holds; clearing, or setting another layer, removes it.
TEST(GridPlanner, LearnedCostStampsCellsByTheirCentres) {
  GridPlanner planner(OccupancyGrid(20, 20, 0.1, {0.0, 0.0}, std::vector<Occupancy>(400, Occupancy::kFree)),
                      0.0, exact_config(4.0));
  Memory memory(Grid({0.0, 0.0}, 0.4, 5, 5), LayerKeying::kHourOfDay);
  memory.store(3, {1, 2}, conditioning::CellState(50.0));
  planner.set_learned_cost(conditioning::layer_cost_map(memory, 3));
  int stamped = 0;
  for (int j = 0; j < 20; ++j) {
    for (int i = 0; i < 20; ++i) {
      const bool inside = i >= 4 && i < 8 && j >= 8 && j < 12;
      EXPECT_EQ(planner.learned(i, j), inside ? 2.0f : 0.0f) << i << ", " << j;
      stamped += inside ? 1 : 0;
    }
  }
  EXPECT_EQ(stamped, 16);
  planner.set_learned_cost(conditioning::layer_cost_map(memory, 4));
  EXPECT_EQ(planner.learned(5, 9), 0.0f);
  planner.set_learned_cost(conditioning::layer_cost_map(memory, 3));
  planner.clear_learned_cost();
  EXPECT_EQ(planner.learned(5, 9), 0.0f);
}

// A memory grid offset from the map stamps by centre all the same.
TEST(GridPlanner, LearnedCostOnAnOffsetMemoryGrid) {
  GridPlanner planner(OccupancyGrid(10, 10, 0.1, {0.0, 0.0}, std::vector<Occupancy>(100, Occupancy::kFree)),
                      0.0, exact_config(1.0));
  Memory memory(Grid({0.13, 0.13}, 0.4, 2, 2), LayerKeying::kHourOfDay);
  memory.store(0, {0, 0}, conditioning::CellState(100.0));  // covers 0.13..0.53: centres 0.15 .. 0.45
  planner.set_learned_cost(conditioning::layer_cost_map(memory, 0));
  EXPECT_EQ(planner.learned(0, 1), 0.0f);
  EXPECT_EQ(planner.learned(1, 1), 1.0f);
  EXPECT_EQ(planner.learned(4, 4), 1.0f);
  EXPECT_EQ(planner.learned(5, 4), 0.0f);
}

// V is normalised by the lambda_present it is given: with 50, a V of 25 costs what a V of 50 costs with
// the default 100.
TEST(GridPlanner, LearnedCostIsNormalisedByLambdaPresent) {
  GridPlanner planner(map_from_rows({".....", "....."}), 0.0, exact_config(4.0));
  Memory memory = fine_memory(5, 2);
  memory.store(0, {2, 0}, conditioning::CellState(25.0));
  planner.set_learned_cost(conditioning::layer_cost_map(memory, 0));
  EXPECT_EQ(planner.learned(2, 0), 1.0f);
  planner.set_learned_cost(conditioning::layer_cost_map(memory, 0), 50.0);
  EXPECT_EQ(planner.learned(2, 0), 2.0f);
}

// With spread_learned, a memory cell also stamps the planning cells whose centres lie within the robot's
// radius of its square, not only those it holds.
TEST(GridPlanner, SpreadLearnedCostReachesTheRobotsRadius) {
  PlannerConfig config = exact_config(4.0);
  config.spread_learned = true;
  const OccupancyGrid map(20, 20, 0.1, {0.0, 0.0}, std::vector<Occupancy>(400, Occupancy::kFree));
  GridPlanner planner(map, 0.17, config);
  Memory memory(Grid({0.0, 0.0}, 0.4, 5, 5), LayerKeying::kHourOfDay);
  memory.store(
      0, {1, 1},
      conditioning::CellState(50.0));  // the square 0.4..0.8 m: centres 0.25..0.95 m are within 0.17 m of it
  planner.set_learned_cost(conditioning::layer_cost_map(memory, 0));
  for (int i = 0; i < 20; ++i) {
    const bool near = i >= 2 && i <= 9;
    EXPECT_EQ(planner.learned(i, 5), near ? 2.0f : 0.0f) << i;
    EXPECT_EQ(planner.learned(5, i), near ? 2.0f : 0.0f) << i;
  }
}

// cost_along charges each cell a path crosses its length times (1 + its extra cost), as A* does.
TEST(GridPlanner, CostAlongChargesEveryCellCrossed) {
  GridPlanner planner(map_from_rows({".....", "....."}), 0.0, exact_config(2.0));
  Memory memory = fine_memory(5, 2);
  memory.store(0, {2, 0}, conditioning::CellState(50.0));
  memory.store(0, {3, 0}, conditioning::CellState(25.0));
  planner.set_learned_cost(conditioning::layer_cost_map(memory, 0));
  const double r = planner.resolution();
  // One straight leg from the left edge of cell 0 to the right edge of cell 4 along row 0: cells 2 and 3
  // cost 2 and 1.5 times their length.
  const Eigen::Vector2d half(0.5 * r, 0.0);
  const std::vector<Eigen::Vector2d> leg = {at(0, 0) - half, at(4, 0) + half};
  EXPECT_NEAR(planner.cost_along(leg), r * (1.0 + 1.0 + 2.0 + 1.5 + 1.0), 1e-6);
  // Free row 1 costs its length.
  const std::vector<Eigen::Vector2d> free_row = {at(0, 1) - half, at(4, 1) + half};
  EXPECT_NEAR(planner.cost_along(free_row), 5.0 * r, 1e-6);
}

// A one-cell gap between two remembered cells is no way through: with spread_learned and the TurtleBot's
// radius, the gap's planning cells cost what its neighbours cost, and a path across the row of cells goes
// round its east end, not through the gap; without it, it takes the gap.
TEST(GridPlanner, SpreadLearnedClosesAOneCellGap) {
  const OccupancyGrid map(60, 32, 0.1, {0.0, 0.0}, std::vector<Occupancy>(60 * 32, Occupancy::kFree));
  Memory memory(Grid({0.0, 0.0}, 0.4, 15, 8), LayerKeying::kHourOfDay);
  for (int x = 1; x <= 8; ++x) {
    if (x != 4)
      memory.store(0, {x, 4},
                   conditioning::CellState(100.0));  // a row of remembered cells with a gap at x = 4
  }
  const Eigen::Vector2d below(1.8, 0.6);
  const Eigen::Vector2d above(1.8, 2.8);
  const auto crosses_gap = [](const PlanResult& r) {
    return std::any_of(r.path.begin(), r.path.end(), [](const Eigen::Vector2d& p) {
      return p.x() > 1.6 && p.x() < 2.0 && p.y() > 1.6 && p.y() < 2.0;
    });
  };
  PlannerConfig config = exact_config(10.0);
  GridPlanner centre_rule(map, 0.18, config);
  centre_rule.set_learned_cost(conditioning::layer_cost_map(memory, 0));
  const PlanResult through = centre_rule.plan(below, above);
  ASSERT_TRUE(through.ok());
  EXPECT_TRUE(crosses_gap(through));
  config.spread_learned = true;
  GridPlanner spread(map, 0.18, config);
  spread.set_learned_cost(conditioning::layer_cost_map(memory, 0));
  for (int i = 16; i <= 19; ++i) EXPECT_EQ(spread.learned(i, 18), 10.0f) << i;  // the gap's cells
  const PlanResult round = spread.plan(below, above);
  ASSERT_TRUE(round.ok());
  EXPECT_FALSE(crosses_gap(round));
}

// A planner over kCorridor whose cell (4, 2), on the straight way, holds V.
GridPlanner corridor_with_v(const PlannerConfig& config, double v) {
  GridPlanner planner(map_from_rows(kCorridor), 0.0, config);
  Memory memory = fine_memory(9, 5);
  memory.store(0, {4, 2}, conditioning::CellState(v));
  planner.set_learned_cost(conditioning::layer_cost_map(memory, 0));
  return planner;
}

// A V = 100 cell on the straight way costs 0.8 + 0.1 * 5 = 1.3 with v_weight 5: the 1.2 detour wins.
TEST(GridPlanner, LearnedCostDetoursAroundAHighVCell) {
  GridPlanner planner = corridor_with_v(exact_config(5.0), 100.0);
  const PlanResult result = planner.plan(at(0, 2), at(8, 2));
  ASSERT_EQ(result.status, PlanStatus::kOk);
  EXPECT_NEAR(result.cost, 1.2, 1e-9);
  EXPECT_FALSE(visits(result, 4, 2));
}

// With v_weight 3 the same cell costs 0.8 + 0.3 = 1.1, less than the detour: the path goes through it.
TEST(GridPlanner, LearnedCostGoesThroughWhenTheDetourCostsMore) {
  GridPlanner planner = corridor_with_v(exact_config(3.0), 100.0);
  const PlanResult result = planner.plan(at(0, 2), at(8, 2));
  ASSERT_EQ(result.status, PlanStatus::kOk);
  EXPECT_NEAR(result.cost, 1.1, 1e-9);
  EXPECT_TRUE(visits(result, 4, 2));
}

// A cell above forbid_above is avoided even when going through it would cost less.
TEST(GridPlanner, ForbiddenCellIsAvoidedWhenThereIsAnotherWay) {
  GridPlanner planner = corridor_with_v(exact_config(0.0, 50.0), 60.0);
  EXPECT_TRUE(planner.forbidden(4, 2));
  const PlanResult result = planner.plan(at(0, 2), at(8, 2));
  ASSERT_EQ(result.status, PlanStatus::kOk);
  EXPECT_NEAR(result.cost, 1.2, 1e-9);
}

// When the only way is through a forbidden cell, the path takes it and says so.
TEST(GridPlanner, ForbiddenCellIsUsedWhenThereIsNoOtherWay) {
  GridPlanner planner(map_from_rows({"#########", "#########", ".........", "#########"}), 0.0,
                      exact_config(0.0, 50.0));
  Memory memory = fine_memory(9, 4);
  memory.store(0, {4, 1}, conditioning::CellState(50.0));  // at the threshold: forbidden
  planner.set_learned_cost(conditioning::layer_cost_map(memory, 0));
  const PlanResult result = planner.plan(at(0, 1), at(8, 1));
  ASSERT_EQ(result.status, PlanStatus::kOkThroughForbidden);
  EXPECT_NEAR(result.cost, 0.8, 1e-9);
  planner.clear_learned_cost();
  EXPECT_EQ(planner.plan(at(0, 1), at(8, 1)).status, PlanStatus::kOk);
}

// A goal in a forbidden cell is reached through it.
TEST(GridPlanner, ForbiddenGoalIsReachedThroughForbidden) {
  GridPlanner planner(map_from_rows({".....", "....."}), 0.0, exact_config(0.0, 50.0));
  Memory memory = fine_memory(5, 2);
  memory.store(0, {4, 0}, conditioning::CellState(90.0));
  planner.set_learned_cost(conditioning::layer_cost_map(memory, 0));
  EXPECT_EQ(planner.plan(at(0, 0), at(4, 0)).status, PlanStatus::kOkThroughForbidden);
}

}  // namespace
}  // namespace groundhog::planning
