#pragma once

// The temporary obstacles a bump or a wheel drop leaves for the rest of an errand; private to the planning
// module.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "search_tiles.h"
#include "static_planes.h"

namespace groundhog::planning::detail {

// The padded cells near a temporary obstacle, as a sorted list: few, and gone after the errand.
class BumpObstacles {
 public:
  // Adds the cells whose centre lies within radius + the inflation radius of p_W [m], in the tiles too.
  void add(const Eigen::Vector2d& p_W, double radius, const StaticPlanes& planes, Tiles& tiles);
  // Takes every cell out, of the tiles too.
  void clear(const StaticPlanes& planes, Tiles& tiles);

  bool empty() const { return cells_.empty(); }
  bool contains(std::int32_t cell) const { return std::binary_search(cells_.begin(), cells_.end(), cell); }
  // Flags the cells in the tile of padded cells [x0, x1) x [y0, y1), just added, of a grid of `stride`
  // padded columns.
  void stamp(Tile& tile, int stride, int x0, int y0, int x1, int y1) const;

  std::size_t bytes() const { return cells_.capacity() * sizeof(std::int32_t); }  // [B]

 private:
  std::vector<std::int32_t> cells_;
};

}  // namespace groundhog::planning::detail
