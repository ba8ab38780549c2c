#pragma once

// What the planning tests share: maps drawn as text, the planner's settings without inflation, cells of a
// 0.1 m grid at the origin.

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include <groundhog/conditioning/memory.h>
#include <groundhog/core/occupancy_grid.h>
#include <groundhog/planning/grid_planner.h>

namespace groundhog::planning::test {

inline constexpr double kSqrt2 = std::numbers::sqrt2;

// A map from rows drawn top row first: '.' free, '#' occupied, '?' unknown.
inline OccupancyGrid map_from_rows(const std::vector<std::string>& top_first, double resolution = 0.1,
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
inline PlannerConfig exact_config(double v_weight = 4.0, double forbid_above = 101.0) {
  PlannerConfig config;
  config.inflation_margin = 0.0;
  config.v_weight = v_weight;
  config.forbid_above = forbid_above;
  return config;
}

// The centre of planning cell (i, j) of a 0.1 m grid at the origin.
inline Eigen::Vector2d at(int i, int j) { return {0.1 * (i + 0.5), 0.1 * (j + 0.5)}; }

// A memory of 0.1 m cells aligned with the planning grid, so that each planning cell has its own V.
inline conditioning::Memory fine_memory(int cols, int rows) {
  return conditioning::Memory(conditioning::Grid({0.0, 0.0}, 0.1, cols, rows),
                              conditioning::LayerKeying::kHourOfDay);
}

// A corridor of 0.1 m cells: a straight way of eight moves from (0, 2) to (8, 2) through (4, 2), or a
// detour of twelve.
inline const std::vector<std::string> kCorridor = {".........", ".#######.", ".........", ".#######.",
                                                   "........."};

// Whether a path's points include the centre of cell (i, j).
inline bool visits(const PlanResult& result, int i, int j) {
  return std::any_of(result.path.begin(), result.path.end(),
                     [&](const Eigen::Vector2d& p) { return (p - at(i, j)).norm() < 1e-9; });
}

// The smallest distance from a point to a map cell that is not free, or to the map's edge [m].
inline double clearance(const OccupancyGrid& map, const Eigen::Vector2d& p) {
  const Eigen::Vector2d q = p - map.origin();
  double best = std::min({q.x(), q.y(), map.size().x() - q.x(), map.size().y() - q.y()});
  for (int b = 0; b < map.height(); ++b) {
    for (int a = 0; a < map.width(); ++a) {
      if (map.traversable(a, b)) continue;
      const Eigen::Vector2d lo = map.origin() + map.resolution() * Eigen::Vector2d(a, b);
      const Eigen::Vector2d hi = lo + Eigen::Vector2d::Constant(map.resolution());
      const double dx = std::max({0.0, lo.x() - p.x(), p.x() - hi.x()});
      const double dy = std::max({0.0, lo.y() - p.y(), p.y() - hi.y()});
      best = std::min(best, std::hypot(dx, dy));
    }
  }
  return best;
}

}  // namespace groundhog::planning::test
