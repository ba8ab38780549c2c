#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <numbers>
#include <queue>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <groundhog/conditioning/memory.h>
#include <groundhog/core/occupancy_grid.h>
#include <groundhog/planning/grid_planner.h>

namespace groundhog::planning {
namespace {

using conditioning::CellIndex;
using conditioning::Grid;
using conditioning::LayerKeying;
using conditioning::Memory;

constexpr double kSqrt2 = std::numbers::sqrt2;
constexpr double kInf = std::numeric_limits<double>::infinity();

// A map from rows drawn top row first: '.' free, '#' occupied, '?' unknown.
OccupancyGrid map_from_rows(const std::vector<std::string>& top_first, double resolution = 0.1,
                            Eigen::Vector2d origin = Eigen::Vector2d::Zero()) {
  const int height = static_cast<int>(top_first.size());
  const int width = static_cast<int>(top_first.front().size());
  std::vector<Occupancy> cells;
  for (int j = 0; j < height; ++j) {
    for (const char c : top_first[static_cast<std::size_t>(height - 1 - j)]) {
      cells.push_back(c == '.' ? Occupancy::kFree : c == '#' ? Occupancy::kOccupied : Occupancy::kUnknown);
    }
  }
  return OccupancyGrid(width, height, resolution, origin, std::move(cells));
}

// No inflation: the planning grid is the map, cell for cell.
PlannerConfig exact_config(double v_weight = 4.0, double forbid_above = 101.0) {
  PlannerConfig config;
  config.inflation_margin = 0.0;
  config.v_weight = v_weight;
  config.forbid_above = forbid_above;
  return config;
}

// The centre of planning cell (i, j) of a 0.1 m grid at the origin.
Eigen::Vector2d at(int i, int j) { return {0.1 * (i + 0.5), 0.1 * (j + 0.5)}; }

// A memory of 0.1 m cells aligned with the planning grid, so that each planning cell has its own V.
Memory fine_memory(int cols, int rows) {
  return Memory(Grid({0.0, 0.0}, 0.1, cols, rows), LayerKeying::kHourOfDay);
}

// Whether a path's points include the centre of cell (i, j).
bool visits(const PlanResult& result, int i, int j) {
  return std::any_of(result.path.begin(), result.path.end(),
                     [&](const Eigen::Vector2d& p) { return (p - at(i, j)).norm() < 1e-9; });
}

// Distance from a point to an axis-aligned rectangle.
double distance_to_box(const Eigen::Vector2d& p, const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) {
  const double dx = std::max({0.0, lo.x() - p.x(), p.x() - hi.x()});
  const double dy = std::max({0.0, lo.y() - p.y(), p.y() - hi.y()});
  return std::hypot(dx, dy);
}

// The smallest distance from a point to a map cell that is not free, or to the map's edge.
double clearance(const OccupancyGrid& map, const Eigen::Vector2d& p) {
  const Eigen::Vector2d q = p - map.origin();
  double best = std::min({q.x(), q.y(), map.size().x() - q.x(), map.size().y() - q.y()});
  for (int b = 0; b < map.height(); ++b) {
    for (int a = 0; a < map.width(); ++a) {
      if (map.traversable(a, b)) continue;
      const Eigen::Vector2d lo = map.origin() + map.resolution() * Eigen::Vector2d(a, b);
      best = std::min(best, distance_to_box(p, lo, lo + Eigen::Vector2d::Constant(map.resolution())));
    }
  }
  return best;
}

// ---- Brute force, for checking the planner: Dijkstra by scanning every cell, on the planner's own grid.

struct BruteForce {
  PlanStatus status = PlanStatus::kNoPath;
  double cost = kInf;
};

double dijkstra(const GridPlanner& planner, int si, int sj, int gi, int gj, bool avoid_forbidden) {
  const int w = planner.width();
  const int h = planner.height();
  const auto passable = [&](int i, int j) {
    return i >= 0 && j >= 0 && i < w && j < h && !planner.blocked(i, j) &&
           !(avoid_forbidden && planner.forbidden(i, j));
  };
  std::vector<double> dist(static_cast<std::size_t>(w * h), kInf);
  std::vector<bool> done(dist.size(), false);
  using Entry = std::pair<double, int>;  // distance, cell
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  dist[static_cast<std::size_t>(sj * w + si)] = 0.0;
  open.emplace(0.0, sj * w + si);
  while (!open.empty()) {
    const int best = open.top().second;
    open.pop();
    if (done[best]) continue;
    done[best] = true;
    const int i = best % w;
    const int j = best / w;
    if (i == gi && j == gj) return dist[best];
    for (int dj = -1; dj <= 1; ++dj) {
      for (int di = -1; di <= 1; ++di) {
        if ((di == 0 && dj == 0) || !passable(i + di, j + dj)) continue;
        if (di != 0 && dj != 0 && (!passable(i + di, j) || !passable(i, j + dj))) continue;
        const double step = (di != 0 && dj != 0 ? 0.1 * kSqrt2 : 0.1);
        const double next = dist[best] + step * (1.0 + static_cast<double>(planner.learned(i + di, j + dj)));
        const int k = (j + dj) * w + (i + di);
        if (next < dist[k]) {
          dist[k] = next;
          open.emplace(next, k);
        }
      }
    }
  }
  return kInf;
}

BruteForce brute_force(const GridPlanner& planner, int si, int sj, int gi, int gj) {
  if (planner.blocked(si, sj)) return {PlanStatus::kStartBlocked, kInf};
  if (planner.blocked(gi, gj)) return {PlanStatus::kGoalBlocked, kInf};
  if (const double cost = dijkstra(planner, si, sj, gi, gj, true); cost < kInf)
    return {PlanStatus::kOk, cost};
  if (const double cost = dijkstra(planner, si, sj, gi, gj, false); cost < kInf) {
    return {PlanStatus::kOkThroughForbidden, cost};
  }
  return {PlanStatus::kNoPath, kInf};
}

// Checks that a result's points, taken as cells (repeats merged), form a legal path, and returns its cost
// recomputed from the grid.
double check_path(const GridPlanner& planner, const PlanResult& result) {
  double cost = 0.0;
  std::vector<Eigen::Vector2i> cells;
  for (const Eigen::Vector2d& p : result.path) {
    const Eigen::Vector2i c(static_cast<int>(std::floor(p.x() / 0.1)),
                            static_cast<int>(std::floor(p.y() / 0.1)));
    if (cells.empty() || cells.back() != c) cells.push_back(c);
  }
  for (std::size_t k = 0; k < cells.size(); ++k) {
    const Eigen::Vector2i c = cells[k];
    EXPECT_FALSE(planner.blocked(c.x(), c.y()));
    if (k == 0) continue;
    const Eigen::Vector2i d = c - cells[k - 1];
    EXPECT_TRUE(d.cwiseAbs().maxCoeff() == 1) << "cells " << k - 1 << " and " << k << " are not neighbours";
    if (d.x() != 0 && d.y() != 0) {
      EXPECT_FALSE(planner.blocked(cells[k - 1].x() + d.x(), cells[k - 1].y())) << "corner cut";
      EXPECT_FALSE(planner.blocked(cells[k - 1].x(), cells[k - 1].y() + d.y())) << "corner cut";
    }
    cost += (d.x() != 0 && d.y() != 0 ? 0.1 * kSqrt2 : 0.1) *
            (1.0 + static_cast<double>(planner.learned(c.x(), c.y())));
  }
  return cost;
}

// A memory over w x h planning cells of 0.1 m, of cells `cell` [m] wide, each holding a random V with
// probability p.
Memory random_memory(int w, int h, double p, std::mt19937& rng, double cell = 0.1) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const auto cols = static_cast<std::int32_t>(std::ceil(0.1 * w / cell - 1e-9));
  const auto rows = static_cast<std::int32_t>(std::ceil(0.1 * h / cell - 1e-9));
  Memory memory(Grid({0.0, 0.0}, cell, cols, rows), LayerKeying::kHourOfDay);
  for (std::int32_t j = 0; j < rows; ++j) {
    for (std::int32_t i = 0; i < cols; ++i) {
      if (unit(rng) < p) memory.touch(0, {i, j}).v = 100.0 * unit(rng);
    }
  }
  return memory;
}

// Plans from cell s to cell g and checks the status, the cost and the path against brute force; true when
// there was a path.
bool matches_brute_force(GridPlanner& planner, Eigen::Vector2i s, Eigen::Vector2i g, int trial) {
  const PlanResult result = planner.plan(at(s.x(), s.y()), at(g.x(), g.y()));
  const BruteForce expected = brute_force(planner, s.x(), s.y(), g.x(), g.y());
  EXPECT_EQ(result.status, expected.status) << "trial " << trial;
  if (!result.ok() || result.status != expected.status) return false;
  EXPECT_NEAR(result.cost, expected.cost, 1e-9) << "trial " << trial;
  EXPECT_NEAR(check_path(planner, result), result.cost, 1e-9) << "trial " << trial;
  return true;
}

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
  EXPECT_EQ(find_problem(PlannerConfig{}), "");
  PlannerConfig config;
  config.resolution = 0.0;
  EXPECT_EQ(find_problem(config), "resolution must be > 0");
  config = {};
  config.inflation_margin = -0.1;
  EXPECT_EQ(find_problem(config), "inflation_margin must be >= 0");
  config = {};
  config.v_weight = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(find_problem(config), "v_weight must be >= 0");
  config = {};
  config.forbid_above = 0.0;
  EXPECT_EQ(find_problem(config), "forbid_above must be > 0");
}

