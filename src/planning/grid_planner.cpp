#include <algorithm>
#include <bit>
#include <cassert>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <utility>

#include <groundhog/planning/grid_planner.h>

#include "raster_rows.h"

namespace groundhog::planning {

using detail::ceil_clamped;
using detail::cells_covering;
using detail::cells_overlapping;
using detail::floor_clamped;
using detail::Range;
using detail::rasterize_rows;
using detail::WorldRaster;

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

// Map rows as GridPlanner::build_static reads them: straight from an occupancy grid.
struct GridRows {
  const OccupancyGrid& map;
  void load(Range /*rows*/) {}
  bool traversable(int a, int b) const { return map.traversable(a, b); }
};

// Map rows rasterized from the world a band at a time.
struct RasterRows {
  const sim::WorldConfig& world;
  Eigen::Vector2d origin;
  int width;
  int height;
  double resolution;
  Range loaded{};
  std::vector<Occupancy> cells;

  void load(Range rows) {
    loaded = rows;
    if (rows.first <= rows.last) rasterize_rows(world, origin, width, height, resolution, rows, cells);
  }
  bool traversable(int a, int b) const {
    assert(b >= loaded.first && b <= loaded.last);
    return cells[static_cast<std::size_t>(b - loaded.first) * static_cast<std::size_t>(width) +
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

// For each element of `sorted` (ascending by key(element), a padded index) inside the rectangle of padded
// columns [x0, x1) and rows [y0, y1) of a grid of `stride` columns: f(element, x - x0, y - y0).
template <typename T, typename Key, typename F>
void for_each_in_rect(const std::vector<T>& sorted, Key key, int stride, int x0, int x1, int y0, int y1,
                      F&& f) {
  if (sorted.empty()) return;
  for (int y = y0; y < y1; ++y) {
    const std::int64_t lo = static_cast<std::int64_t>(y) * stride + x0;
    const std::int64_t hi = static_cast<std::int64_t>(y) * stride + x1;
    auto it = std::lower_bound(sorted.begin(), sorted.end(), lo,
                               [&](const T& e, std::int64_t v) { return key(e) < v; });
    for (; it != sorted.end() && key(*it) < hi; ++it) {
      f(*it, static_cast<int>(key(*it) - lo), y - y0);
    }
  }
}

// The key of the planner's sorted cell lists.
std::int32_t cell_of(std::int32_t c) { return c; }

}  // namespace

std::string find_problem(const PlannerConfig& config) {
  if (!(std::isfinite(config.resolution) && config.resolution > 0.0)) return "resolution must be > 0";
  if (!(std::isfinite(config.inflation_margin) && config.inflation_margin >= 0.0))
    return "inflation_margin must be >= 0";
  if (!(std::isfinite(config.v_weight) && config.v_weight >= 0.0)) return "v_weight must be >= 0";
  if (!(config.forbid_above > 0.0)) return "forbid_above must be > 0";
  return {};
}

const char* plan_status_name(PlanStatus status) {
  switch (status) {
    case PlanStatus::kOk:
      return "ok";
    case PlanStatus::kOkThroughForbidden:
      return "ok_through_forbidden";
    case PlanStatus::kStartBlocked:
      return "start_blocked";
    case PlanStatus::kGoalBlocked:
      return "goal_blocked";
    case PlanStatus::kNoPath:
      return "no_path";
  }
  assert(false && "unknown PlanStatus");
  return "unknown";
}

GridPlanner::Tiles::Tiles(int columns, int rows)
    : columns_(static_cast<std::size_t>(columns)),
      directory_(static_cast<std::size_t>(columns) * static_cast<std::size_t>(rows), nullptr) {}

GridPlanner::Tiles::Tiles(const Tiles& other)
    : columns_(other.columns_), directory_(other.directory_.size()) {
  pool_.reserve(other.pool_.size());
  for (std::size_t k = 0; k < directory_.size(); ++k) {
    if (other.directory_[k] == nullptr) continue;
    pool_.push_back(std::make_unique<Tile>(*other.directory_[k]));
    directory_[k] = pool_.back().get();
  }
}

GridPlanner::Tiles& GridPlanner::Tiles::operator=(const Tiles& other) {
  if (this != &other) *this = Tiles(other);
  return *this;
}

GridPlanner::Tile& GridPlanner::Tiles::add(int tx, int ty) {
  Tile*& slot = directory_[static_cast<std::size_t>(ty) * columns_ + static_cast<std::size_t>(tx)];
  assert(slot == nullptr);
  pool_.push_back(std::make_unique<Tile>());
  slot = pool_.back().get();
  return *slot;
}

GridPlanner::GridPlanner(const OccupancyGrid& map, double robot_radius, const PlannerConfig& config)
    : config_(config),
      inflation_radius_(robot_radius + config.inflation_margin),
      robot_radius_(robot_radius),
      origin_(map.origin()) {
  GridRows rows{map};
  build_static(rows, map.width(), map.height(), map.resolution(), map.size(), true);
}

GridPlanner::GridPlanner(const sim::WorldConfig& world, const Eigen::AlignedBox2d& bounds,
                         double robot_radius, const PlannerConfig& config)
    : config_(config),
      inflation_radius_(robot_radius + config.inflation_margin),
      robot_radius_(robot_radius),
      origin_(bounds.min()) {
  assert(find_problem(config).empty());
  assert(!bounds.isEmpty() && bounds.min().allFinite() && bounds.max().allFinite());
  const double resolution = config.resolution;
  // The grid rasterize_static_world would draw, a band of it at a time. It is kept (it shares the map), to
  // tell obstacles from inflation at a start instead of a bit plane of obstacles.
  sim::WorldConfig geometry;
  geometry.map = world.map;
  geometry.walls = world.walls;
  geometry.obstacles = world.obstacles;
  auto raster = std::make_shared<const WorldRaster>(
      WorldRaster{std::move(geometry), bounds.min(), cells_covering(bounds.sizes().x(), resolution),
                  cells_covering(bounds.sizes().y(), resolution), resolution});
  RasterRows rows{raster->world, raster->origin, raster->width, raster->height, resolution, {}, {}};
  build_static(rows, raster->width, raster->height, resolution,
               resolution * Eigen::Vector2d(raster->width, raster->height), false);
  assert(width_ == raster->width && height_ == raster->height);
  world_ = std::move(raster);
}

template <typename Rows>
void GridPlanner::build_static(Rows& rows, int map_width, int map_height, double map_resolution,
                               const Eigen::Vector2d& extent, bool keep_obstacles) {
  assert(find_problem(config_).empty());
  assert(std::isfinite(robot_radius_) && robot_radius_ >= 0.0);
  const double resolution = config_.resolution;
  width_ = cells_covering(extent.x(), resolution);
  height_ = cells_covering(extent.y(), resolution);
  assert(static_cast<std::int64_t>(width_ + 2) * (height_ + 2) < std::numeric_limits<std::int32_t>::max());
  stride_ = width_ + 2;
  const std::int64_t padded = static_cast<std::int64_t>(stride_) * (height_ + 2);
  blocked_bits_.assign(static_cast<std::size_t>((padded + 63) / 64), 0);
  if (keep_obstacles) obstacle_bits_.assign(blocked_bits_.size(), 0);
  offsets_ = {1, -1, stride_, -stride_, stride_ + 1, stride_ - 1, -stride_ + 1, -stride_ - 1};
  tiles_ = Tiles((stride_ + kTileSide - 1) / kTileSide, (height_ + 2 + kTileSide - 1) / kTileSide);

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

bool GridPlanner::obstacle(std::int32_t cell) const {
  if (world_ == nullptr) return bit(obstacle_bits_, cell);
  // Built from the world: inside the grid, the obstacle cells are the raster's cells that are not free.
  const int i = cell % stride_ - 1;
  const int j = cell / stride_ - 1;
  if (i < 0 || j < 0 || i >= width_ || j >= height_) return true;
  std::vector<Occupancy> row;
  world_->rows({j, j}, row);
  return row[static_cast<std::size_t>(i)] != Occupancy::kFree;
}

bool GridPlanner::avoided(std::int32_t cell) const {
  return forbidden(cell % stride_ - 1, cell / stride_ - 1) ||
         std::binary_search(bumped_.begin(), bumped_.end(), cell);
}

GridPlanner::Tile& GridPlanner::add_tile(int tx, int ty) {
  Tile& tile = tiles_.add(tx, ty);
  const int x0 = tx * kTileSide;
  const int y0 = ty * kTileSide;
  const int x1 = std::min(x0 + kTileSide, stride_);
  const int y1 = std::min(y0 + kTileSide, height_ + 2);
  tile.state.fill(kBlockedStatic);  // the part beyond the padded grid, never reached
  tile.learned.fill(0.0f);
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) {
      const std::int64_t k = static_cast<std::int64_t>(y) * stride_ + x;
      // The search needs no more than blocked or not.
      tile.state[static_cast<std::size_t>(((y - y0) << kTileShift) | (x - x0))] =
          bit(blocked_bits_, k) ? kBlockedStatic : 0;
    }
  }
  const auto local = [](int x, int y) { return static_cast<std::size_t>((y << kTileShift) | x); };
  for_each_stamp_at(x0, y0, [&](const Stamp& stamp) {
    for (int y = std::max(stamp.y0, y0); y <= std::min(stamp.y1, y1 - 1); ++y) {
      for (int x = std::max(stamp.x0, x0); x <= std::min(stamp.x1, x1 - 1); ++x) {
        float& learned = tile.learned[local(x - x0, y - y0)];
        learned = std::max(learned, stamp.extra);
        if (stamp.forbid) tile.state[local(x - x0, y - y0)] |= kForbidden;
      }
    }
  });
  for_each_in_rect(bumped_, cell_of, stride_, x0, x1, y0, y1,
                   [&](std::int32_t, int x, int y) { tile.state[local(x, y)] |= kBumped; });
  return tile;
}

void GridPlanner::update_tile_flags(std::int32_t cell, std::uint32_t set, std::uint32_t clear) {
  const int x = cell % stride_;
  const int y = cell / stride_;
  Tile* tile = tiles_.find(x >> kTileShift, y >> kTileShift);
  if (tile == nullptr) return;
  const auto k = static_cast<std::size_t>(((y & (kTileSide - 1)) << kTileShift) | (x & (kTileSide - 1)));
  tile->state[k] = (tile->state[k] & ~clear) | set;
}

template <typename F>
void GridPlanner::for_each_stamp_at(int x, int y, F&& f) const {
  if (stamps_.empty()) return;
  const std::size_t t =
      static_cast<std::size_t>(y >> kTileShift) * static_cast<std::size_t>(tiles_.columns()) +
      static_cast<std::size_t>(x >> kTileShift);
  for (auto k = tile_first_[t]; k < tile_first_[t + 1]; ++k)
    f(stamps_[static_cast<std::size_t>(tile_stamps_[static_cast<std::size_t>(k)])]);
}

bool GridPlanner::forbidden(int i, int j) const {
  if (forbidding_ == 0) return false;
  bool forbid = false;
  for_each_stamp_at(i + 1, j + 1, [&](const Stamp& s) {
    forbid = forbid || (s.forbid && i + 1 >= s.x0 && i + 1 <= s.x1 && j + 1 >= s.y0 && j + 1 <= s.y1);
  });
  return forbid;
}

float GridPlanner::learned(int i, int j) const {
  float extra = 0.0f;
  for_each_stamp_at(i + 1, j + 1, [&](const Stamp& s) {
    if (i + 1 >= s.x0 && i + 1 <= s.x1 && j + 1 >= s.y0 && j + 1 <= s.y1) extra = std::max(extra, s.extra);
  });
  return extra;
}

std::size_t GridPlanner::allocated_bytes() const {
  std::size_t bytes = (obstacle_bits_.capacity() + blocked_bits_.capacity()) * sizeof(std::uint64_t) +
                      stamps_.capacity() * sizeof(Stamp) +
                      (tile_stamps_.capacity() + tile_first_.capacity() + bumped_.capacity() +
                       column_cells_.capacity() + row_cells_.capacity() + trace_.capacity()) *
                          sizeof(std::int32_t) +
                      tiles_.count() * sizeof(Tile) + tiles_.directory_bytes();
  for (const std::vector<QueueEntry>& bucket : buckets_) bytes += bucket.capacity() * sizeof(QueueEntry);
  return bytes;
}

void GridPlanner::set_learned_cost(const conditioning::Memory& memory, int layer) {
  assert(layer >= 0 && layer < memory.layer_count());
  clear_learned_cost();
  const conditioning::Grid& grid = memory.grid();
  const double resolution = config_.resolution;
  // The conditioning column of each planning column's centres, and the row of each row's, by the grid's own
  // rule (which treats the axes apart); off the grid below is INT_MIN and above INT_MAX, so that both lists
  // are sorted and a memory cell's planning cells are found by binary search.
  const Eigen::Vector2d inside = grid.center({0, 0});
  const auto conditioning_index = [](std::optional<conditioning::CellIndex> c,
                                     std::int32_t conditioning::CellIndex::*axis, double offset) {
    if (c) return (*c).*axis;
    return offset < 0.0 ? std::numeric_limits<std::int32_t>::min() : std::numeric_limits<std::int32_t>::max();
  };
  column_cells_.resize(static_cast<std::size_t>(width_));
  for (int i = 0; i < width_; ++i) {
    const double x = origin_.x() + resolution * (i + 0.5);
    column_cells_[static_cast<std::size_t>(i)] =
        conditioning_index(grid.cell_of({x, inside.y()}), &conditioning::CellIndex::x, x - inside.x());
  }
  row_cells_.resize(static_cast<std::size_t>(height_));
  for (int j = 0; j < height_; ++j) {
    const double y = origin_.y() + resolution * (j + 0.5);
    row_cells_[static_cast<std::size_t>(j)] =
        conditioning_index(grid.cell_of({inside.x(), y}), &conditioning::CellIndex::y, y - inside.y());
  }
  if (config_.spread_learned && robot_radius_ > 0.0) {
    stamp_spread(memory, layer);
  } else {
    memory.for_each_cell(layer, [&](conditioning::CellIndex cell, const conditioning::CellState& state) {
      if (!(state.v > 0.0)) return;
      const float extra = static_cast<float>(config_.v_weight * state.v / 100.0);
      const bool forbid = state.v >= config_.forbid_above;
      // The columns and the rows whose centres the cell holds: one run of each, as both lists are sorted.
      const auto [i_first, i_last] = std::equal_range(column_cells_.begin(), column_cells_.end(), cell.x);
      const auto [j_first, j_last] = std::equal_range(row_cells_.begin(), row_cells_.end(), cell.y);
      add_stamp(static_cast<int>(i_first - column_cells_.begin()),
                static_cast<int>(i_last - column_cells_.begin()) - 1,
                static_cast<int>(j_first - row_cells_.begin()),
                static_cast<int>(j_last - row_cells_.begin()) - 1, extra, forbid);
    });
  }
  index_stamps();
  apply_stamps_to_tiles(true);
}

void GridPlanner::add_stamp(int i0, int i1, int j0, int j1, float extra, bool forbid) {
  if (i0 > i1 || j0 > j1) return;
  stamps_.push_back({i0 + 1, i1 + 1, j0 + 1, j1 + 1, extra, forbid});
  forbidding_ += forbid ? 1 : 0;
}

void GridPlanner::index_stamps() {
  const int columns = tiles_.columns();
  const std::size_t tiles = static_cast<std::size_t>(columns) * static_cast<std::size_t>(tiles_.rows());
  tile_first_.assign(tiles + 1, 0);
  const auto for_each_tile = [&](const Stamp& s, auto&& f) {
    for (int ty = s.y0 >> kTileShift; ty <= s.y1 >> kTileShift; ++ty) {
      for (int tx = s.x0 >> kTileShift; tx <= s.x1 >> kTileShift; ++tx)
        f(static_cast<std::size_t>(ty) * static_cast<std::size_t>(columns) + static_cast<std::size_t>(tx));
    }
  };
  for (const Stamp& s : stamps_) for_each_tile(s, [&](std::size_t t) { ++tile_first_[t + 1]; });
  for (std::size_t t = 0; t < tiles; ++t) tile_first_[t + 1] += tile_first_[t];
  tile_stamps_.resize(static_cast<std::size_t>(tile_first_[tiles]));
  std::vector<std::int32_t> next(tile_first_.begin(), tile_first_.end() - 1);
  for (std::size_t k = 0; k < stamps_.size(); ++k) {
    for_each_tile(stamps_[k], [&](std::size_t t) {
      tile_stamps_[static_cast<std::size_t>(next[t]++)] = static_cast<std::int32_t>(k);
    });
  }
}

void GridPlanner::apply_stamps_to_tiles(bool set) {
  if (tiles_.count() == 0) return;
  for (const Stamp& s : stamps_) {
    for (int y = s.y0; y <= s.y1; ++y) {
      for (int x = s.x0; x <= s.x1; ++x) {
        Tile* tile = tiles_.find(x >> kTileShift, y >> kTileShift);
        if (tile == nullptr) continue;
        const auto k =
            static_cast<std::size_t>(((y & (kTileSide - 1)) << kTileShift) | (x & (kTileSide - 1)));
        if (set) {
          tile->learned[k] = std::max(tile->learned[k], s.extra);
          if (s.forbid) tile->state[k] |= kForbidden;
        } else {
          tile->learned[k] = 0.0f;
          tile->state[k] &= ~kForbidden;
        }
      }
    }
  }
}

void GridPlanner::stamp_spread(const conditioning::Memory& memory, int layer) {
  const conditioning::Grid& grid = memory.grid();
  const double r = config_.resolution;
  memory.for_each_cell(layer, [&](conditioning::CellIndex cell, const conditioning::CellState& state) {
    if (!(state.v > 0.0)) return;
    const float extra = static_cast<float>(config_.v_weight * state.v / 100.0);
    const bool forbid = state.v >= config_.forbid_above;
    // The planning cells whose centres lie within the robot's radius of the conditioning cell's square.
    const Eigen::Vector2d lo = grid.center(cell).array() - (0.5 * grid.cell_size() + robot_radius_);
    const Eigen::Vector2d hi = grid.center(cell).array() + (0.5 * grid.cell_size() + robot_radius_);
    const int i0 = std::max(0, static_cast<int>(std::ceil((lo.x() - origin_.x()) / r - 0.5)));
    const int j0 = std::max(0, static_cast<int>(std::ceil((lo.y() - origin_.y()) / r - 0.5)));
    const int i1 = std::min(width_ - 1, static_cast<int>(std::floor((hi.x() - origin_.x()) / r - 0.5)));
    const int j1 = std::min(height_ - 1, static_cast<int>(std::floor((hi.y() - origin_.y()) / r - 0.5)));
    add_stamp(i0, i1, j0, j1, extra, forbid);
  });
}

void GridPlanner::clear_learned_cost() {
  apply_stamps_to_tiles(false);
  stamps_.clear();
  tile_stamps_.clear();
  tile_first_.clear();
  forbidding_ = 0;
}

void GridPlanner::add_temporary_obstacle(const Eigen::Vector2d& p_W, double radius) {
  const double reach = radius + inflation_radius_;
  const double r = config_.resolution;
  const int i0 = static_cast<int>(std::floor((p_W.x() - reach - origin_.x()) / r));
  const int j0 = static_cast<int>(std::floor((p_W.y() - reach - origin_.y()) / r));
  const int i1 = static_cast<int>(std::floor((p_W.x() + reach - origin_.x()) / r));
  const int j1 = static_cast<int>(std::floor((p_W.y() + reach - origin_.y()) / r));
  for (int j = std::max(j0, 0); j <= std::min(j1, height_ - 1); ++j) {
    for (int i = std::max(i0, 0); i <= std::min(i1, width_ - 1); ++i) {
      const Eigen::Vector2d centre = origin_ + r * Eigen::Vector2d(i + 0.5, j + 0.5);
      if ((centre - p_W).norm() > reach) continue;
      const auto k = static_cast<std::int32_t>(index(i, j));
      bumped_.push_back(k);
      update_tile_flags(k, kBumped, 0);
    }
  }
  std::sort(bumped_.begin(), bumped_.end());
  bumped_.erase(std::unique(bumped_.begin(), bumped_.end()), bumped_.end());
}

void GridPlanner::clear_temporary_obstacles() {
  for (const std::int32_t k : bumped_) update_tile_flags(k, 0, kBumped);
  bumped_.clear();
}

std::int32_t GridPlanner::cell_at(const Eigen::Vector2d& p_W) const {
  const double fi = std::floor((p_W.x() - origin_.x()) / config_.resolution);
  const double fj = std::floor((p_W.y() - origin_.y()) / config_.resolution);
  if (!(fi >= 0.0 && fj >= 0.0 && fi < width_ && fj < height_)) return -1;
  return static_cast<std::int32_t>(index(static_cast<int>(fi), static_cast<int>(fj)));
}

Eigen::Vector2d GridPlanner::center_of(std::int32_t cell) const {
  const int i = cell % stride_ - 1;
  const int j = cell / stride_ - 1;
  return origin_ + config_.resolution * Eigen::Vector2d(i + 0.5, j + 0.5);
}

std::int32_t GridPlanner::nearest_free(const Eigen::Vector2d& p_W) const {
  const double radius = inflation_radius_;
  if (!(radius > 0.0)) return -1;
  const double resolution = config_.resolution;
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
      if (bit(blocked_bits_, k)) continue;
      const double d2 = (center_of(k) - p_W).squaredNorm();
      if (d2 <= best_d2 && (best < 0 || d2 < best_d2)) {
        best = k;
        best_d2 = d2;
      }
    }
  }
  return best;
}

