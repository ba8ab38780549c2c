#pragma once

#include <cassert>
#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <groundhog/conditioning/cell_table.h>
#include <groundhog/conditioning/conditioning_config.h>
#include <groundhog/conditioning/event.h>
#include <groundhog/conditioning/grid.h>
#include <groundhog/core/week_time.h>

namespace groundhog::conditioning {

/// The V matrices: one layer per hour key, sparse so that memory grows with the cells touched and not with
/// the area of the map.
class Memory {
 public:
  Memory(Grid grid, LayerKeying keying);

  const Grid& grid() const { return grid_; }
  LayerKeying keying() const { return keying_; }
  /// 24 for hour-of-day keying, 120 for weekday-and-hour keying.
  int layer_count() const { return static_cast<int>(tables_.size()); }
  /// The layer that holds a moment.
  int layer_of(const WeekTime& time) const;
  int layer_of(Weekday weekday, int hour) const;
  /// The hour of the day, and for weekday keying the weekday, of a layer.
  int hour_of_layer(int layer) const { return layer % kHoursPerDay; }
  Weekday weekday_of_layer(int layer) const { return static_cast<Weekday>(layer / kHoursPerDay); }

  /// V of a cell in a layer; 0 for a cell never touched.
  double v(int layer, CellIndex cell) const;
  const CellState* find(int layer, CellIndex cell) const {
    if (!grid_.contains(cell)) return nullptr;
    const std::int64_t linear = grid_.linear(cell);
    if (linear >> CellTable::kKeyBits != 0) return find_far(layer, linear);
    return tables_[static_cast<std::size_t>(layer)].find(static_cast<CellTable::Key>(linear));
  }
  /// The cell's state, created empty if it was not there. The cell must be on the grid.
  CellState& touch(int layer, CellIndex cell) {
    assert(grid_.contains(cell));
    const std::int64_t linear = grid_.linear(cell);
    if (linear >> CellTable::kKeyBits != 0) return touch_far(layer, linear);
    return tables_[static_cast<std::size_t>(layer)].touch(static_cast<CellTable::Key>(linear));
  }
  /// Forgets a cell in a layer.
  void erase(int layer, CellIndex cell);

  /// Cells stored in a layer, and in all layers.
  std::size_t cell_count(int layer) const;
  std::size_t cell_count() const;
  /// Heap the cells take [B]: their tables' slots, used or not, and the tables.
  std::size_t allocated_bytes() const;
  /// A layer's cells in row-major order, for output that must not depend on hashing.
  std::vector<std::pair<CellIndex, const CellState*>> sorted_cells(int layer) const;
  /// Visits every stored cell of a layer in unspecified order: f(CellIndex, const CellState&).
  template <typename F>
  void for_each_cell(int layer, F&& f) const {
    const auto visit = [&](std::int64_t page, const CellTable& table) {
      table.for_each([&](CellTable::Key key, const CellState& state) {
        f(grid_.from_linear(page << CellTable::kKeyBits | key), state);
      });
    };
    visit(0, tables_[static_cast<std::size_t>(layer)]);
    for (auto it = far_.lower_bound({layer, 1}); it != far_.end() && it->first.first == layer; ++it)
      visit(it->first.second, it->second);
  }

  /// The same grid, keying and cells with the same states.
  friend bool operator==(const Memory& a, const Memory& b);

 private:
  // A table's key is the low 24 bits of a cell's linear index, and the bits above are its page: a grid of
  // up to 4096 x 4096 cells (1.6 km square at 0.4 m) has only page 0.
  const CellState* find_far(int layer, std::int64_t linear) const;
  CellState& touch_far(int layer, std::int64_t linear);

  Grid grid_;
  LayerKeying keying_;
  std::vector<CellTable> tables_;                          // page 0 of each layer
  std::map<std::pair<int, std::int64_t>, CellTable> far_;  // the other pages by layer and page, as touched
};

/// Why a memory does not fit a scenario's grid (and, when given, keying): "the memory's grid (10 x 10 cells
/// from (0, 0), 0.4 m) is not the scenario's (12 x 10 cells from (0, 0), 0.4 m)"; "" when it fits.
std::string find_mismatch(const Memory& memory, const Grid& grid, std::optional<LayerKeying> keying);
/// Why a memory's grid is not the scenario's: "the memory's grid is 10 x 10 cells, the scenario's 12 x 10";
/// "" when it is.
std::string find_mismatch(const Grid& held, const Grid& grid);

}  // namespace groundhog::conditioning
