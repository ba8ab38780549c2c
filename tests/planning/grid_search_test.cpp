#include <bit>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <queue>
#include <random>
#include <string>
#include <utility>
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
using test::kSqrt2;
using test::map_from_rows;
using test::visits;

constexpr double kInf = std::numeric_limits<double>::infinity();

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
      if (unit(rng) < p) memory.store(0, {i, j}, conditioning::CellState(100.0 * unit(rng)));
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

// ---- The search order, for checking that the planner breaks ties between equal costs as it always has

// A* as the planner runs it, on a binary heap: the smallest f = g + heuristic first, and of equal f the
// entry queued last; an entry's f is raised to the f of the cell being expanded when rounding put it
// below; the moves relaxed in the order +x, -x, +y, -y, +x+y, -x+y, +x-y, -x-y. Returns the cells from
// start to goal, empty when there is no path; `cost` gets the goal's g.
std::vector<Eigen::Vector2i> reference_search(const GridPlanner& planner, Eigen::Vector2i s,
                                              Eigen::Vector2i g, double& cost) {
  const int w = planner.width();
  const int h = planner.height();
  const double straight = planner.resolution();
  const double diagonal = straight * kSqrt2;
  const auto open = [&](int i, int j) { return !planner.blocked(i, j); };  // blocked() is defined one beyond
  const auto heuristic = [&](int i, int j) {
    const int dx = std::abs(i - g.x());
    const int dy = std::abs(j - g.y());
    const int lo = std::min(dx, dy);
    return straight * (dx + dy - 2 * lo) + diagonal * lo;
  };
  const auto id = [w](int i, int j) { return static_cast<std::size_t>(j) * w + i; };
  std::vector<double> dist(static_cast<std::size_t>(w) * h, kInf);
  std::vector<int> from(dist.size(), -1);
  std::vector<bool> done(dist.size(), false);
  struct Entry {
    std::uint64_t key;  // the bits of f, which order as f does
    std::uint64_t seq;
    int i, j;
  };
  const auto later = [](const Entry& a, const Entry& b) {
    return a.key > b.key || (a.key == b.key && a.seq < b.seq);
  };
  std::priority_queue<Entry, std::vector<Entry>, decltype(later)> queue(later);
  std::uint64_t pushed = 0;
  dist[id(s.x(), s.y())] = 0.0;
  queue.push({std::bit_cast<std::uint64_t>(heuristic(s.x(), s.y())), pushed++, s.x(), s.y()});
  static constexpr int kDi[8] = {1, -1, 0, 0, 1, -1, 1, -1};
  static constexpr int kDj[8] = {0, 0, 1, -1, 1, 1, -1, -1};
  while (!queue.empty()) {
    const Entry top = queue.top();
    queue.pop();
    if (done[id(top.i, top.j)]) continue;
    done[id(top.i, top.j)] = true;
    if (top.i == g.x() && top.j == g.y()) {
      cost = dist[id(top.i, top.j)];
      std::vector<Eigen::Vector2i> cells = {g};
      for (std::size_t c = id(g.x(), g.y()); from[c] >= 0;) {
        c = static_cast<std::size_t>(from[c]);
        cells.emplace_back(static_cast<int>(c) % w, static_cast<int>(c) / w);
      }
      return {cells.rbegin(), cells.rend()};
    }
    bool free[4];
    for (int k = 0; k < 4; ++k) free[k] = open(top.i + kDi[k], top.j + kDj[k]);
    for (int k = 0; k < 8; ++k) {
      const int i = top.i + kDi[k];
      const int j = top.j + kDj[k];
      if (k < 4 ? !free[k] : !(free[kDi[k] > 0 ? 0 : 1] && free[kDj[k] > 0 ? 2 : 3] && open(i, j))) continue;
      if (done[id(i, j)]) continue;
      const double next = dist[id(top.i, top.j)] +
                          (k < 4 ? straight : diagonal) * (1.0 + static_cast<double>(planner.learned(i, j)));
      if (next >= dist[id(i, j)]) continue;
      dist[id(i, j)] = next;
      from[id(i, j)] = static_cast<int>(id(top.i, top.j));
      queue.push({std::max(std::bit_cast<std::uint64_t>(next + heuristic(i, j)), top.key), pushed++, i, j});
    }
  }
  return {};
}