// A radix heap (Ahuja, Mehlhorn, Orlin and Tarjan, 1990) on the bits of f. With a consistent heuristic A*
// takes f values out in non-decreasing order, which is all a radix heap needs; a push is O(1) and a pop
// moves entries down a few buckets, without the unpredictable branches of a binary heap's sift-down.
// Bucket b holds keys whose highest bit differing from `last_` is bit b - 1; bucket 0 holds keys equal to
// it, taken last in, first out. It lives on the stack of one search, over the planner's reused buckets, so
// that the compiler can keep its counters in registers.
class GridPlanner::RadixQueue {
 public:
  explicit RadixQueue(std::array<std::vector<QueueEntry>, kBuckets>& buckets) : buckets_(buckets) {
    for (std::vector<QueueEntry>& bucket : buckets_) bucket.clear();
  }

  void push(QueueEntry entry) {
    // f can come out one rounding error below the f just taken out, where exact arithmetic would give it
    // equal: it is queued as equal, which cannot change the search beyond that rounding error.
    entry.key = std::max(entry.key, last_);
    const int b = bucket_of(entry.key);
    buckets_[b].push_back(entry);
    note(b, entry.key);
  }

  // Takes out an entry of the smallest key into `out`; false when the queue is empty. Entries that
  // stale(entry) says are useless (their cell is expanded already) are dropped when met while refilling
  // bucket 0, rather than moved down again and taken out later.
  template <typename Stale>
  bool pop(QueueEntry& out, const Stale& stale) {
    while ((filled_ & 1) == 0) {
      if (filled_ == 0) return false;
      // Refill bucket 0: the lowest filled bucket's smallest key becomes last_, and its entries all move
      // to lower buckets, those equal to it to bucket 0.
      const int b = std::countr_zero(filled_);
      std::vector<QueueEntry>& from = buckets_[b];
      last_ = smallest_[b];
      filled_ &= ~(std::uint64_t{1} << b);
      for (const QueueEntry& e : from) {
        if (stale(e)) continue;
        const int to = bucket_of(e.key);
        buckets_[to].push_back(e);
        note(to, e.key);
      }
      from.clear();
    }
    std::vector<QueueEntry>& first = buckets_[0];
    out = first.back();
    first.pop_back();
    if (first.empty()) filled_ &= ~std::uint64_t{1};
    return true;
  }

