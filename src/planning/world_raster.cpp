#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include <groundhog/planning/world_raster.h>

#include "raster_rows.h"

namespace groundhog::planning {
namespace detail {
namespace {

// Marks every cell of `cells` (the rows of `window` of a grid of width x height cells of `resolution`,
// origin at the grid's corner) that the segment a-b [m, relative to the origin] passes through or touches:
// for each column it crosses, the rows between the segment's heights at the column's two edges.
void mark_segment(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double resolution, int width,
                  int height, Range window, std::vector<Occupancy>& cells) {
  const Eigen::Vector2d u = a / resolution;
  const Eigen::Vector2d v = b / resolution;
  const double x_lo = std::min(u.x(), v.x());
  const double x_hi = std::max(u.x(), v.x());
  const int i_first = ceil_clamped(x_lo - 1.0 - kEdgeSlack, 0, width);
  const int i_last = floor_clamped(x_hi + kEdgeSlack, -1, width - 1);
  const double dx = v.x() - u.x();
  for (int i = i_first; i <= i_last; ++i) {
    double y_lo = std::min(u.y(), v.y());
    double y_hi = std::max(u.y(), v.y());
    if (dx != 0.0) {
      const double s0 = std::max(static_cast<double>(i), x_lo);
      const double s1 = std::min(static_cast<double>(i + 1), x_hi);
      const double slope = (v.y() - u.y()) / dx;
      const double y0 = u.y() + (s0 - u.x()) * slope;
      const double y1 = u.y() + (s1 - u.x()) * slope;
      y_lo = std::min(y0, y1);
      y_hi = std::max(y0, y1);
    }
    const int j_first = std::max(ceil_clamped(y_lo - 1.0 - kEdgeSlack, 0, height), window.first);
    const int j_last = std::min(floor_clamped(y_hi + kEdgeSlack, -1, height - 1), window.last);
    for (int j = j_first; j <= j_last; ++j) {
      cells[static_cast<std::size_t>(j - window.first) * static_cast<std::size_t>(width) +
            static_cast<std::size_t>(i)] = Occupancy::kOccupied;
    }
  }
}

// Marks the cells whose centre lies inside a convex polygon [m, relative to the origin]: on each row of
// `window`, the polygon's span at the row's centre height.
void fill_convex(const std::vector<Eigen::Vector2d>& vertices, double resolution, int width, int height,
                 Range window, std::vector<Occupancy>& cells) {
  double y_min = std::numeric_limits<double>::infinity();
  double y_max = -y_min;
  for (const Eigen::Vector2d& p : vertices) {
    y_min = std::min(y_min, p.y() / resolution);
    y_max = std::max(y_max, p.y() / resolution);
  }
  const int j_first = std::max(ceil_clamped(y_min - 0.5, 0, height), window.first);
  const int j_last = std::min(floor_clamped(y_max - 0.5, -1, height - 1), window.last);
  for (int j = j_first; j <= j_last; ++j) {
    const double yc = j + 0.5;
    double x_lo = std::numeric_limits<double>::infinity();
    double x_hi = -x_lo;
    for (std::size_t k = 0; k < vertices.size(); ++k) {
      const Eigen::Vector2d p = vertices[k] / resolution;
      const Eigen::Vector2d q = vertices[(k + 1) % vertices.size()] / resolution;
      if (p.y() == q.y() || yc < std::min(p.y(), q.y()) || yc > std::max(p.y(), q.y())) continue;
      const double x = p.x() + (yc - p.y()) * (q.x() - p.x()) / (q.y() - p.y());
      x_lo = std::min(x_lo, x);
      x_hi = std::max(x_hi, x);
    }
    if (!(x_lo <= x_hi)) continue;
    const int i_first = ceil_clamped(x_lo - 0.5, 0, width);
    const int i_last = floor_clamped(x_hi - 0.5, -1, width - 1);
    for (int i = i_first; i <= i_last; ++i) {
      cells[static_cast<std::size_t>(j - window.first) * static_cast<std::size_t>(width) +
            static_cast<std::size_t>(i)] = Occupancy::kOccupied;
    }
  }
}

// The map cells that each column (or row) of a new grid overlaps: `count` cells of `resolution` starting
// `offset` [m] from the map's origin, over a map of `map_count` cells of `map_resolution`.
struct Cover {
  Range cells;   // clamped to the map
  bool outside;  // part of the column reaches beyond the map
};
std::vector<Cover> covers(double offset, double resolution, Range new_cells, double map_resolution,
                          int map_count) {
  std::vector<Cover> result;
  result.reserve(static_cast<std::size_t>(std::max(0, new_cells.last - new_cells.first + 1)));
  const int wide = std::numeric_limits<int>::max() / 2;
  for (int k = new_cells.first; k <= new_cells.last; ++k) {
    const double lo = offset + k * resolution;
    const Range all = cells_overlapping(lo, lo + resolution, map_resolution, -wide, wide);
    result.push_back({{std::max(all.first, 0), std::min(all.last, map_count - 1)},
                      all.first < 0 || all.last >= map_count});
  }
  return result;
}

}  // namespace

void rasterize_rows(const sim::WorldConfig& world, const Eigen::Vector2d& origin, int width, int height,
                    double resolution, Range window, std::vector<Occupancy>& cells) {
  cells.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(window.last - window.first + 1),
               Occupancy::kFree);
  if (world.map) {
    const OccupancyGrid& map = *world.map;
    // The planner keeps out of unknown space unless the scenario makes it free floor.
    const bool unknown_blocks = world.unknown_space != sim::UnknownSpace::kFree;
    const Eigen::Vector2d offset = origin - map.origin();
    const std::vector<Cover> columns =
        covers(offset.x(), resolution, {0, width - 1}, map.resolution(), map.width());
    const std::vector<Cover> rows = covers(offset.y(), resolution, window, map.resolution(), map.height());
    for (int j = window.first; j <= window.last; ++j) {
      const Cover& row = rows[static_cast<std::size_t>(j - window.first)];
      for (int i = 0; i < width; ++i) {
        const Cover& column = columns[static_cast<std::size_t>(i)];
        Occupancy value = row.outside || column.outside ? Occupancy::kUnknown : Occupancy::kFree;
        for (int b = row.cells.first; b <= row.cells.last && value != Occupancy::kOccupied; ++b) {
          for (int a = column.cells.first; a <= column.cells.last; ++a) {
            const Occupancy m = map.at(a, b);
            if (m == Occupancy::kOccupied) {
              value = m;
              break;
            }
            if (m == Occupancy::kUnknown && unknown_blocks) value = m;
          }
        }
        cells[static_cast<std::size_t>(j - window.first) * static_cast<std::size_t>(width) +
              static_cast<std::size_t>(i)] = value;
      }
    }
  }
  for (const sim::WallSegment& wall : world.walls) {
    mark_segment(wall.a - origin, wall.b - origin, resolution, width, height, window, cells);
  }
  std::vector<Eigen::Vector2d> vertices;
  for (const sim::ConvexObstacle& obstacle : world.obstacles) {
    vertices.clear();
    for (const Eigen::Vector2d& p : obstacle.vertices) vertices.push_back(p - origin);
    for (std::size_t k = 0; k < vertices.size(); ++k) {
      mark_segment(vertices[k], vertices[(k + 1) % vertices.size()], resolution, width, height, window,
                   cells);
    }
    fill_convex(vertices, resolution, width, height, window, cells);
  }
}

}  // namespace detail

OccupancyGrid rasterize_static_world(const sim::WorldConfig& world, const Eigen::AlignedBox2d& bounds,
                                     double resolution) {
  assert(std::isfinite(resolution) && resolution > 0.0);
  assert(!bounds.isEmpty() && bounds.min().allFinite() && bounds.max().allFinite());
  const Eigen::Vector2d origin = bounds.min();
  const int width = detail::cells_covering(bounds.sizes().x(), resolution);
  const int height = detail::cells_covering(bounds.sizes().y(), resolution);
  std::vector<Occupancy> cells;
  detail::rasterize_rows(world, origin, width, height, resolution, {0, height - 1}, cells);
  return OccupancyGrid(width, height, resolution, origin, std::move(cells));
}

}  // namespace groundhog::planning
