#pragma once

#include <span>
#include <vector>

#include <Eigen/Core>

#include <groundhog/planning/grid_planner.h>

namespace groundhog::planning {

/// Pulls a grid path taut, as a person steering by eye drives it: each vertex is joined to the farthest one
/// after it that a straight segment reaches through planning cells that are not blocked, cost no more
/// learned V than the cells it cuts out and are not avoided (GridPlanner::avoided) unless those were. The
/// result keeps the path's ends, hugs the corners it bends round (at the planner's inflation radius) and is
/// never longer than the input.
std::vector<Eigen::Vector2d> pull_taut(const GridPlanner& planner, std::span<const Eigen::Vector2d> path);

/// What a straight segment may cross.
struct SegmentLimit {
  float max_learned = 0.0f;  ///< the dearest learned cost allowed (GridPlanner::learned)
  bool avoided_ok = false;   ///< whether avoided cells may be crossed
};

/// Whether the segment a-b [m] crosses only planning cells that are not blocked and within `limit`. Every
/// cell the segment touches counts, corners included.
bool segment_clear(const GridPlanner& planner, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                   const SegmentLimit& limit);

}  // namespace groundhog::planning