// ---- Optimal paths checked by hand

// A straight run of nine moves costs 0.9 m, and the path is the ten cell centres.
TEST(GridPlanner, StraightRunCostsItsLength) {
  GridPlanner planner(map_from_rows({"..........", "..........", ".........."}), 0.0, exact_config());
  const PlanResult result = planner.plan(at(0, 1), at(9, 1));
  ASSERT_EQ(result.status, PlanStatus::kOk);
  EXPECT_NEAR(result.cost, 0.9, 1e-12);
  EXPECT_NEAR(result.length, 0.9, 1e-12);
  ASSERT_EQ(result.path.size(), 10u);
  for (int i = 0; i < 10; ++i)
    EXPECT_TRUE(result.path[static_cast<std::size_t>(i)].isApprox(at(i, 1), 1e-12));
}

// Two diagonal and two straight moves: 0.1 (2 sqrt 2 + 2).
TEST(GridPlanner, DiagonalMovesCostSqrt2) {
  GridPlanner planner(map_from_rows({".....", ".....", ".....", ".....", "....."}), 0.0, exact_config());
  const PlanResult result = planner.plan(at(0, 0), at(4, 2));
  ASSERT_EQ(result.status, PlanStatus::kOk);
  EXPECT_NEAR(result.cost, 0.1 * (2.0 * kSqrt2 + 2.0), 1e-12);
}