 private:
  int bucket_of(std::uint64_t key) const { return 64 - std::countl_zero(key ^ last_); }  // 0 when equal
  // Bucket b has received a key: it is filled, and its smallest key is known without a scan.
  void note(int b, std::uint64_t key) {
    const std::uint64_t bit = std::uint64_t{1} << b;
    smallest_[b] = (filled_ & bit) == 0 || key < smallest_[b] ? key : smallest_[b];
    filled_ |= bit;
  }

  std::array<std::vector<QueueEntry>, kBuckets>& buckets_;
  std::array<std::uint64_t, kBuckets> smallest_{};  // the smallest key of each filled bucket
  std::uint64_t filled_ = 0;                        // bit b set when bucket b holds entries
  std::uint64_t last_ = 0;                          // the key taken out last
};

void GridPlanner::next_stamp() {
  // Each search uses two stamps: reached, and expanded. Before they outgrow their bits, every cell's stamp
  // is reset once.
  constexpr std::uint32_t kMaxStamp = (std::uint32_t{1} << (32 - kStampShift)) - 1;
  if (stamp_ + 3 > kMaxStamp) {
    tiles_.for_each([](int, int, Tile& tile) {
      for (std::uint32_t& state : tile.state) state &= (std::uint32_t{1} << kStampShift) - 1;
    });
    stamp_ = 0;
  }
  stamp_ += 2;
}

