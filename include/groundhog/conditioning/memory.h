#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include <groundhog/conditioning/conditioning_config.h>
#include <groundhog/conditioning/event.h>
#include <groundhog/conditioning/grid.h>
#include <groundhog/core/week_time.h>

namespace groundhog::conditioning {

/// What one cell remembers at one hour: its associative strength and the event types met there (4.2).
class CellState {
 public:
  /// Room for every type at most twice; a config may allow fewer, never more (find_problem checks).
  static constexpr int kCapacity = 2 * kEventTypeCount;

  double v = 0.0;  ///< associative strength, lambda_absent..lambda_present

  std::span<const EventType> entries() const { return {entries_.data(), count_}; }
  int count_of(EventType type) const;
  /// Stores the type; the caller keeps the per-type limit.
  void add_entry(EventType type);
  void clear_entries() { count_ = 0; }

  friend bool operator==(const CellState& a, const CellState& b) {
    return a.v == b.v &&
           std::equal(a.entries().begin(), a.entries().end(), b.entries().begin(), b.entries().end());
  }

 private:
  std::array<EventType, kCapacity> entries_{};
  std::uint8_t count_ = 0;
};

/// The V matrices: one layer per hour key, sparse so that memory grows with the cells touched and not with
/// the area of the map.
class Memory {
 public:
  Memory(Grid grid, LayerKeying keying);

  const Grid& grid() const { return grid_; }
  LayerKeying keying() const { return keying_; }
  /// 24 for hour-of-day keying, 120 for weekday-and-hour keying.
  int layer_count() const { return static_cast<int>(layers_.size()); }
  /// The layer that holds a moment.
  int layer_of(const WeekTime& time) const;
  int layer_of(Weekday weekday, int hour) const;
  /// The hour of the day, and for weekday keying the weekday, of a layer.
  int hour_of_layer(int layer) const { return layer % kHoursPerDay; }
  Weekday weekday_of_layer(int layer) const { return static_cast<Weekday>(layer / kHoursPerDay); }

  /// V of a cell in a layer; 0 for a cell never touched.
  double v(int layer, CellIndex cell) const;
  const CellState* find(int layer, CellIndex cell) const;
  /// The cell's state, created empty if it was not there. The cell must be on the grid.
  CellState& touch(int layer, CellIndex cell);
  /// Forgets a cell in a layer.
  void erase(int layer, CellIndex cell);

  /// Cells stored in a layer, and in all layers.
  std::size_t cell_count(int layer) const { return layers_[layer].size(); }
  std::size_t cell_count() const;
  /// A layer's cells in row-major order, for output that must not depend on hashing.
  std::vector<std::pair<CellIndex, const CellState*>> sorted_cells(int layer) const;
  /// Visits every stored cell of a layer in unspecified order: f(CellIndex, const CellState&).
  template <typename F>
  void for_each_cell(int layer, F&& f) const {
    for (const auto& [index, state] : layers_[layer]) f(grid_.from_linear(index), state);
  }

  friend bool operator==(const Memory&, const Memory&) = default;

 private:
  Grid grid_;
  LayerKeying keying_;
  std::vector<std::unordered_map<std::int64_t, CellState>> layers_;
};

/// Why a memory does not fit a scenario's grid (and, when given, keying): "the memory's grid (10 x 10 cells
/// from (0, 0), 0.4 m) is not the scenario's (12 x 10 cells from (0, 0), 0.4 m)"; "" when it fits.
std::string find_mismatch(const Memory& memory, const Grid& grid, std::optional<LayerKeying> keying);

}  // namespace groundhog::conditioning