// Round a wall: down the side column, with the diagonals that do not cut its corners: 0.1 (4 + 2 sqrt 2).
TEST(GridPlanner, OptimalAroundAWall) {
  GridPlanner planner(map_from_rows({".....", ".....", ".###.", ".....", "....."}), 0.0, exact_config());
  const PlanResult result = planner.plan(at(2, 0), at(2, 4));
  ASSERT_EQ(result.status, PlanStatus::kOk);
  EXPECT_NEAR(result.cost, 0.1 * (4.0 + 2.0 * kSqrt2), 1e-12);
  EXPECT_TRUE(visits(result, 0, 2) || visits(result, 4, 2));
}

// A diagonal move past a blocked cell is refused: two straight moves instead of one diagonal.
TEST(GridPlanner, DoesNotCutCorners) {
  GridPlanner planner(map_from_rows({"..", ".#"}), 0.0, exact_config());
  const PlanResult result = planner.plan(at(0, 0), at(1, 1));
  ASSERT_EQ(result.status, PlanStatus::kOk);
  EXPECT_NEAR(result.cost, 0.2, 1e-12);
  EXPECT_TRUE(visits(result, 0, 1));
}

// Two cells touching only at a corner are not connected.
TEST(GridPlanner, DiagonalGapIsNoPath) {
  GridPlanner planner(map_from_rows({"#.", ".#"}), 0.0, exact_config());
  const PlanResult result = planner.plan(at(0, 0), at(1, 1));
  EXPECT_EQ(result.status, PlanStatus::kNoPath);
  EXPECT_TRUE(result.path.empty());
}

// The path starts at the exact start, ends at the exact goal, and counts expansions.
TEST(GridPlanner, PathRunsFromExactStartToExactGoal) {
  GridPlanner planner(map_from_rows({".....", ".....", "....."}), 0.0, exact_config());
  const Eigen::Vector2d start(0.02, 0.13);
  const Eigen::Vector2d goal(0.48, 0.27);
  const PlanResult result = planner.plan(start, goal);
  ASSERT_EQ(result.status, PlanStatus::kOk);
  EXPECT_EQ(result.path.front(), start);
  EXPECT_EQ(result.path.back(), goal);
  EXPECT_TRUE(result.path[1].isApprox(at(0, 1), 1e-12));
  EXPECT_TRUE(result.path[result.path.size() - 2].isApprox(at(4, 2), 1e-12));
  EXPECT_GT(result.expanded, 0);
  double length = 0.0;
  for (std::size_t k = 1; k < result.path.size(); ++k) length += (result.path[k] - result.path[k - 1]).norm();
  EXPECT_NEAR(result.length, length, 1e-12);
}

// Start and goal in the same cell: cost 0, a path of the two points.
TEST(GridPlanner, StartAndGoalInOneCell) {
  GridPlanner planner(map_from_rows({"...", "..."}), 0.0, exact_config());
  const PlanResult result = planner.plan({0.12, 0.11}, {0.18, 0.19});
  ASSERT_EQ(result.status, PlanStatus::kOk);
  EXPECT_EQ(result.cost, 0.0);
  EXPECT_EQ(result.path.size(), 3u);  // start, the cell's centre, goal
}

// A second plan on the same planner, with the buffers reused, gives the same result.
TEST(GridPlanner, PlansAreRepeatable) {
  GridPlanner planner(map_from_rows({".......", ".#####.", ".......", "##.####", "......."}), 0.0,
                      exact_config());
  const PlanResult first = planner.plan(at(0, 0), at(6, 4));
  planner.plan(at(6, 4), at(0, 2));
  const PlanResult again = planner.plan(at(0, 0), at(6, 4));
  ASSERT_TRUE(first.ok());
  EXPECT_EQ(first.cost, again.cost);
  EXPECT_EQ(first.path, again.path);
  EXPECT_EQ(first.expanded, again.expanded);
}

