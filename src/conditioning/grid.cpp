#include <cassert>
#include <cmath>

#include <groundhog/conditioning/grid.h>

namespace groundhog::conditioning {

Grid::Grid(Eigen::Vector2d origin, double cell_size, std::int32_t cols, std::int32_t rows)
    : origin_(std::move(origin)), cell_size_(cell_size), cols_(cols), rows_(rows) {
  assert(cell_size > 0.0 && std::isfinite(cell_size));
  assert(cols >= 1 && rows >= 1);
  assert(origin_.allFinite());
}

std::optional<CellIndex> Grid::cell_of(const Eigen::Vector2d& p_W) const {
  const double fx = std::floor((p_W.x() - origin_.x()) / cell_size_);
  const double fy = std::floor((p_W.y() - origin_.y()) / cell_size_);
  // Compare as doubles first: a far-away or non-finite point must not overflow the integer cast.
  if (!(fx >= 0.0 && fy >= 0.0 && fx < cols_ && fy < rows_)) return std::nullopt;
  return CellIndex{static_cast<std::int32_t>(fx), static_cast<std::int32_t>(fy)};
}

Eigen::Vector2d Grid::center(CellIndex cell) const {
  return origin_ + cell_size_ * Eigen::Vector2d(cell.x + 0.5, cell.y + 0.5);
}

}  // namespace groundhog::conditioning
