#pragma once

// The planning grid's geometry and the static world on it; private to the planning module.

#include <algorithm>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <groundhog/core/occupancy_grid.h>
#include <groundhog/sim/world_config.h>

#include "raster_rows.h"

namespace groundhog::planning::detail {

// Cells of `resolution` [m] from `origin`, indexed with a one-cell blocked border (padded cells) so that
// neighbours never need a bounds check, and the static obstacles on them as bit planes: blocked (an
// obstacle or within the inflation radius of one) and, built from an occupancy grid, obstacle alone.
class StaticPlanes {
 public:
  StaticPlanes() = default;
  // Over the map's extent, with its origin; keeps a plane of obstacles.
  StaticPlanes(const OccupancyGrid& map, double resolution, double inflation_radius);
  // Over the raster rasterize_static_world would draw, a band of it at a time; keeps the world (sharing its
  // map) instead of a plane of obstacles.
  StaticPlanes(const sim::WorldConfig& world, const Eigen::AlignedBox2d& bounds, double resolution,
               double inflation_radius);

  int width() const { return width_; }
  int height() const { return height_; }
  int stride() const { return stride_; }  // padded columns: width + 2
  double resolution() const { return resolution_; }
  const Eigen::Vector2d& origin() const { return origin_; }
  double inflation_radius() const { return inflation_radius_; }

  // The padded index of cell (i, j); i and j may be one beyond the grid.
  std::int64_t index(int i, int j) const { return static_cast<std::int64_t>(j + 1) * stride_ + (i + 1); }
  // Whether a padded cell is an obstacle or inflated.
  bool blocked(std::int64_t cell) const { return bit(blocked_bits_, cell); }
  // Whether a padded cell is covered by a map cell that is not free (or beyond the map), not only inflated.
  bool obstacle(std::int32_t cell) const;
  // The padded index of the cell holding a world point, or -1 when it is off the grid.
  std::int32_t cell_at(const Eigen::Vector2d& p_W) const;
  Eigen::Vector2d center_of(std::int32_t cell) const { return center_of(cell % stride_, cell / stride_); }
  // The centre of padded column x, row y.
  Eigen::Vector2d center_of(int x, int y) const {
    return origin_ + resolution_ * Eigen::Vector2d(x - 1 + 0.5, y - 1 + 0.5);
  }
  // The nearest cell centre within the inflation radius of p_W that is not blocked, or -1.
  std::int32_t nearest_free(const Eigen::Vector2d& p_W) const;

  std::size_t bytes() const;  // [B]

  // Calls f(first, last) for each run of cells of row j (0 .. height - 1) that are not blocked, in
  // column order, columns counted from 0 as in index(i, j).
  template <typename F>
  void free_runs(int j, F&& f) const {
    const std::int64_t row = index(0, j);
    const std::int64_t end = row + width_;
    for (std::int64_t k = next_bit(row, end, false); k < end;) {
      const std::int64_t stop = next_bit(k, end, true);
      f(static_cast<int>(k - row), static_cast<int>(stop - 1 - row));
      k = next_bit(stop, end, false);
    }
  }

 private:
  // The first padded cell of [k, end) whose blocked bit is `value`, or end.
  std::int64_t next_bit(std::int64_t k, std::int64_t end, bool value) const {
    if (k >= end) return end;
    const std::uint64_t flip = value ? 0 : ~std::uint64_t{0};
    auto word = static_cast<std::size_t>(k >> 6);
    std::uint64_t bits = (blocked_bits_[word] ^ flip) & (~std::uint64_t{0} << (k & 63));
    while (bits == 0) {
      if (static_cast<std::int64_t>(++word) << 6 >= end) return end;
      bits = blocked_bits_[word] ^ flip;
    }
    return std::min(end, static_cast<std::int64_t>(word << 6) + std::countr_zero(bits));
  }
  static bool bit(const std::vector<std::uint64_t>& plane, std::int64_t k) {
    return ((plane[static_cast<std::size_t>(k >> 6)] >> (k & 63)) & 1) != 0;
  }
  // Fills the bit planes from a source of map rows, band by band; the obstacle plane only when asked to.
  template <typename Rows>
  void build(Rows& rows, int map_width, int map_height, double map_resolution, const Eigen::Vector2d& extent,
             bool keep_obstacles);

  double resolution_ = 0.0;
  double inflation_radius_ = 0.0;
  int width_ = 0;
  int height_ = 0;
  int stride_ = 0;
  Eigen::Vector2d origin_ = Eigen::Vector2d::Zero();
  std::vector<std::uint64_t> blocked_bits_;   // a bit a padded cell: obstacle or inflated
  std::vector<std::uint64_t> obstacle_bits_;  // covered by a map cell not free; empty with world_
  std::shared_ptr<const WorldRaster> world_;  // the world, when built from it
};

}  // namespace groundhog::planning::detail
