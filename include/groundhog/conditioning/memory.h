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

/// Tables of cells by a cell's linear index, numbered 0..count-1. A table's key is the low 24 bits of the
/// index and the bits above are its page: a grid of up to 4096 x 4096 cells (1.6 km square at 0.4 m) has
/// only page 0, and the other pages are made as they are touched.
template <typename Table>
class PagedTables {
 public:
  using Value = typename Table::value_type;

  explicit PagedTables(std::size_t count) : near_(count) {}

  const Value* find(int table, std::int64_t linear) const {
    if (page_of(linear) != 0) {
      const auto it = far_.find({table, page_of(linear)});
      return it == far_.end() ? nullptr : it->second.find(key_of(linear));
    }
    return near_[static_cast<std::size_t>(table)].find(key_of(linear));
  }
  /// The cell's value, added empty if it was not there.
  Value& touch(int table, std::int64_t linear) {
    if (page_of(linear) != 0) return far_[{table, page_of(linear)}].touch(key_of(linear));
    return near_[static_cast<std::size_t>(table)].touch(key_of(linear));
  }
  void erase(int table, std::int64_t linear) {
    if (page_of(linear) == 0) {
      near_[static_cast<std::size_t>(table)].erase(key_of(linear));
      return;
    }
    const auto it = far_.find({table, page_of(linear)});
    if (it == far_.end()) return;
    it->second.erase(key_of(linear));
    if (it->second.size() == 0) far_.erase(it);
  }
  /// f(linear index, const Value&) for every cell of a table, in unspecified order.
  template <typename F>
  void for_each(int table, F&& f) const {
    const auto visit = [&](std::int64_t page, const Table& cells) {
      cells.for_each(
          [&](CellTable::Key key, const Value& value) { f(page << CellTable::kKeyBits | key, value); });
    };
    visit(0, near_[static_cast<std::size_t>(table)]);
    for (auto it = far_.lower_bound({table, 1}); it != far_.end() && it->first.first == table; ++it)
      visit(it->first.second, it->second);
  }
  /// f(const Value&) for every cell of every table.
  template <typename F>
  void for_each_value(F&& f) const {
    for (int table = 0; table < static_cast<int>(near_.size()); ++table)
      for_each(table, [&](std::int64_t, const Value& value) { f(value); });
  }
  std::size_t size(int table) const {
    std::size_t n = near_[static_cast<std::size_t>(table)].size();
    for (auto it = far_.lower_bound({table, 1}); it != far_.end() && it->first.first == table; ++it)
      n += it->second.size();
    return n;
  }
  std::size_t size() const {
    std::size_t n = 0;
    for (const Table& cells : near_) n += cells.size();
    for (const auto& [where, cells] : far_) n += cells.size();
    return n;
  }
  /// Heap the tables take [B].
  std::size_t allocated_bytes() const {
    std::size_t bytes = near_.capacity() * sizeof(Table);
    for (const Table& cells : near_) bytes += cells.allocated_bytes();
    // A map node: the key and table, and about four pointers' worth of tree links and allocation.
    for (const auto& [where, cells] : far_)
      bytes += sizeof(where) + sizeof(cells) + 32 + cells.allocated_bytes();
    return bytes;
  }
  // far_ holds no empty table (erase drops it), so that equal tables have the same pages.
  friend bool operator==(const PagedTables& a, const PagedTables& b) {
    return a.near_ == b.near_ && a.far_ == b.far_;
  }

 private:
  static std::int64_t page_of(std::int64_t linear) { return linear >> CellTable::kKeyBits; }
  static CellTable::Key key_of(std::int64_t linear) {
    return static_cast<CellTable::Key>(linear & ((std::int64_t{1} << CellTable::kKeyBits) - 1));
  }

  std::vector<Table> near_;                            // page 0 of each table
  std::map<std::pair<int, std::int64_t>, Table> far_;  // the other pages by table and page, as touched
};

/// The V matrices: one layer per hour key, sparse so that memory grows with the cells touched and not with
/// the area of the map. Keyed by weekday and hour, the weekdays of an hour that hold a cell's same state
/// share one copy of it (a WeekdayGroup), so that a layer's states are read and stored by value.
class Memory {
 public:
  Memory(Grid grid, LayerKeying keying);

  const Grid& grid() const { return grid_; }
  LayerKeying keying() const { return keying_; }
  /// 24 for hour-of-day keying, 120 for weekday-and-hour keying.
  int layer_count() const { return conditioning::layer_count(keying_); }
  /// The layer that holds a moment.
  int layer_of(const WeekTime& time) const;
  int layer_of(Weekday weekday, int hour) const;
  /// The hour of the day, and for weekday keying the weekday, of a layer.
  int hour_of_layer(int layer) const { return layer % kHoursPerDay; }
  Weekday weekday_of_layer(int layer) const { return static_cast<Weekday>(layer / kHoursPerDay); }