// On many random grids with random learned costs and forbidden cells, the planner finds what Dijkstra
// finds: the same status, the same optimal cost, along a legal path of that cost.
TEST(GridPlanner, MatchesBruteForceDijkstraOnRandomGrids) {
  std::mt19937 rng(20240601);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int paths = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const int w = 3 + static_cast<int>(rng() % 16);
    const int h = 3 + static_cast<int>(rng() % 16);
    const double p_blocked = 0.35 * unit(rng);
    std::vector<std::string> rows(static_cast<std::size_t>(h), std::string(static_cast<std::size_t>(w), '.'));
    for (std::string& row : rows) {
      for (char& c : row) c = unit(rng) < p_blocked ? (unit(rng) < 0.5 ? '#' : '?') : '.';
    }
    const double forbid_above = trial % 3 == 0 ? 60.0 : 101.0;
    GridPlanner planner(map_from_rows(rows), 0.0, exact_config(8.0 * unit(rng), forbid_above));
    planner.set_learned_cost(random_memory(w, h, 0.3, rng), 0);
    const int si = static_cast<int>(rng() % w), sj = static_cast<int>(rng() % h);
    const int gi = static_cast<int>(rng() % w), gj = static_cast<int>(rng() % h);
    paths += matches_brute_force(planner, {si, sj}, {gi, gj}, trial) ? 1 : 0;
  }
  EXPECT_GT(paths, 100);  // enough of the trials had a path to compare
}

// On grids of several search tiles, the planner still finds Dijkstra's optimal cost along a legal path,
// with paths crossing from tile to tile.
TEST(GridPlanner, MatchesDijkstraAcrossTiles) {
  std::mt19937 rng(77);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const int w = 2 * GridPlanner::kTileSide + 23;
  const int h = 2 * GridPlanner::kTileSide + 9;
  int paths = 0;
  for (int trial = 0; trial < 12; ++trial) {
    std::vector<std::string> rows(static_cast<std::size_t>(h), std::string(static_cast<std::size_t>(w), '.'));
    for (std::string& row : rows) {
      for (char& c : row) c = unit(rng) < 0.25 ? '#' : '.';
    }
    GridPlanner planner(map_from_rows(rows), 0.0, exact_config(4.0, trial % 2 == 0 ? 60.0 : 101.0));
    planner.set_learned_cost(random_memory(w, h, 0.3, rng, 0.4), 0);
    const int si = static_cast<int>(rng() % 20), sj = static_cast<int>(rng() % 20);
    const int gi = w - 1 - static_cast<int>(rng() % 20), gj = h - 1 - static_cast<int>(rng() % 20);
    paths += matches_brute_force(planner, {si, sj}, {gi, gj}, trial) ? 1 : 0;
  }
  EXPECT_GT(paths, 4);
}

// A short plan on a large open map allocates the few tiles it reaches, not the map: far less than the
// 16 B a cell a dense grid would take.
TEST(GridPlanner, SearchAllocatesOnlyTheTilesItReaches) {
  const int side = 2000;  // 200 m of 0.1 m cells
  const OccupancyGrid map(side, side, 0.1, Eigen::Vector2d::Zero(),
                          std::vector<Occupancy>(static_cast<std::size_t>(side) * side, Occupancy::kFree));
  GridPlanner planner(map, 0.18);
  EXPECT_EQ(planner.tile_count(), 0u);
  const PlanResult result = planner.plan({50.05, 50.05}, {52.05, 51.05});
  ASSERT_TRUE(result.ok());
  EXPECT_LE(planner.tile_count(), 4u);
  const double cells = static_cast<double>(side) * side;
  EXPECT_LT(static_cast<double>(planner.allocated_bytes()), 0.5 * cells);  // under 4 bits a cell
}

// A copy plans as the original does and keeps tiles of its own: changing it leaves the original as it was.
TEST(GridPlanner, CopyPlansAlikeAndOwnsItsTiles) {
  GridPlanner original(map_from_rows({"........", ".######.", "........"}), 0.0, exact_config());
  const PlanResult before = original.plan(at(0, 0), at(7, 2));
  GridPlanner copy = original;
  EXPECT_EQ(copy.plan(at(0, 0), at(7, 2)).path, before.path);
  Memory memory = fine_memory(8, 3);
  memory.touch(0, {1, 1}).v = 100.0;
  copy.set_learned_cost(memory, 0);
  EXPECT_GT(copy.plan(at(0, 0), at(7, 2)).cost, before.cost - 1e-12);
  const PlanResult again = original.plan(at(0, 0), at(7, 2));
  EXPECT_EQ(again.path, before.path);
  EXPECT_EQ(again.cost, before.cost);
}