bool GridPlanner::search(std::int32_t start, std::int32_t goal, std::uint32_t avoid, std::int64_t& expanded) {
  next_stamp();
  const std::uint32_t reached = stamp_;
  const std::uint32_t closed = stamp_ + 1;
  const double straight = config_.resolution;
  const double diagonal = config_.resolution * std::numbers::sqrt2;
  const int stride = stride_;
  const int goal_x = goal % stride;
  const int goal_y = goal / stride;
  // Octile distance [m]: exact on an empty grid, so admissible and consistent when costs are >= length.
  const auto heuristic = [=](int x, int y) {
    const int dx = std::abs(x - goal_x);
    const int dy = std::abs(y - goal_y);
    const int lo = std::min(dx, dy);
    return straight * (dx + dy - 2 * lo) + diagonal * lo;
  };
  static constexpr std::array<int, 8> kDx = {1, -1, 0, 0, 1, -1, 1, -1};
  static constexpr std::array<int, 8> kDy = {0, 0, 1, -1, 1, 1, -1, -1};
  // The same moves within a tile.
  static constexpr std::array<int, 8> kLocal = {
      1, -1, kTileSide, -kTileSide, kTileSide + 1, kTileSide - 1, -kTileSide + 1, -kTileSide - 1};
  constexpr int kMask = kTileSide - 1;
  constexpr std::uint32_t kKeepBelowStamp = (std::uint32_t{1} << kStampShift) - 1;
  const auto local = [](int x, int y) { return ((y & kMask) << kTileShift) | (x & kMask); };

  RadixQueue queue(buckets_);
  const int start_x = start % stride;
  const int start_y = start / stride;
  {
    Tile& t = tile_at(start_x, start_y);
    const int l = local(start_x, start_y);
    t.g[l] = 0.0;
    t.state[l] = (t.state[l] & kFlagMask) | (reached << kStampShift);
  }
  queue.push({std::bit_cast<std::uint64_t>(heuristic(start_x, start_y)), start_x, start_y});
  std::int64_t count = 0;
  bool found = false;
  // Popped entries lie in tiles that exist: they were reached.
  const auto expanded_already = [&](const QueueEntry& e) {
    return (tiles_.find(e.x >> kTileShift, e.y >> kTileShift)->state[local(e.x, e.y)] >> kStampShift) ==
           closed;
  };
  QueueEntry top{};
  while (queue.pop(top, expanded_already)) {
    Tile& tile = *tiles_.find(top.x >> kTileShift, top.y >> kTileShift);
    const int cell = local(top.x, top.y);
    const std::uint32_t state = tile.state[cell];
    if ((state >> kStampShift) == closed) continue;  // a stale entry: the cell was expanded at a lower cost
    tile.state[cell] = (state & kKeepBelowStamp) | (closed << kStampShift);
    ++count;
    if (top.x == goal_x && top.y == goal_y) {
      found = true;
      break;
    }
    const double g = tile.g[cell];
    // Expands the cell, with neighbour(k) giving the tile and local index of move k's cell.
    const auto expand = [&](const auto& neighbour) {
      // Relaxes the move k (a compile-time constant, so that its step and direction fold away).
      const auto relax = [&]<int k>(std::integral_constant<int, k>) {
        const auto [t, next] = neighbour(k);
        const std::uint32_t s = t->state[next];
        const std::uint32_t stamp = s >> kStampShift;
        if (stamp == closed) return;
        const double step = k < 4 ? straight : diagonal;
        const double next_g = g + step * (1.0 + static_cast<double>(t->learned[next]));
        if (stamp == reached && next_g >= t->g[next]) return;
        t->g[next] = next_g;
        t->state[next] =
            (s & kFlagMask) | (static_cast<std::uint32_t>(k) << kDirectionShift) | (reached << kStampShift);
        const int x = top.x + kDx[k];
        const int y = top.y + kDy[k];
        queue.push({std::bit_cast<std::uint64_t>(next_g + heuristic(x, y)), x, y});
      };
      const auto open = [&](int k) {
        const auto [t, next] = neighbour(k);
        return (t->state[next] & avoid) == 0;
      };
      // A diagonal move needs the two orthogonal cells beside it open.
      const bool px = open(0);
      const bool mx = open(1);
      const bool py = open(2);
      const bool my = open(3);
      if (px) relax(std::integral_constant<int, 0>{});
      if (mx) relax(std::integral_constant<int, 1>{});
      if (py) relax(std::integral_constant<int, 2>{});
      if (my) relax(std::integral_constant<int, 3>{});
      if (px && py && open(4)) relax(std::integral_constant<int, 4>{});
      if (mx && py && open(5)) relax(std::integral_constant<int, 5>{});
      if (px && my && open(6)) relax(std::integral_constant<int, 6>{});
      if (mx && my && open(7)) relax(std::integral_constant<int, 7>{});
    };
    const int lx = top.x & kMask;
    const int ly = top.y & kMask;
    if (lx > 0 && lx < kMask && ly > 0 && ly < kMask) {
      // All eight neighbours in the same tile: the common case.
      expand([&](int k) { return std::pair<Tile*, int>(&tile, cell + kLocal[k]); });
    } else {
      expand([&](int k) {
        const int x = top.x + kDx[k];
        const int y = top.y + kDy[k];
        return std::pair<Tile*, int>(&tile_at(x, y), local(x, y));
      });
    }
  }
  expanded += count;
  return found;
}

