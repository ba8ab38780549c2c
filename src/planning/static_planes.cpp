#include "static_planes.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <utility>

namespace groundhog::planning::detail {
namespace {

// Intervals marked on each row of a grid, kept as difference arrays: +1 where an interval starts, -1 one
// past its end. Marking costs O(1) whatever the interval's length.
class RowIntervals {
 public:
  RowIntervals(int width, int height)
      : width_(width), diff_(static_cast<std::size_t>(width + 1) * static_cast<std::size_t>(height), 0) {}

  void add(int j, int first, int last) {
    first = std::max(first, 0);
    last = std::min(last, width_ - 1);
    if (first > last) return;
    const std::size_t row = static_cast<std::size_t>(j) * static_cast<std::size_t>(width_ + 1);
    ++diff_[row + static_cast<std::size_t>(first)];
    --diff_[row + static_cast<std::size_t>(last) + 1];
  }
  /// f(i, j) for every cell some interval covers.
  template <typename F>
  void for_each_marked(F&& f) const {
    const int height = static_cast<int>(diff_.size() / static_cast<std::size_t>(width_ + 1));
    for (int j = 0; j < height; ++j) {
      const std::size_t row = static_cast<std::size_t>(j) * static_cast<std::size_t>(width_ + 1);
      std::int32_t depth = 0;
      for (int i = 0; i < width_; ++i) {
        depth += diff_[row + static_cast<std::size_t>(i)];
        if (depth > 0) f(i, j);
      }
    }
  }

 private:
  int width_;
  std::vector<std::int32_t> diff_;
};

// Marks, on a planning grid of width x height cells of `resolution`, the cells that overlap the rectangle
// [x0, x1] x [y0, y1] and, separately, those whose centre lies closer than `radius` to it, in the rows of
// `band` only (row band.first is the intervals' row 0). Coordinates are relative to the grid's origin [m].
// Each planning row gets one interval of each kind, so that a rectangle costs O(rows it reaches) whatever
// its width.
void mark_rectangle(double x0, double x1, double y0, double y1, double resolution, double radius,
                    RowIntervals& overlap, RowIntervals& inflation, int height, Range band) {
  const Range rows = cells_overlapping(y0, y1, resolution, -1, height);
  int j_first = rows.first;
  int j_last = rows.last;
  if (radius > 0.0) {
    // Rows whose centre (j + 0.5) * resolution lies within (y0 - radius, y1 + radius).
    j_first = std::min(j_first, floor_clamped((y0 - radius) / resolution - 0.5, -1, height) + 1);
    j_last = std::max(j_last, ceil_clamped((y1 + radius) / resolution - 0.5, -1, height) - 1);
  }
  j_first = std::max(j_first, band.first);
  j_last = std::min(j_last, band.last);
  const int wide = std::numeric_limits<int>::max() / 2;
  for (int j = j_first; j <= j_last; ++j) {
    if (j >= rows.first && j <= rows.last) {
      const Range columns = cells_overlapping(x0, x1, resolution, -1, wide);
      overlap.add(j - band.first, columns.first, columns.last);
    }
    if (radius > 0.0) {
      const double cy = (j + 0.5) * resolution;
      const double dy = std::max({0.0, y0 - cy, cy - y1});
      if (dy < radius) {
        const double half = std::sqrt(radius * radius - dy * dy);
        // Columns whose centre lies within (x0 - half, x1 + half): closer than radius to the rectangle.
        inflation.add(j - band.first, floor_clamped((x0 - half) / resolution - 0.5, -wide, wide) + 1,
                      ceil_clamped((x1 + half) / resolution - 0.5, -wide, wide) - 1);
      }
    }
  }
}

// Map rows as StaticPlanes::build reads them: straight from an occupancy grid.
struct GridRows {
  const OccupancyGrid& map;
  void load(Range /*rows*/) {}
  bool traversable(int a, int b) const { return map.traversable(a, b); }
};

// Map rows rasterized from the world a band at a time.
struct RasterRows {
  const WorldRaster& raster;
  Range loaded{};
  std::vector<Occupancy> cells;