// The cells of a planned path, repeats merged.
std::vector<Eigen::Vector2i> cells_of(const GridPlanner& planner, const PlanResult& result) {
  std::vector<Eigen::Vector2i> cells;
  for (const Eigen::Vector2d& p : result.path) {
    const Eigen::Vector2d q = (p - planner.origin()) / planner.resolution();
    const Eigen::Vector2i c(static_cast<int>(std::floor(q.x())), static_cast<int>(std::floor(q.y())));
    if (cells.empty() || cells.back() != c) cells.push_back(c);
  }
  return cells;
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
    planner.set_learned_cost(conditioning::layer_cost_map(random_memory(w, h, 0.3, rng), 0));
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
    planner.set_learned_cost(conditioning::layer_cost_map(random_memory(w, h, 0.3, rng, 0.4), 0));
    const int si = static_cast<int>(rng() % 20), sj = static_cast<int>(rng() % 20);
    const int gi = w - 1 - static_cast<int>(rng() % 20), gj = h - 1 - static_cast<int>(rng() % 20);
    paths += matches_brute_force(planner, {si, sj}, {gi, gj}, trial) ? 1 : 0;
  }
  EXPECT_GT(paths, 4);
}

// Plans on random grids of several tiles with learned cost in patches, v_weight up to `max_weight`, and
// checks each against the reference order, cell for cell and to the last bit of the cost; the number of
// trials that had a path.
int paths_as_the_reference_order(std::uint32_t seed, double max_weight) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int paths = 0;
  for (int trial = 0; trial < 24; ++trial) {
    const int w = 20 + static_cast<int>(rng() % 130);
    const int h = 20 + static_cast<int>(rng() % 130);
    const double p_blocked = trial % 3 == 0 ? 0.0 : 0.3 * unit(rng);
    std::vector<std::string> rows(static_cast<std::size_t>(h), std::string(static_cast<std::size_t>(w), '.'));
    for (std::string& row : rows) {
      for (char& c : row) c = unit(rng) < p_blocked ? '#' : '.';
    }
    GridPlanner planner(map_from_rows(rows), 0.0, exact_config(max_weight * unit(rng)));
    planner.set_learned_cost(
        conditioning::layer_cost_map(random_memory(w, h, trial % 4 == 0 ? 0.0 : 0.2, rng, 0.4), 0));
    const Eigen::Vector2i s(static_cast<int>(rng() % w), static_cast<int>(rng() % h));
    const Eigen::Vector2i g(static_cast<int>(rng() % w), static_cast<int>(rng() % h));
    if (planner.blocked(s.x(), s.y()) || planner.blocked(g.x(), g.y())) continue;
    double cost = kInf;
    const std::vector<Eigen::Vector2i> expected = reference_search(planner, s, g, cost);
    const PlanResult result = planner.plan(at(s.x(), s.y()), at(g.x(), g.y()));
    EXPECT_EQ(result.ok(), !expected.empty()) << "trial " << trial;
    if (!result.ok() || expected.empty()) continue;
    EXPECT_EQ(cells_of(planner, result), expected) << "trial " << trial;
    EXPECT_EQ(result.cost, cost) << "trial " << trial;
    ++paths;
  }
  return paths;
}

// Of the many paths of equal cost on open ground, the planner picks the one the reference order picks.
TEST(GridPlanner, BreaksTiesAsTheReferenceOrder) { EXPECT_GT(paths_as_the_reference_order(4242, 4.0), 12); }

