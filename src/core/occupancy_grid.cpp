#include <algorithm>
#include <cassert>
#include <cmath>

#include <groundhog/core/occupancy_grid.h>

namespace groundhog {

OccupancyGrid::OccupancyGrid(int width, int height, double resolution, Eigen::Vector2d origin,
                             std::vector<Occupancy> cells)
    : width_(width),
      height_(height),
      resolution_(resolution),
      origin_(std::move(origin)),
      cells_(std::move(cells)) {
  assert(width >= 0 && height >= 0 && resolution > 0.0);
  assert(cells_.size() == static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
}

std::optional<Eigen::Vector2i> OccupancyGrid::cell_of(const Eigen::Vector2d& p_W) const {
  const double fi = std::floor((p_W.x() - origin_.x()) / resolution_);
  const double fj = std::floor((p_W.y() - origin_.y()) / resolution_);
  if (!(fi >= 0.0 && fj >= 0.0 && fi < width_ && fj < height_)) return std::nullopt;
  return Eigen::Vector2i(static_cast<int>(fi), static_cast<int>(fj));
}

Eigen::Vector2d OccupancyGrid::center(int i, int j) const {
  return origin_ + resolution_ * Eigen::Vector2d(i + 0.5, j + 0.5);
}

std::int64_t OccupancyGrid::count(Occupancy value) const {
  return std::count(cells_.begin(), cells_.end(), value);
}

}  // namespace groundhog
