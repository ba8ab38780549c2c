#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

#include <groundhog/planning/taut_path.h>

namespace groundhog::planning {
namespace {

// Whether a planning cell may be crossed: on the grid, not blocked, within the limit.
bool cell_clear(const GridPlanner& planner, int i, int j, const SegmentLimit& limit) {
  if (i < 0 || j < 0 || i >= planner.width() || j >= planner.height()) return false;
  return !planner.blocked(i, j) && planner.learned(i, j) <= limit.max_learned &&
         (limit.avoided_ok || !planner.avoided(i, j));
}

// What the cells holding the vertices first..last of a path cross: a shortcut may cross no worse.
SegmentLimit limit_between(const GridPlanner& planner, std::span<const Eigen::Vector2d> path,
                           std::size_t first, std::size_t last) {
  SegmentLimit limit;
  for (std::size_t k = first; k <= last; ++k) {
    const Eigen::Vector2d g = (path[k] - planner.origin()) / planner.resolution();
    const int i = static_cast<int>(std::floor(g.x()));
    const int j = static_cast<int>(std::floor(g.y()));
    if (i >= 0 && j >= 0 && i < planner.width() && j < planner.height()) {
      limit.max_learned = std::max(limit.max_learned, planner.learned(i, j));
      limit.avoided_ok = limit.avoided_ok || planner.avoided(i, j);
    }
  }
  return limit;
}

}  // namespace

bool segment_clear(const GridPlanner& planner, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                   const SegmentLimit& limit) {
  // A supercover walk (Amanatides and Woo) in grid units: every cell the segment touches, both cells where
  // it passes exactly through a corner.
  const Eigen::Vector2d p = (a - planner.origin()) / planner.resolution();
  const Eigen::Vector2d q = (b - planner.origin()) / planner.resolution();
  int i = static_cast<int>(std::floor(p.x()));
  int j = static_cast<int>(std::floor(p.y()));
  const int i_end = static_cast<int>(std::floor(q.x()));
  const int j_end = static_cast<int>(std::floor(q.y()));
  const Eigen::Vector2d d = q - p;
  const int step_i = d.x() > 0.0 ? 1 : -1;
  const int step_j = d.y() > 0.0 ? 1 : -1;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const double dt_i = d.x() != 0.0 ? 1.0 / std::abs(d.x()) : kInf;
  const double dt_j = d.y() != 0.0 ? 1.0 / std::abs(d.y()) : kInf;
  double t_i = d.x() != 0.0 ? (d.x() > 0.0 ? (i + 1 - p.x()) : (p.x() - i)) * dt_i : kInf;
  double t_j = d.y() != 0.0 ? (d.y() > 0.0 ? (j + 1 - p.y()) : (p.y() - j)) * dt_j : kInf;
  if (!cell_clear(planner, i, j, limit)) return false;
  const int steps = std::abs(i_end - i) + std::abs(j_end - j);
  for (int n = 0; n < steps && (i != i_end || j != j_end); ++n) {
    constexpr double kCorner = 1e-12;  // crossings this close in t meet at a corner
    if (std::abs(t_i - t_j) < kCorner) {
      // Through a corner: both side cells are touched, then the diagonal one.
      if (!cell_clear(planner, i + step_i, j, limit) || !cell_clear(planner, i, j + step_j, limit))
        return false;
      i += step_i;
      j += step_j;
      t_i += dt_i;
      t_j += dt_j;
      ++n;
    } else if (t_i < t_j) {
      i += step_i;
      t_i += dt_i;
    } else {
      j += step_j;
      t_j += dt_j;
    }
    if (!cell_clear(planner, i, j, limit)) return false;
  }
  return true;
}

std::vector<Eigen::Vector2d> pull_taut(const GridPlanner& planner, std::span<const Eigen::Vector2d> path) {
  std::vector<Eigen::Vector2d> taut;
  if (path.empty()) return taut;
  taut.push_back(path.front());
  std::size_t anchor = 0;
  while (anchor + 1 < path.size()) {
    // The farthest vertex a clear segment reaches; the next one always does, being the grid path's own step.
    std::size_t reach = anchor + 1;
    for (std::size_t k = path.size() - 1; k > anchor + 1; --k) {
      if (segment_clear(planner, path[anchor], path[k], limit_between(planner, path, anchor, k))) {
        reach = k;
        break;
      }
    }
    taut.push_back(path[reach]);
    anchor = reach;
  }
  return taut;
}

}  // namespace groundhog::planning