// The same where a step into a cell of high V raises f by hundreds of steps' length, beyond the buckets the
// queue keeps in its ring: the entries kept aside come back in the same order. On ground of one high V
// everywhere every step goes beyond the ring, among paths of equal cost in every direction.
TEST(GridPlanner, BreaksTiesAsTheReferenceOrderUnderSteepCosts) {
  EXPECT_GT(paths_as_the_reference_order(4343, 1000.0), 12);
  const int side = 70;
  Memory memory(Grid({0.0, 0.0}, 0.4, side / 4 + 1, side / 4 + 1), LayerKeying::kHourOfDay);
  for (std::int32_t j = 0; j <= side / 4; ++j) {
    for (std::int32_t i = 0; i <= side / 4; ++i) memory.store(0, {i, j}, conditioning::CellState(50.0));
  }
  GridPlanner planner(map_from_rows(std::vector<std::string>(side, std::string(side, '.'))), 0.0,
                      exact_config(1000.0));
  planner.set_learned_cost(conditioning::layer_cost_map(memory, 0));
  std::mt19937 rng(17);
  for (int trial = 0; trial < 6; ++trial) {
    const Eigen::Vector2i s(static_cast<int>(rng() % side), static_cast<int>(rng() % side));
    const Eigen::Vector2i g(static_cast<int>(rng() % side), static_cast<int>(rng() % side));
    double cost = kInf;
    const std::vector<Eigen::Vector2i> expected = reference_search(planner, s, g, cost);
    const PlanResult result = planner.plan(at(s.x(), s.y()), at(g.x(), g.y()));
    ASSERT_TRUE(result.ok()) << "trial " << trial;
    EXPECT_EQ(cells_of(planner, result), expected) << "trial " << trial;
    EXPECT_EQ(result.cost, cost) << "trial " << trial;
  }
}

// ---- Keeping the last path (PlannerConfig::reuse_plan)

PlannerConfig reusing_config(double v_weight, double forbid_above) {
  PlannerConfig config = exact_config(v_weight, forbid_above);
  config.reuse_plan = true;
  return config;
}

// After random changes of V, on the path and off it, up and down, cells new and cells gone, a planner that
// may keep its last path finds what a fresh planner finds: the same status and cost, along a legal path of
// that cost; and it did keep paths, and searched again, each many times.
TEST(GridPlanner, KeptPathsCostWhatFreshPlansCost) {
  std::mt19937 rng(9001);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int kept = 0;
  int searched = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const int w = 20 + static_cast<int>(rng() % 90);
    const int h = 20 + static_cast<int>(rng() % 90);
    std::vector<std::string> rows(static_cast<std::size_t>(h), std::string(static_cast<std::size_t>(w), '.'));
    for (std::string& row : rows) {
      for (char& c : row) c = unit(rng) < 0.2 ? '#' : '.';
    }
    const double cell = trial % 2 == 0 ? 0.1 : 0.4;
    const double forbid_above = trial % 3 == 0 ? 80.0 : 101.0;
    Memory memory = random_memory(w, h, 0.2, rng, cell);
    GridPlanner reusing(map_from_rows(rows), 0.0, reusing_config(4.0, forbid_above));
    const Eigen::Vector2i s(static_cast<int>(rng() % w), static_cast<int>(rng() % h));
    const Eigen::Vector2i g(static_cast<int>(rng() % w), static_cast<int>(rng() % h));
    if (reusing.blocked(s.x(), s.y()) || reusing.blocked(g.x(), g.y())) continue;
    reusing.set_learned_cost(conditioning::layer_cost_map(memory, 0));
    PlanResult last = reusing.plan(at(s.x(), s.y()), at(g.x(), g.y()));
    const conditioning::Grid& grid = memory.grid();
    for (int change = 0; change < 30 && last.ok(); ++change) {
      // A cell near the path or anywhere, its V raised, lowered, cleared or new.
      const Eigen::Vector2d p = unit(rng) < 0.6 ? last.path[rng() % last.path.size()]
                                                : Eigen::Vector2d(0.1 * w * unit(rng), 0.1 * h * unit(rng));
      const auto c = grid.cell_of(p + Eigen::Vector2d(0.3 * (unit(rng) - 0.5), 0.3 * (unit(rng) - 0.5)));
      if (!c) continue;
      const double v = memory.v(0, *c);
      const double r = unit(rng);
      memory.store(0, *c,
                   conditioning::CellState(r < 0.4    ? v + 100.0 * unit(rng)
                                           : r < 0.7  ? v * unit(rng)
                                           : r < 0.85 ? 0.0
                                                      : 100.0 * unit(rng)));
      reusing.set_learned_cost(conditioning::layer_cost_map(memory, 0));
      GridPlanner fresh(map_from_rows(rows), 0.0, exact_config(4.0, forbid_above));
      fresh.set_learned_cost(conditioning::layer_cost_map(memory, 0));
      const PlanResult expected = fresh.plan(at(s.x(), s.y()), at(g.x(), g.y()));
      last = reusing.plan(at(s.x(), s.y()), at(g.x(), g.y()));
      ASSERT_EQ(last.status, expected.status) << "trial " << trial << " change " << change;
      if (!last.ok()) break;
      EXPECT_NEAR(last.cost, expected.cost, 1e-9) << "trial " << trial << " change " << change;
      EXPECT_NEAR(check_path(reusing, last), expected.cost, 1e-9)
          << "trial " << trial << " change " << change;
      if (!last.reused) {
        EXPECT_EQ(last.path, expected.path) << "trial " << trial << " change " << change;
      }
      (last.reused ? kept : searched) += 1;
    }
  }
  EXPECT_GT(kept, 50);
  EXPECT_GT(searched, 50);
}

