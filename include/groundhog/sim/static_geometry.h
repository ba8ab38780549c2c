#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include <groundhog/core/occupancy_grid.h>

namespace groundhog::sim {

/// An axis-aligned rectangle in the world frame [m].
struct Rect {
  Eigen::Vector2d min = Eigen::Vector2d::Zero();
  Eigen::Vector2d max = Eigen::Vector2d::Zero();
};

/// Covers every blocked cell (occupied, and unknown when `unknown_blocks`) with few, disjoint, axis-aligned
/// rectangles: greedy maximal rectangles, row by row, so that a map becomes a few hundred Box2D fixtures
/// instead of one per pixel. Together the rectangles cover exactly the blocked cells.
std::vector<Rect> merge_blocked_cells(const OccupancyGrid& grid, bool unknown_blocks = true);

/// What a map holds, the first thing to check on a new one: its cells by kind, and how many rectangles make
/// its blocked cells solid (each a Box2D fixture; the world adds four edges round the map).
struct MapSummary {
  std::int64_t free = 0;
  std::int64_t occupied = 0;
  std::int64_t unknown = 0;
  std::size_t solid_rectangles = 0;
};
MapSummary summarize_map(const OccupancyGrid& map, bool unknown_blocks = true);

}  // namespace groundhog::sim
