#include "bump_obstacles.h"

#include <algorithm>
#include <cmath>

namespace groundhog::planning::detail {
namespace {

// Sets and clears flags of padded cell k in its tile, if it has one.
void update_flags(Tiles& tiles, int stride, std::int32_t k, std::uint32_t set, std::uint32_t clear) {
  const int x = k % stride;
  const int y = k / stride;
  Tile* tile = tiles.find_cell(x, y);
  if (tile == nullptr) return;
  const auto l = static_cast<std::size_t>(tile_local(x, y));
  tile->cell[l].state = (tile->cell[l].state & ~clear) | set;
}

}  // namespace

void BumpObstacles::add(const Eigen::Vector2d& p_W, double radius, const StaticPlanes& planes, Tiles& tiles) {
  const double reach = radius + planes.inflation_radius();
  const double r = planes.resolution();
  const Eigen::Vector2d& origin = planes.origin();
  const int i0 = static_cast<int>(std::floor((p_W.x() - reach - origin.x()) / r));
  const int j0 = static_cast<int>(std::floor((p_W.y() - reach - origin.y()) / r));
  const int i1 = static_cast<int>(std::floor((p_W.x() + reach - origin.x()) / r));
  const int j1 = static_cast<int>(std::floor((p_W.y() + reach - origin.y()) / r));
  for (int j = std::max(j0, 0); j <= std::min(j1, planes.height() - 1); ++j) {
    for (int i = std::max(i0, 0); i <= std::min(i1, planes.width() - 1); ++i) {
      const Eigen::Vector2d centre = origin + r * Eigen::Vector2d(i + 0.5, j + 0.5);
      if ((centre - p_W).norm() > reach) continue;
      const auto k = static_cast<std::int32_t>(planes.index(i, j));
      cells_.push_back(k);
      update_flags(tiles, planes.stride(), k, kBumped, 0);
    }
  }
  std::sort(cells_.begin(), cells_.end());
  cells_.erase(std::unique(cells_.begin(), cells_.end()), cells_.end());
}

void BumpObstacles::clear(const StaticPlanes& planes, Tiles& tiles) {
  for (const std::int32_t k : cells_) update_flags(tiles, planes.stride(), k, 0, kBumped);
  cells_.clear();
}

void BumpObstacles::stamp(Tile& tile, int stride, int x0, int y0, int x1, int y1) const {
  if (cells_.empty()) return;
  for (int y = y0; y < y1; ++y) {
    // The cells of row y within [x0, x1): one run of the sorted list.
    const std::int64_t lo = static_cast<std::int64_t>(y) * stride + x0;
    const std::int64_t hi = static_cast<std::int64_t>(y) * stride + x1;
    for (auto it = std::lower_bound(cells_.begin(), cells_.end(), lo,
                                    [](std::int32_t c, std::int64_t v) { return c < v; });
         it != cells_.end() && *it < hi; ++it) {
      tile.cell[static_cast<std::size_t>(((y - y0) << kTileShift) | static_cast<int>(*it - lo))].state |=
          kBumped;
    }
  }
}

}  // namespace groundhog::planning::detail
