#pragma once

// The world raster's rows and the cell arithmetic it shares with the planning grid; private to the planning
// module.

#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Core>

#include <groundhog/core/occupancy_grid.h>
#include <groundhog/sim/world_config.h>

namespace groundhog::planning::detail {

// Slack [cells] when deciding which cells an interval covers: cells that only touch an interval's end, or
// seem to overlap it by rounding alone, are left out (and a wall exactly on a cell edge marks both sides).
inline constexpr double kEdgeSlack = 1e-9;

// How many cells of `resolution` [m] cover `extent` [m]: a last partial cell counts, and there is at least
// one.
inline int cells_covering(double extent, double resolution) {
  return std::max(1, static_cast<int>(std::ceil(extent / resolution - kEdgeSlack)));
}

// floor and ceil to int, clamped first so that far-away values cannot overflow the cast.
inline int floor_clamped(double x, int lo, int hi) {
  return static_cast<int>(std::clamp(std::floor(x), static_cast<double>(lo), static_cast<double>(hi)));
}
inline int ceil_clamped(double x, int lo, int hi) {
  return static_cast<int>(std::clamp(std::ceil(x), static_cast<double>(lo), static_cast<double>(hi)));
}

struct Range {
  int first = 0;
  int last = -1;  // inclusive; last < first is empty
};

// The cells of size `cell`, counted from 0, whose interiors overlap the open interval (lo, hi), clamped to
// [lo_limit, hi_limit] (which may lie outside 0..count-1, to tell cells beyond a grid).
inline Range cells_overlapping(double lo, double hi, double cell, int lo_limit, int hi_limit) {
  return {floor_clamped(lo / cell + kEdgeSlack, lo_limit, hi_limit),
          ceil_clamped(hi / cell - kEdgeSlack, lo_limit, hi_limit + 1) - 1};
}

// The rows of `window` of rasterize_static_world's grid (origin, width x height cells of resolution) into
// `cells`, row-major from window.first.
void rasterize_rows(const sim::WorldConfig& world, const Eigen::Vector2d& origin, int width, int height,
                    double resolution, Range window, std::vector<Occupancy>& cells);

// The grid rasterize_static_world draws of the world's map, walls and obstacles, kept to draw rows of it
// again without holding them.
struct WorldRaster {
  sim::WorldConfig world;  // only the map (shared), the walls and the obstacles
  Eigen::Vector2d origin;
  int width;
  int height;
  double resolution;

  void rows(Range window, std::vector<Occupancy>& cells) const {
    rasterize_rows(world, origin, width, height, resolution, window, cells);
  }
};

}  // namespace groundhog::planning::detail