  /// V of a cell in a layer; 0 for a cell never touched.
  double v(int layer, CellIndex cell) const;
  /// The cell's state in a layer, or null. The pointer holds until the memory next changes: by weekday and
  /// hour, a store in another weekday's layer of the same hour may move it.
  const CellState* find(int layer, CellIndex cell) const {
    if (!grid_.contains(cell)) return nullptr;
    const std::int64_t linear = grid_.linear(cell);
    if (keying_ == LayerKeying::kHourOfDay) return hours_.find(layer, linear);
    return group_of(layer, linear);
  }
  /// Sets the cell's state in a layer, adding the cell if it was not there. The cell must be on the grid.
  /// The state is taken by value, so that it may be one the memory holds.
  void store(int layer, CellIndex cell, CellState state);
  /// Changes the cell's state in a layer by f(CellState&), adding the cell empty first if it was not there;
  /// the same as storing the changed copy, in place when the layer's state is not shared.
  template <typename F>
  void update(int layer, CellIndex cell, F&& f) {
    assert(grid_.contains(cell));
    if (keying_ == LayerKeying::kHourOfDay) {
      f(hours_.touch(layer, grid_.linear(cell)));
      return;
    }
    const CellState* held = find(layer, cell);
    CellState state = held != nullptr ? *held : CellState{};
    f(state);
    store(layer, cell, state);
  }
  /// Forgets a cell in a layer.
  void erase(int layer, CellIndex cell);

  /// Cells stored in a layer, and in all layers.
  std::size_t cell_count(int layer) const;
  std::size_t cell_count() const;
  /// States held: cell_count() by hour, each distinct state of an hour and cell once by weekday and hour.
  std::size_t state_count() const {
    return keying_ == LayerKeying::kHourOfDay ? hours_.size() : groups_.size();
  }
  /// Heap the cells take [B]: their tables' slots, used or not, and the tables.
  std::size_t allocated_bytes() const;
  /// A layer's cells in row-major order, for output that must not depend on hashing.
  std::vector<std::pair<CellIndex, const CellState*>> sorted_cells(int layer) const;
  /// Visits every stored cell of a layer in unspecified order: f(CellIndex, const CellState&). f must not
  /// change the memory.
  template <typename F>
  void for_each_cell(int layer, F&& f) const {
    if (keying_ == LayerKeying::kHourOfDay) {
      hours_.for_each(
          layer, [&](std::int64_t linear, const CellState& state) { f(grid_.from_linear(linear), state); });
      return;
    }
    const std::uint8_t bit = weekday_bit(layer);
    for (int g = 0; g < kWeekdayCount; ++g) {
      groups_.for_each(group_table(layer, g), [&](std::int64_t linear, const WeekdayGroup& group) {
        if ((group.weekdays & bit) != 0) f(grid_.from_linear(linear), static_cast<const CellState&>(group));
      });
    }
  }

  /// The same grid, keying and cells with the same states.
  friend bool operator==(const Memory& a, const Memory& b);

 private:
  // An hour's cell has a group for each distinct state its weekdays hold, in tables 0, 1, ... with no gap,
  // so that a look-up stops at the first table without the cell.
  int group_table(int layer, int group) const { return hour_of_layer(layer) * kWeekdayCount + group; }
  std::uint8_t weekday_bit(int layer) const {
    return static_cast<std::uint8_t>(1u << static_cast<int>(weekday_of_layer(layer)));
  }
  const WeekdayGroup* group_of(int layer, std::int64_t linear) const {
    const std::uint8_t bit = weekday_bit(layer);
    for (int g = 0; g < kWeekdayCount; ++g) {
      const WeekdayGroup* group = groups_.find(group_table(layer, g), linear);
      if (group == nullptr) return nullptr;
      if ((group->weekdays & bit) != 0) return group;
    }
    return nullptr;
  }
  // Where a cell's groups of the layer's hour stand: the one holding the layer's weekday, the one holding
  // `state` (when given), each -1 when none does, and how many there are.
  struct Groups {
    int mine = -1;
    int same = -1;
    int count = 0;
  };
  Groups groups_of(int layer, std::int64_t linear, const CellState* state) const;
  // Takes the layer's weekday out of group `group` of the `groups` the cell has, dropping the group when
  // no weekday is left in it (the last group moves into its place).
  void leave(int layer, std::int64_t linear, int group, int groups);

  Grid grid_;
  LayerKeying keying_;
  PagedTables<CellTable> hours_;    // by hour keying: a table per layer
  PagedTables<GroupTable> groups_;  // by weekday and hour: kWeekdayCount tables per hour
};

/// Why a memory does not fit a scenario's grid (and, when given, keying): "the memory's grid (10 x 10 cells
/// from (0, 0), 0.4 m) is not the scenario's (12 x 10 cells from (0, 0), 0.4 m)"; "" when it fits.
std::string find_mismatch(const Memory& memory, const Grid& grid, std::optional<LayerKeying> keying);
/// Why a memory's grid is not the scenario's: "the memory's grid is 10 x 10 cells, the scenario's 12 x 10";
/// "" when it is.
std::string find_mismatch(const Grid& held, const Grid& grid);

}  // namespace groundhog::conditioning