// The learned cost and temporary obstacles change plans the same whether the search's tiles were
// allocated before they were set or after; clearing them restores the first plan.
TEST(GridPlanner, ChangesReachTilesAllocatedBefore) {
  const std::vector<std::string> rows(90, std::string(150, '.'));
  Memory memory = fine_memory(150, 90);
  for (int j = 20; j < 70; ++j) memory.touch(0, {75, j}).v = 80.0;
  PlannerConfig config = exact_config(4.0, 70.0);
  GridPlanner early(map_from_rows(rows), 0.0, config);
  GridPlanner late(map_from_rows(rows), 0.0, config);
  const Eigen::Vector2d start = at(10, 45);
  const Eigen::Vector2d goal = at(140, 45);
  const PlanResult first = early.plan(start, goal);  // allocates the tiles along the row
  early.set_learned_cost(memory, 0);
  late.set_learned_cost(memory, 0);
  early.add_temporary_obstacle(at(40, 45), 0.3);
  late.add_temporary_obstacle(at(40, 45), 0.3);
  const PlanResult a = early.plan(start, goal);
  const PlanResult b = late.plan(start, goal);
  EXPECT_EQ(a.status, PlanStatus::kOk);
  EXPECT_EQ(a.path, b.path);
  EXPECT_EQ(a.cost, b.cost);
  EXPECT_GT(a.cost, first.cost);
  early.clear_learned_cost();
  early.clear_temporary_obstacles();
  const PlanResult cleared = early.plan(start, goal);
  EXPECT_EQ(cleared.path, first.path);
  EXPECT_EQ(cleared.cost, first.cost);
}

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

