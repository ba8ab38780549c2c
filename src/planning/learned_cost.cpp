#include "learned_cost.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <optional>

namespace groundhog::planning::detail {

void LearnedCost::set(const conditioning::CostMap& map, double lambda_present, const PlannerConfig& config,
                      double robot_radius, const StaticPlanes& planes, Tiles& tiles) {
  assert(lambda_present > 0.0);
  clear(tiles);
  const conditioning::Grid& grid = map.grid;
  const double r = planes.resolution();
  const Eigen::Vector2d& origin = planes.origin();
  const int width = planes.width();
  const int height = planes.height();
  // The conditioning column of each planning column's centres, and the row of each row's, by the grid's own
  // rule (which treats the axes apart); off the grid below is INT_MIN and above INT_MAX, so that both lists
  // are sorted and a memory cell's planning cells are found by binary search.
  const Eigen::Vector2d inside = grid.center({0, 0});
  const auto conditioning_index = [](std::optional<conditioning::CellIndex> c,
                                     std::int32_t conditioning::CellIndex::*axis, double offset) {
    if (c) return (*c).*axis;
    return offset < 0.0 ? std::numeric_limits<std::int32_t>::min() : std::numeric_limits<std::int32_t>::max();
  };
  column_cells_.resize(static_cast<std::size_t>(width));
  for (int i = 0; i < width; ++i) {
    const double x = origin.x() + r * (i + 0.5);
    column_cells_[static_cast<std::size_t>(i)] =
        conditioning_index(grid.cell_of({x, inside.y()}), &conditioning::CellIndex::x, x - inside.x());
  }
  row_cells_.resize(static_cast<std::size_t>(height));
  for (int j = 0; j < height; ++j) {
    const double y = origin.y() + r * (j + 0.5);
    row_cells_[static_cast<std::size_t>(j)] =
        conditioning_index(grid.cell_of({inside.x(), y}), &conditioning::CellIndex::y, y - inside.y());
  }
  const bool spread = config.spread_learned && robot_radius > 0.0;
  stamps_.reserve(map.cells.size());  // at most one a cell, not the doubling's spare
  for (const auto& [cell, v] : map.cells) {
    if (!(v > 0.0)) continue;
    const float extra = static_cast<float>(config.v_weight * v / lambda_present);
    const bool forbid = v >= config.forbid_above;
    if (spread) {
      // The planning cells whose centres lie within the robot's radius of the conditioning cell's square.
      const Eigen::Vector2d lo = grid.center(cell).array() - (0.5 * grid.cell_size() + robot_radius);
      const Eigen::Vector2d hi = grid.center(cell).array() + (0.5 * grid.cell_size() + robot_radius);
      const int i0 = std::max(0, static_cast<int>(std::ceil((lo.x() - origin.x()) / r - 0.5)));
      const int j0 = std::max(0, static_cast<int>(std::ceil((lo.y() - origin.y()) / r - 0.5)));
      const int i1 = std::min(width - 1, static_cast<int>(std::floor((hi.x() - origin.x()) / r - 0.5)));
      const int j1 = std::min(height - 1, static_cast<int>(std::floor((hi.y() - origin.y()) / r - 0.5)));
      add(i0, i1, j0, j1, extra, forbid);
      continue;
    }
    // The columns and the rows whose centres the cell holds: one run of each, as both lists are sorted.
    const auto [i_first, i_last] = std::equal_range(column_cells_.begin(), column_cells_.end(), cell.x);
    const auto [j_first, j_last] = std::equal_range(row_cells_.begin(), row_cells_.end(), cell.y);
    add(static_cast<int>(i_first - column_cells_.begin()),
        static_cast<int>(i_last - column_cells_.begin()) - 1, static_cast<int>(j_first - row_cells_.begin()),
        static_cast<int>(j_last - row_cells_.begin()) - 1, extra, forbid);
  }
  index(tiles);
  apply(tiles, true);
}

void LearnedCost::clear(Tiles& tiles) {
  apply(tiles, false);
  stamps_.clear();
  tile_stamps_.clear();
  tile_first_.clear();
  forbidding_ = 0;
}

void LearnedCost::add(int i0, int i1, int j0, int j1, float extra, bool forbid) {
  if (i0 > i1 || j0 > j1) return;
  stamps_.push_back({i0 + 1, i1 + 1, j0 + 1, j1 + 1, extra, forbid});
  forbidding_ += forbid ? 1 : 0;
}

void LearnedCost::index(const Tiles& tiles) {
  const int columns = tiles.columns();
  tile_columns_ = columns;
  const std::size_t count = static_cast<std::size_t>(columns) * static_cast<std::size_t>(tiles.rows());
  tile_first_.assign(count + 1, 0);
  const auto for_each_tile = [&](const Stamp& s, auto&& f) {
    for (int ty = s.y0 >> kTileShift; ty <= s.y1 >> kTileShift; ++ty) {
      for (int tx = s.x0 >> kTileShift; tx <= s.x1 >> kTileShift; ++tx)
        f(static_cast<std::size_t>(ty) * static_cast<std::size_t>(columns) + static_cast<std::size_t>(tx));
    }
  };
  for (const Stamp& s : stamps_) for_each_tile(s, [&](std::size_t t) { ++tile_first_[t + 1]; });
  for (std::size_t t = 0; t < count; ++t) tile_first_[t + 1] += tile_first_[t];
  tile_stamps_.resize(static_cast<std::size_t>(tile_first_[count]));
  std::vector<std::int32_t> next(tile_first_.begin(), tile_first_.end() - 1);
  for (std::size_t k = 0; k < stamps_.size(); ++k) {
    for_each_tile(stamps_[k], [&](std::size_t t) {
      tile_stamps_[static_cast<std::size_t>(next[t]++)] = static_cast<std::int32_t>(k);
    });
  }
}

void LearnedCost::apply(Tiles& tiles, bool set) const {
  if (tiles.count() == 0) return;
  for (const Stamp& s : stamps_) {
    for (int y = s.y0; y <= s.y1; ++y) {
      for (int x = s.x0; x <= s.x1; ++x) {
        Tile* tile = tiles.find_cell(x, y);
        if (tile == nullptr) continue;
        const auto k = static_cast<std::size_t>(tile_local(x, y));
        if (set) {
          tile->cell[k].learned = std::max(tile->cell[k].learned, s.extra);
          if (s.forbid) tile->cell[k].state |= kForbidden;
        } else {
          tile->cell[k].learned = 0.0f;
          tile->cell[k].state &= ~kForbidden;
        }
      }
    }
  }
}

template <typename F>
void LearnedCost::for_each_stamp_at(int x, int y, F&& f) const {
  if (stamps_.empty()) return;
  const std::size_t t = static_cast<std::size_t>(y >> kTileShift) * static_cast<std::size_t>(tile_columns_) +
                        static_cast<std::size_t>(x >> kTileShift);
  for (auto k = tile_first_[t]; k < tile_first_[t + 1]; ++k)
    f(stamps_[static_cast<std::size_t>(tile_stamps_[static_cast<std::size_t>(k)])]);
}

bool LearnedCost::forbidden(int i, int j) const {
  if (forbidding_ == 0) return false;
  bool forbid = false;
  for_each_stamp_at(i + 1, j + 1, [&](const Stamp& s) {
    forbid = forbid || (s.forbid && i + 1 >= s.x0 && i + 1 <= s.x1 && j + 1 >= s.y0 && j + 1 <= s.y1);
  });
  return forbid;
}

float LearnedCost::extra(int i, int j) const {
  float extra = 0.0f;
  for_each_stamp_at(i + 1, j + 1, [&](const Stamp& s) {
    if (i + 1 >= s.x0 && i + 1 <= s.x1 && j + 1 >= s.y0 && j + 1 <= s.y1) extra = std::max(extra, s.extra);
  });
  return extra;
}

void LearnedCost::stamp(Tile& tile, int x0, int y0, int x1, int y1) const {
  const auto local = [](int x, int y) { return static_cast<std::size_t>((y << kTileShift) | x); };
  for_each_stamp_at(x0, y0, [&](const Stamp& stamp) {
    for (int y = std::max(stamp.y0, y0); y <= std::min(stamp.y1, y1 - 1); ++y) {
      for (int x = std::max(stamp.x0, x0); x <= std::min(stamp.x1, x1 - 1); ++x) {
        float& learned = tile.cell[local(x - x0, y - y0)].learned;
        learned = std::max(learned, stamp.extra);
        if (stamp.forbid) tile.cell[local(x - x0, y - y0)].state |= kForbidden;
      }
    }
  });
}

std::size_t LearnedCost::bytes() const {
  return stamps_.capacity() * sizeof(Stamp) + (tile_stamps_.capacity() + tile_first_.capacity() +
                                               column_cells_.capacity() + row_cells_.capacity()) *
                                                  sizeof(std::int32_t);
}

}  // namespace groundhog::planning::detail