// V changed where the last search did not look, beyond the walls around start and goal: the kept path is
// the one a fresh search finds, and nothing is expanded.
TEST(GridPlanner, KeepsThePathWhenTheChangeIsBeyondTheSearch) {
  const std::vector<std::string> rows = {"..........#.........", "..........#.........",
                                         "..........#.........", "..........#.........",
                                         "..........#........."};
  Memory memory = fine_memory(20, 5);
  GridPlanner planner(map_from_rows(rows), 0.0, reusing_config(4.0, 101.0));
  planner.set_learned_cost(conditioning::layer_cost_map(memory, 0));
  const PlanResult first = planner.plan(at(0, 0), at(8, 4));
  memory.store(0, {15, 2}, conditioning::CellState(90.0));  // behind the wall, which the search never reaches
  planner.set_learned_cost(conditioning::layer_cost_map(memory, 0));
  const PlanResult again = planner.plan(at(0, 0), at(8, 4));
  GridPlanner fresh(map_from_rows(rows), 0.0, exact_config());
  fresh.set_learned_cost(conditioning::layer_cost_map(memory, 0));
  const PlanResult expected = fresh.plan(at(0, 0), at(8, 4));
  EXPECT_TRUE(again.reused);
  EXPECT_EQ(again.expanded, 0);
  EXPECT_EQ(again.path, expected.path);
  EXPECT_EQ(again.cost, expected.cost);
  EXPECT_EQ(again.path, first.path);
}

// V rising on the path, or falling where the search looked, makes the planner search again.
TEST(GridPlanner, SearchesAgainWhenTheChangeCanMatter) {
  Memory memory = fine_memory(9, 5);
  memory.store(0, {4, 0}, conditioning::CellState(50.0));
  GridPlanner planner(map_from_rows(test::kCorridor), 0.0, reusing_config(8.0, 101.0));
  planner.set_learned_cost(conditioning::layer_cost_map(memory, 0));
  const PlanResult first = planner.plan(at(0, 2), at(8, 2));
  ASSERT_TRUE(visits(first, 4, 2));
  memory.store(0, {4, 2}, conditioning::CellState(90.0));  // on the straight way
  planner.set_learned_cost(conditioning::layer_cost_map(memory, 0));
  const PlanResult risen = planner.plan(at(0, 2), at(8, 2));
  EXPECT_FALSE(risen.reused);
  EXPECT_FALSE(visits(risen, 4, 2));
  memory.store(0, {4, 2}, conditioning::CellState(0.0));  // back as it was: a fall where the search looked
  planner.set_learned_cost(conditioning::layer_cost_map(memory, 0));
  const PlanResult fallen = planner.plan(at(0, 2), at(8, 2));
  EXPECT_FALSE(fallen.reused);
  EXPECT_EQ(fallen.path, first.path);
  EXPECT_EQ(fallen.cost, first.cost);
}