// Unknown map cells block like occupied ones.
TEST(GridPlanner, UnknownCellsBlock) {
  GridPlanner planner(map_from_rows({"..?..", "..?..", "..?.."}), 0.0, exact_config());
  EXPECT_EQ(planner.plan(at(0, 1), at(4, 1)).status, PlanStatus::kNoPath);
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

// ---- Learned cost

// A memory cell of 0.4 m stamps v_weight * V / 100 into the 16 planning cells whose centres it holds;
// clearing, or setting another layer, removes it.
TEST(GridPlanner, LearnedCostStampsCellsByTheirCentres) {
  GridPlanner planner(OccupancyGrid(20, 20, 0.1, {0.0, 0.0}, std::vector<Occupancy>(400, Occupancy::kFree)),
                      0.0, exact_config(4.0));
  Memory memory(Grid({0.0, 0.0}, 0.4, 5, 5), LayerKeying::kHourOfDay);
  memory.touch(3, {1, 2}).v = 50.0;
  planner.set_learned_cost(memory, 3);
  int stamped = 0;
  for (int j = 0; j < 20; ++j) {
    for (int i = 0; i < 20; ++i) {
      const bool inside = i >= 4 && i < 8 && j >= 8 && j < 12;
      EXPECT_EQ(planner.learned(i, j), inside ? 2.0f : 0.0f) << i << ", " << j;
      stamped += inside ? 1 : 0;
    }
  }
  EXPECT_EQ(stamped, 16);
  planner.set_learned_cost(memory, 4);
  EXPECT_EQ(planner.learned(5, 9), 0.0f);
  planner.set_learned_cost(memory, 3);
  planner.clear_learned_cost();
  EXPECT_EQ(planner.learned(5, 9), 0.0f);
}

// A memory grid offset from the map stamps by centre all the same.
TEST(GridPlanner, LearnedCostOnAnOffsetMemoryGrid) {
  GridPlanner planner(OccupancyGrid(10, 10, 0.1, {0.0, 0.0}, std::vector<Occupancy>(100, Occupancy::kFree)),
                      0.0, exact_config(1.0));
  Memory memory(Grid({0.13, 0.13}, 0.4, 2, 2), LayerKeying::kHourOfDay);
  memory.touch(0, {0, 0}).v = 100.0;  // covers 0.13..0.53: centres 0.15 .. 0.45
  planner.set_learned_cost(memory, 0);
  EXPECT_EQ(planner.learned(0, 1), 0.0f);
  EXPECT_EQ(planner.learned(1, 1), 1.0f);
  EXPECT_EQ(planner.learned(4, 4), 1.0f);
  EXPECT_EQ(planner.learned(5, 4), 0.0f);
}

// learned_along sums the extra cost of the cells of a path's points.
TEST(GridPlanner, LearnedAlongSumsThePathsCells) {
  GridPlanner planner(map_from_rows({".....", "....."}), 0.0, exact_config(2.0));
  Memory memory = fine_memory(5, 2);
  memory.touch(0, {2, 0}).v = 50.0;
  memory.touch(0, {3, 0}).v = 25.0;
  planner.set_learned_cost(memory, 0);
  const std::vector<Eigen::Vector2d> path = {at(1, 0), at(2, 0), at(3, 0), at(3, 1), {-1.0, 0.0}};
  EXPECT_NEAR(planner.learned_along(path), 1.0 + 0.5, 1e-7);
}

// The corridor of the next tests: a straight way of eight moves through (4, 2), or a detour of twelve.
const std::vector<std::string> kCorridor = {".........", ".#######.", ".........", ".#######.", "........."};

// A V = 100 cell on the straight way costs 0.8 + 0.1 * 5 = 1.3 with v_weight 5: the 1.2 detour wins.
TEST(GridPlanner, LearnedCostDetoursAroundAHighVCell) {
  GridPlanner planner(map_from_rows(kCorridor), 0.0, exact_config(5.0));
  Memory memory = fine_memory(9, 5);
  memory.touch(0, {4, 2}).v = 100.0;
  planner.set_learned_cost(memory, 0);
  const PlanResult result = planner.plan(at(0, 2), at(8, 2));
  ASSERT_EQ(result.status, PlanStatus::kOk);
  EXPECT_NEAR(result.cost, 1.2, 1e-9);
  EXPECT_FALSE(visits(result, 4, 2));
}

// With v_weight 3 the same cell costs 0.8 + 0.3 = 1.1, less than the detour: the path goes through it.
TEST(GridPlanner, LearnedCostGoesThroughWhenTheDetourCostsMore) {
  GridPlanner planner(map_from_rows(kCorridor), 0.0, exact_config(3.0));
  Memory memory = fine_memory(9, 5);
  memory.touch(0, {4, 2}).v = 100.0;
  planner.set_learned_cost(memory, 0);
  const PlanResult result = planner.plan(at(0, 2), at(8, 2));
  ASSERT_EQ(result.status, PlanStatus::kOk);
  EXPECT_NEAR(result.cost, 1.1, 1e-9);
  EXPECT_TRUE(visits(result, 4, 2));
}

// A cell above forbid_above is avoided even when going through it would cost less.
TEST(GridPlanner, ForbiddenCellIsAvoidedWhenThereIsAnotherWay) {
  GridPlanner planner(map_from_rows(kCorridor), 0.0, exact_config(0.0, 50.0));
  Memory memory = fine_memory(9, 5);
  memory.touch(0, {4, 2}).v = 60.0;
  planner.set_learned_cost(memory, 0);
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
  memory.touch(0, {4, 1}).v = 50.0;  // at the threshold: forbidden
  planner.set_learned_cost(memory, 0);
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
  memory.touch(0, {4, 0}).v = 90.0;
  planner.set_learned_cost(memory, 0);
  EXPECT_EQ(planner.plan(at(0, 0), at(4, 0)).status, PlanStatus::kOkThroughForbidden);
}

// ---- rasterize_static_world

// Cells of a raster that are not free, as (i, j) pairs, row-major.
std::vector<Eigen::Vector2i> blocked_cells(const OccupancyGrid& grid) {
  std::vector<Eigen::Vector2i> result;
  for (int j = 0; j < grid.height(); ++j) {
    for (int i = 0; i < grid.width(); ++i) {
      if (!grid.traversable(i, j)) result.emplace_back(i, j);
    }
  }
  return result;
}

// Whether segment ab meets the closed box [lo, hi] (Liang-Barsky clipping).
bool segment_meets_box(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& lo,
                       const Eigen::Vector2d& hi) {
  double t0 = 0.0;
  double t1 = 1.0;
  const Eigen::Vector2d d = b - a;
  for (int axis = 0; axis < 2; ++axis) {
    if (d[axis] == 0.0) {
      if (a[axis] < lo[axis] || a[axis] > hi[axis]) return false;
      continue;
    }
    double ta = (lo[axis] - a[axis]) / d[axis];
    double tb = (hi[axis] - a[axis]) / d[axis];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  return true;
}

// The area of a convex polygon clipped to a box (Sutherland-Hodgman).
double overlap_area(std::vector<Eigen::Vector2d> polygon, const Eigen::Vector2d& lo,
                    const Eigen::Vector2d& hi) {
  for (int side = 0; side < 4; ++side) {
    const int axis = side % 2;
    const double limit = side < 2 ? lo[axis] : hi[axis];
    const auto inside = [&](const Eigen::Vector2d& p) {
      return side < 2 ? p[axis] >= limit : p[axis] <= limit;
    };
    std::vector<Eigen::Vector2d> clipped;
    for (std::size_t k = 0; k < polygon.size(); ++k) {
      const Eigen::Vector2d& p = polygon[k];
      const Eigen::Vector2d& q = polygon[(k + 1) % polygon.size()];
      if (inside(p)) clipped.push_back(p);
      if (inside(p) != inside(q)) clipped.push_back(p + (q - p) * ((limit - p[axis]) / (q[axis] - p[axis])));
    }
    polygon = std::move(clipped);
    if (polygon.empty()) return 0.0;
  }
  double area = 0.0;
  for (std::size_t k = 0; k < polygon.size(); ++k) {
    const Eigen::Vector2d& p = polygon[k];
    const Eigen::Vector2d& q = polygon[(k + 1) % polygon.size()];
    area += p.x() * q.y() - q.x() * p.y();
  }
  return 0.5 * std::abs(area);
}

// An axis-aligned wall at mid-row marks that row's cells from its first to its last, no more.
TEST(RasterizeStaticWorld, AxisAlignedWall) {
  sim::WorldConfig world;
  world.walls.push_back({{0.25, 0.55}, {0.75, 0.55}});
  const OccupancyGrid grid =
      rasterize_static_world(world, Eigen::AlignedBox2d(Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 1)), 0.1);
  ASSERT_EQ(grid.width(), 10);
  std::vector<Eigen::Vector2i> expected;
  for (int i = 2; i <= 7; ++i) expected.emplace_back(i, 5);
  EXPECT_EQ(blocked_cells(grid), expected);
}

// A slanted wall marks every cell it passes through (a supercover line), checked cell by cell.
TEST(RasterizeStaticWorld, SlantedWallMarksEveryCellItCrosses) {
  const Eigen::AlignedBox2d bounds(Eigen::Vector2d(-0.3, 0.1), Eigen::Vector2d(1.2, 1.4));
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> x(-0.5, 1.4), y(-0.1, 1.6);
  for (int trial = 0; trial < 50; ++trial) {
    sim::WorldConfig world;
    const Eigen::Vector2d a(x(rng), y(rng));
    const Eigen::Vector2d b(x(rng), y(rng));
    world.walls.push_back({a, b});
    const OccupancyGrid grid = rasterize_static_world(world, bounds, 0.1);
    for (int j = 0; j < grid.height(); ++j) {
      for (int i = 0; i < grid.width(); ++i) {
        const Eigen::Vector2d lo = bounds.min() + 0.1 * Eigen::Vector2d(i, j);
        const bool meets = segment_meets_box(a, b, lo, lo + Eigen::Vector2d::Constant(0.1));
        EXPECT_EQ(grid.at(i, j) == Occupancy::kOccupied, meets)
            << "trial " << trial << " cell " << i << ", " << j;
      }
    }
  }
}

// A wall along a cell edge marks the cells on both sides.
TEST(RasterizeStaticWorld, WallOnACellEdgeMarksBothSides) {
  sim::WorldConfig world;
  world.walls.push_back({{0.3, 0.05}, {0.3, 0.15}});
  const OccupancyGrid grid = rasterize_static_world(
      world, Eigen::AlignedBox2d(Eigen::Vector2d(0, 0), Eigen::Vector2d(0.5, 0.2)), 0.1);
  const std::vector<Eigen::Vector2i> expected = {{2, 0}, {3, 0}, {2, 1}, {3, 1}};
  EXPECT_EQ(blocked_cells(grid), expected);
}

// A rectangle obstacle marks exactly the cells it overlaps.
TEST(RasterizeStaticWorld, RectangleObstacle) {
  sim::WorldConfig world;
  world.obstacles.push_back({{{0.22, 0.22}, {0.58, 0.22}, {0.58, 0.38}, {0.22, 0.38}}});
  const OccupancyGrid grid =
      rasterize_static_world(world, Eigen::AlignedBox2d(Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 1)), 0.1);
  std::vector<Eigen::Vector2i> expected;
  for (int j = 2; j <= 3; ++j) {
    for (int i = 2; i <= 5; ++i) expected.emplace_back(i, j);
  }
  EXPECT_EQ(blocked_cells(grid), expected);
}