  void load(Range rows) {
    loaded = rows;
    if (rows.first <= rows.last) raster.rows(rows, cells);
  }
  bool traversable(int a, int b) const {
    assert(b >= loaded.first && b <= loaded.last);
    return cells[static_cast<std::size_t>(b - loaded.first) * static_cast<std::size_t>(raster.width) +
                 static_cast<std::size_t>(a)] == Occupancy::kFree;
  }
};

// Planning cells built at a time, in whole rows (at least kMinBandRows): the band's interval arrays take
// 8 B a cell of it, 1 MiB. Few rows a band repeat more of the map rows that reach two bands.
constexpr std::int64_t kBandCells = std::int64_t{1} << 17;
constexpr int kMinBandRows = 16;

void set_bit(std::vector<std::uint64_t>& plane, std::int64_t k) {
  plane[static_cast<std::size_t>(k >> 6)] |= std::uint64_t{1} << (k & 63);
}

}  // namespace

StaticPlanes::StaticPlanes(const OccupancyGrid& map, double resolution, double inflation_radius)
    : resolution_(resolution), inflation_radius_(inflation_radius), origin_(map.origin()) {
  GridRows rows{map};
  build(rows, map.width(), map.height(), map.resolution(), map.size(), true);
}

StaticPlanes::StaticPlanes(const sim::WorldConfig& world, const Eigen::AlignedBox2d& bounds,
                           double resolution, double inflation_radius)
    : resolution_(resolution), inflation_radius_(inflation_radius), origin_(bounds.min()) {
  assert(!bounds.isEmpty() && bounds.min().allFinite() && bounds.max().allFinite());
  // The grid rasterize_static_world would draw, a band of it at a time. It is kept (it shares the map), to
  // tell obstacles from inflation at a start instead of a bit plane of obstacles.
  sim::WorldConfig geometry;
  geometry.map = world.map;
  geometry.walls = world.walls;
  geometry.obstacles = world.obstacles;
  auto raster = std::make_shared<const WorldRaster>(
      WorldRaster{std::move(geometry), bounds.min(), cells_covering(bounds.sizes().x(), resolution),
                  cells_covering(bounds.sizes().y(), resolution), resolution});
  RasterRows rows{*raster, {}, {}};
  build(rows, raster->width, raster->height, resolution,
        resolution * Eigen::Vector2d(raster->width, raster->height), false);
  assert(width_ == raster->width && height_ == raster->height);
  world_ = std::move(raster);
}

template <typename Rows>
void StaticPlanes::build(Rows& rows, int map_width, int map_height, double map_resolution,
                         const Eigen::Vector2d& extent, bool keep_obstacles) {
  assert(std::isfinite(resolution_) && resolution_ > 0.0);
  assert(std::isfinite(inflation_radius_) && inflation_radius_ >= 0.0);
  const double resolution = resolution_;
  width_ = cells_covering(extent.x(), resolution);
  height_ = cells_covering(extent.y(), resolution);
  assert(static_cast<std::int64_t>(width_ + 2) * (height_ + 2) < std::numeric_limits<std::int32_t>::max());
  stride_ = width_ + 2;
  const std::int64_t padded = static_cast<std::int64_t>(stride_) * (height_ + 2);
  blocked_bits_.assign(static_cast<std::size_t>((padded + 63) / 64), 0);
  if (keep_obstacles) obstacle_bits_.assign(blocked_bits_.size(), 0);

  // The one-cell border is obstacle.
  const auto set_obstacle = [this, keep_obstacles](std::int64_t k) {
    if (keep_obstacles) set_bit(obstacle_bits_, k);
    set_bit(blocked_bits_, k);
  };
  for (int x = 0; x < stride_; ++x) {
    set_obstacle(x);
    set_obstacle(static_cast<std::int64_t>(height_ + 1) * stride_ + x);
  }
  for (int y = 1; y <= height_; ++y) {
    set_obstacle(static_cast<std::int64_t>(y) * stride_);
    set_obstacle(static_cast<std::int64_t>(y) * stride_ + stride_ - 1);
  }

  // Every run of cells that are not free in a map row is one rectangle; so is the world beyond each edge
  // of the map. Cells they overlap are obstacles, cells whose centre is within the inflation radius of one
  // are inflated. A band of planning rows needs only the map rows within its reach.
  const double far = extent.maxCoeff() + inflation_radius_ + 1.0;
  const double reach = inflation_radius_ + 2.0 * resolution;
  const auto band_rows = static_cast<int>(std::max<std::int64_t>(kMinBandRows, kBandCells / (width_ + 1)));
  for (int j0 = 0; j0 < height_; j0 += band_rows) {
    const Range band{j0, static_cast<int>(std::min<std::int64_t>(std::int64_t{j0} + band_rows, height_)) - 1};
    const int rows_in_band = band.last - band.first + 1;
    RowIntervals overlap(width_, rows_in_band);
    RowIntervals inflation(width_, rows_in_band);
    const auto mark = [&](double x0, double x1, double y0, double y1) {
      mark_rectangle(x0, x1, y0, y1, resolution, inflation_radius_, overlap, inflation, height_, band);
    };
    const Range map_rows{
        floor_clamped((band.first * resolution - reach) / map_resolution, 0, map_height) - 1,
        ceil_clamped(((band.last + 1) * resolution + reach) / map_resolution, 0, map_height)};
    const Range needed{std::max(map_rows.first, 0), std::min(map_rows.last, map_height - 1)};
    rows.load(needed);
    for (int b = needed.first; b <= needed.last; ++b) {
      int a = 0;
      while (a < map_width) {
        if (rows.traversable(a, b)) {
          ++a;
          continue;
        }
        const int run_first = a;
        while (a < map_width && !rows.traversable(a, b)) ++a;
        mark(run_first * map_resolution, a * map_resolution, b * map_resolution, (b + 1) * map_resolution);
      }
    }
    mark(-far, 0.0, -far, extent.y() + far);
    mark(extent.x(), extent.x() + far, -far, extent.y() + far);
    mark(-far, extent.x() + far, -far, 0.0);
    mark(-far, extent.x() + far, extent.y(), extent.y() + far);

    inflation.for_each_marked([&](int i, int j) { set_bit(blocked_bits_, index(i, j + band.first)); });
    overlap.for_each_marked([&](int i, int j) { set_obstacle(index(i, j + band.first)); });
  }
}

bool StaticPlanes::obstacle(std::int32_t cell) const {
  if (world_ == nullptr) return bit(obstacle_bits_, cell);
  // Built from the world: inside the grid, the obstacle cells are the raster's cells that are not free.
  const int i = cell % stride_ - 1;
  const int j = cell / stride_ - 1;
  if (i < 0 || j < 0 || i >= width_ || j >= height_) return true;
  std::vector<Occupancy> row;
  world_->rows({j, j}, row);
  return row[static_cast<std::size_t>(i)] != Occupancy::kFree;
}

std::int32_t StaticPlanes::cell_at(const Eigen::Vector2d& p_W) const {
  const double fi = std::floor((p_W.x() - origin_.x()) / resolution_);
  const double fj = std::floor((p_W.y() - origin_.y()) / resolution_);
  if (!(fi >= 0.0 && fj >= 0.0 && fi < width_ && fj < height_)) return -1;
  return static_cast<std::int32_t>(index(static_cast<int>(fi), static_cast<int>(fj)));
}

std::int32_t StaticPlanes::nearest_free(const Eigen::Vector2d& p_W) const {
  const double radius = inflation_radius_;
  if (!(radius > 0.0)) return -1;
  const double resolution = resolution_;
  const Eigen::Vector2d p = (p_W - origin_) / resolution;
  const double r = radius / resolution;
  const int i_first = floor_clamped(p.x() - r, 0, width_);
  const int i_last = floor_clamped(p.x() + r, -1, width_ - 1);
  const int j_first = floor_clamped(p.y() - r, 0, height_);
  const int j_last = floor_clamped(p.y() + r, -1, height_ - 1);
  std::int32_t best = -1;
  double best_d2 = radius * radius;
  for (int j = j_first; j <= j_last; ++j) {
    for (int i = i_first; i <= i_last; ++i) {
      const auto k = static_cast<std::int32_t>(index(i, j));
      if (blocked(k)) continue;
      const double d2 = (center_of(k) - p_W).squaredNorm();
      if (d2 <= best_d2 && (best < 0 || d2 < best_d2)) {
        best = k;
        best_d2 = d2;
      }
    }
  }
  return best;
}

std::size_t StaticPlanes::bytes() const {
  return (obstacle_bits_.capacity() + blocked_bits_.capacity()) * sizeof(std::uint64_t);
}

}  // namespace groundhog::planning::detail