PlanResult GridPlanner::plan(const Eigen::Vector2d& start, const Eigen::Vector2d& goal) {
  PlanResult result;
  std::int32_t start_cell = cell_at(start);
  if (start_cell < 0 || obstacle(start_cell)) {
    result.status = PlanStatus::kStartBlocked;
    return result;
  }
  if (bit(blocked_bits_, start_cell)) {
    start_cell = nearest_free(start);
    if (start_cell < 0) {
      result.status = PlanStatus::kStartBlocked;
      return result;
    }
  }
  const std::int32_t goal_cell = cell_at(goal);
  if (goal_cell < 0 || bit(blocked_bits_, goal_cell)) {
    result.status = PlanStatus::kGoalBlocked;
    return result;
  }

  bool found = false;
  result.status = PlanStatus::kOk;
  if (forbidding_ == 0 && bumped_.empty()) {
    found = search(start_cell, goal_cell, kBlockedStatic, result.expanded);
  } else {
    // An avoided goal cannot be reached without avoided cells: skip the search that would prove it.
    if (!avoided(goal_cell))
      found = search(start_cell, goal_cell, kBlockedStatic | kAvoided, result.expanded);
    if (!found) {
      found = search(start_cell, goal_cell, kBlockedStatic, result.expanded);
      result.status = PlanStatus::kOkThroughForbidden;
    }
  }
  if (!found) {
    result.status = PlanStatus::kNoPath;
    return result;
  }

  // The goal and every cell traced back from it were reached by this search: their tiles exist.
  const auto tile_of = [this](std::int32_t cell) -> const Tile& {
    return *tiles_.find(cell % stride_ >> kTileShift, cell / stride_ >> kTileShift);
  };
  const auto local = [this](std::int32_t cell) {
    return static_cast<std::size_t>(((cell / stride_ & (kTileSide - 1)) << kTileShift) |
                                    (cell % stride_ & (kTileSide - 1)));
  };
  trace_.clear();
  for (std::int32_t cell = goal_cell;;
       cell -= offsets_[(tile_of(cell).state[local(cell)] >> kDirectionShift) & 7]) {
    trace_.push_back(cell);
    if (cell == start_cell) break;
  }
  result.path.reserve(trace_.size() + 2);
  const auto append = [&result](const Eigen::Vector2d& p) {
    if (result.path.empty() || result.path.back() != p) result.path.push_back(p);
  };
  append(start);
  for (auto it = trace_.rbegin(); it != trace_.rend(); ++it) append(center_of(*it));
  append(goal);
  result.cost = tile_of(goal_cell).g[local(goal_cell)];
  for (std::size_t k = 1; k < result.path.size(); ++k)
    result.length += (result.path[k] - result.path[k - 1]).norm();
  return result;
}

double GridPlanner::learned_along(std::span<const Eigen::Vector2d> path) const {
  double sum = 0.0;
  for (const Eigen::Vector2d& p : path) {
    const std::int32_t cell = cell_at(p);
    if (cell >= 0) sum += learned(cell % stride_ - 1, cell / stride_ - 1);
  }
  return sum;
}

}  // namespace groundhog::planning