// A convex obstacle marks every cell whose area it overlaps, and no cell it does not at least touch.
TEST(RasterizeStaticWorld, ConvexObstacleMarksEveryCellItOverlaps) {
  const Eigen::AlignedBox2d bounds(Eigen::Vector2d(0, 0), Eigen::Vector2d(2, 2));
  sim::WorldConfig world;
  const std::vector<Eigen::Vector2d> hexagon = {{0.52, 0.31}, {1.41, 0.47}, {1.73, 1.02},
                                                {1.33, 1.66}, {0.61, 1.52}, {0.27, 0.93}};
  world.obstacles.push_back({hexagon});
  const OccupancyGrid grid = rasterize_static_world(world, bounds, 0.1);
  int marked = 0;
  for (int j = 0; j < grid.height(); ++j) {
    for (int i = 0; i < grid.width(); ++i) {
      const Eigen::Vector2d lo = 0.1 * Eigen::Vector2d(i, j);
      const Eigen::Vector2d hi = lo + Eigen::Vector2d::Constant(0.1);
      const bool is_marked = grid.at(i, j) == Occupancy::kOccupied;
      marked += is_marked ? 1 : 0;
      const Eigen::Vector2d touch = Eigen::Vector2d::Constant(1e-6);
      if (overlap_area(hexagon, lo, hi) > 1e-12) {
        EXPECT_TRUE(is_marked) << i << ", " << j;
      } else if (overlap_area(hexagon, lo - touch, hi + touch) == 0.0) {
        EXPECT_FALSE(is_marked) << i << ", " << j;
      }
    }
  }
  EXPECT_GT(marked, 80);
}

