#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Core>

namespace groundhog {

/// What a map cell is, as ROS map_server reads it. Only free cells are traversable; unknown is not.
enum class Occupancy : std::uint8_t { kFree, kOccupied, kUnknown };

/// A static map as a grid of square cells. Cell (i, j) is column i from the left and row j from the bottom,
/// so that j grows with world y (map_server images store the top row first; loaders flip them).
class OccupancyGrid {
 public:
  OccupancyGrid() = default;
  /// width x height cells of resolution [m]; origin [m] is the lower-left corner of cell (0, 0);
  /// cells row-major from the bottom row, width * height of them.
  OccupancyGrid(int width, int height, double resolution, Eigen::Vector2d origin,
                std::vector<Occupancy> cells);

  int width() const { return width_; }
  int height() const { return height_; }
  double resolution() const { return resolution_; }
  const Eigen::Vector2d& origin() const { return origin_; }
  /// The world extent [m]: width and height times the resolution.
  Eigen::Vector2d size() const { return resolution_ * Eigen::Vector2d(width_, height_); }

  bool contains(int i, int j) const { return i >= 0 && j >= 0 && i < width_ && j < height_; }
  Occupancy at(int i, int j) const { return cells_[static_cast<std::size_t>(j) * width_ + i]; }
  /// Outside the grid counts as not traversable.
  bool traversable(int i, int j) const { return contains(i, j) && at(i, j) == Occupancy::kFree; }
  /// The cell a world point [m] lies in, if any.
  std::optional<Eigen::Vector2i> cell_of(const Eigen::Vector2d& p_W) const;
  /// The centre of a cell [m].
  Eigen::Vector2d center(int i, int j) const;
  std::int64_t count(Occupancy value) const;
  const std::vector<Occupancy>& cells() const { return cells_; }

 private:
  int width_ = 0;
  int height_ = 0;
  double resolution_ = 0.05;
  Eigen::Vector2d origin_ = Eigen::Vector2d::Zero();
  std::vector<Occupancy> cells_;
};

}  // namespace groundhog