// The other changes a kept path does not outlive: a temporary obstacle added or cleared, the learned cost
// cleared; after each the next plan searches again, and finds what a fresh planner finds. While there are
// cells to avoid (near a temporary obstacle here), no plan is kept.
TEST(GridPlanner, SearchesAgainAfterObstaclesOrTheCostCleared) {
  Memory memory = fine_memory(9, 5);
  memory.store(0, {4, 0}, conditioning::CellState(50.0));
  GridPlanner planner(map_from_rows(test::kCorridor), 0.0, reusing_config(8.0, 101.0));
  planner.set_learned_cost(conditioning::layer_cost_map(memory, 0));
  const auto plan = [&] { return planner.plan(at(0, 2), at(8, 2)); };
  const PlanResult first = plan();
  ASSERT_TRUE(plan().reused);
  planner.add_temporary_obstacle(at(4, 2), 0.05);  // on the straight way
  const PlanResult around = plan();
  EXPECT_FALSE(around.reused);
  EXPECT_FALSE(visits(around, 4, 2));
  EXPECT_FALSE(plan().reused);  // the obstacle's cells are avoided: not kept
  planner.clear_temporary_obstacles();
  const PlanResult cleared = plan();
  EXPECT_FALSE(cleared.reused);
  EXPECT_EQ(cleared.path, first.path);
  ASSERT_TRUE(plan().reused);
  planner.clear_learned_cost();
  const PlanResult uncosted = plan();
  EXPECT_FALSE(uncosted.reused);
  GridPlanner fresh(map_from_rows(test::kCorridor), 0.0, exact_config(8.0, 101.0));
  EXPECT_EQ(uncosted.path, fresh.plan(at(0, 2), at(8, 2)).path);
}

// With forbidden cells no plan is kept: here one that had to go through them, after two searches.
TEST(GridPlanner, APathThroughForbiddenCellsIsNotKept) {
  Memory memory = fine_memory(9, 5);
  for (int j = 0; j < 5; ++j) memory.store(0, {4, j}, conditioning::CellState(90.0));  // across every way
  GridPlanner planner(map_from_rows(test::kCorridor), 0.0, reusing_config(8.0, 80.0));
  planner.set_learned_cost(conditioning::layer_cost_map(memory, 0));
  const PlanResult first = planner.plan(at(0, 2), at(8, 2));
  ASSERT_EQ(first.status, PlanStatus::kOkThroughForbidden);
  const PlanResult again = planner.plan(at(0, 2), at(8, 2));
  EXPECT_FALSE(again.reused);
  EXPECT_EQ(again.status, PlanStatus::kOkThroughForbidden);
  EXPECT_EQ(again.path, first.path);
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

// docs/planning.md: the learned cost takes 24 B a memory cell and its index little more: 10,000 cells of V
// over a 200 m map take about 0.3 MiB.
TEST(GridPlanner, LearnedCostTakesAFewBytesAMemoryCell) {
  const int side = 2000;  // 200 m of 0.1 m cells
  const OccupancyGrid map(side, side, 0.1, Eigen::Vector2d::Zero(),
                          std::vector<Occupancy>(static_cast<std::size_t>(side) * side, Occupancy::kFree));
  GridPlanner planner(map, 0.18);
  const std::size_t before = planner.allocated_bytes();
  conditioning::Memory memory(conditioning::Grid({0.0, 0.0}, 0.4, 500, 500),
                              conditioning::LayerKeying::kHourOfDay);
  for (std::int32_t y = 0; y < 100; ++y) {
    for (std::int32_t x = 0; x < 100; ++x) memory.store(0, {2 * x, 2 * y}, conditioning::CellState(50.0));
  }
  planner.set_learned_cost(conditioning::layer_cost_map(memory, 0));
  const double mib = static_cast<double>(planner.allocated_bytes() - before) / (1024.0 * 1024.0);
  EXPECT_GT(mib, 0.25);
  EXPECT_LT(mib, 0.32);
}

// The learned cost and temporary obstacles change plans the same whether the search's tiles were
// allocated before they were set or after; clearing them restores the first plan.
TEST(GridPlanner, ChangesReachTilesAllocatedBefore) {
  const std::vector<std::string> rows(90, std::string(150, '.'));
  Memory memory = fine_memory(150, 90);
  for (int j = 20; j < 70; ++j) memory.store(0, {75, j}, conditioning::CellState(80.0));
  PlannerConfig config = exact_config(4.0, 70.0);
  GridPlanner early(map_from_rows(rows), 0.0, config);
  GridPlanner late(map_from_rows(rows), 0.0, config);
  const Eigen::Vector2d start = at(10, 45);
  const Eigen::Vector2d goal = at(140, 45);
  const PlanResult first = early.plan(start, goal);  // allocates the tiles along the row
  early.set_learned_cost(conditioning::layer_cost_map(memory, 0));
  late.set_learned_cost(conditioning::layer_cost_map(memory, 0));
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

}  // namespace
}  // namespace groundhog::planning