// A 5 cm map resampled to 10 cm: a cell is occupied when any map cell in it is, else unknown when any is.
TEST(RasterizeStaticWorld, ResamplesTheMapToACoarserGrid) {
  sim::WorldConfig world;
  world.map = std::make_shared<const OccupancyGrid>(map_from_rows({"....", "...?", "....", ".#.."}, 0.05));
  const OccupancyGrid grid = rasterize_static_world(
      world, Eigen::AlignedBox2d(Eigen::Vector2d(0, 0), Eigen::Vector2d(0.2, 0.2)), 0.1);
  ASSERT_EQ(grid.width(), 2);
  EXPECT_EQ(grid.at(0, 0), Occupancy::kOccupied);
  EXPECT_EQ(grid.at(1, 0), Occupancy::kFree);
  EXPECT_EQ(grid.at(0, 1), Occupancy::kFree);
  EXPECT_EQ(grid.at(1, 1), Occupancy::kUnknown);
}

// A 10 cm map resampled to 4 cm, offset: each cell takes the worst map cell it overlaps.
TEST(RasterizeStaticWorld, ResamplesTheMapToAFinerGrid) {
  sim::WorldConfig world;
  world.map = std::make_shared<const OccupancyGrid>(
      map_from_rows({"..", "#."}, 0.1));  // occupied over 0..0.1 x 0..0.1
  const OccupancyGrid grid = rasterize_static_world(
      world, Eigen::AlignedBox2d(Eigen::Vector2d(0, 0), Eigen::Vector2d(0.2, 0.2)), 0.04);
  ASSERT_EQ(grid.width(), 5);
  for (int j = 0; j < 5; ++j) {
    for (int i = 0; i < 5; ++i) {
      EXPECT_EQ(grid.at(i, j), i <= 2 && j <= 2 ? Occupancy::kOccupied : Occupancy::kFree) << i << ", " << j;
    }
  }
}

// Beyond a map's edge is unknown; without a map it is free.
TEST(RasterizeStaticWorld, BeyondTheMapIsUnknown) {
  sim::WorldConfig world;
  world.map = std::make_shared<const OccupancyGrid>(map_from_rows({"..", ".."}, 0.1));
  const Eigen::AlignedBox2d bounds(Eigen::Vector2d(-0.15, 0.0), Eigen::Vector2d(0.25, 0.2));
  const OccupancyGrid grid = rasterize_static_world(world, bounds, 0.1);
  ASSERT_EQ(grid.width(), 4);
  EXPECT_EQ(grid.at(0, 0), Occupancy::kUnknown);  // wholly beyond
  EXPECT_EQ(grid.at(1, 0), Occupancy::kUnknown);  // half on the map, half beyond
  EXPECT_EQ(grid.at(2, 0), Occupancy::kFree);
  EXPECT_EQ(grid.at(2, 1), Occupancy::kFree);
  EXPECT_EQ(grid.at(3, 1), Occupancy::kUnknown);
  world.map.reset();
  EXPECT_EQ(rasterize_static_world(world, bounds, 0.1).count(Occupancy::kFree), 8);
}

// Boxes, hazards and crowds are what the robot learns about: not drawn.
TEST(RasterizeStaticWorld, LeavesOutBoxesHazardsAndCrowds) {
  sim::WorldConfig world;
  sim::BoxConfig box;
  box.name = "box";
  box.placements.push_back(Pose2(0.5, 0.5, 0.0));
  world.boxes.push_back(box);
  world.hazards.push_back({"hole", {{0.1, 0.1}, {0.4, 0.1}, {0.4, 0.4}, {0.1, 0.4}}});
  const OccupancyGrid grid =
      rasterize_static_world(world, Eigen::AlignedBox2d(Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 1)), 0.1);
  EXPECT_EQ(grid.count(Occupancy::kFree), 100);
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

// The raster of the corridor world plans from the start through the doorway.
TEST(RasterizeStaticWorld, CorridorWorldPlans) {
  sim::WorldConfig world;
  world.walls = {
      {{0.0, 0.0}, {4.0, 0.0}}, {{4.0, 0.0}, {4.0, 3.8}}, {{4.0, 3.8}, {0.0, 3.8}}, {{0.0, 3.8}, {0.0, 0.0}}};
  world.obstacles.push_back({{{0.0, 2.05}, {1.29, 2.05}, {1.29, 2.53}, {0.0, 2.53}}});
  world.obstacles.push_back({{{2.61, 2.05}, {4.0, 2.05}, {4.0, 2.53}, {2.61, 2.53}}});
  const Eigen::AlignedBox2d bounds(Eigen::Vector2d(-0.1, -0.1), Eigen::Vector2d(4.1, 3.9));
  GridPlanner planner(rasterize_static_world(world, bounds, 0.05), 0.18);
  const PlanResult result = planner.plan({1.95, 0.6}, {0.6, 3.2});
  ASSERT_EQ(result.status, PlanStatus::kOk);
  for (const Eigen::Vector2d& p : result.path) {
    if (p.y() > 2.0 && p.y() < 2.6) {
      EXPECT_TRUE(p.x() > 1.29 + 0.18 && p.x() < 2.61 - 0.18);  // through the doorway
    }
  }
}

}  // namespace
}  // namespace groundhog::planning
