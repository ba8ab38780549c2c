#include <algorithm>
#include <cassert>
#include <numeric>

#include <groundhog/conditioning/memory.h>

namespace groundhog::conditioning {

int CellState::count_of(EventType type) const {
  return static_cast<int>(std::count(entries().begin(), entries().end(), type));
}

void CellState::add_entry(EventType type) {
  assert(count_ < kCapacity);
  entries_[count_++] = type;
}

Memory::Memory(Grid grid, LayerKeying keying)
    : grid_(std::move(grid)),
      keying_(keying),
      layers_(keying == LayerKeying::kHourOfDay ? kHoursPerDay : kHoursPerDay * kWeekdayCount) {}

int Memory::layer_of(Weekday weekday, int hour) const {
  assert(hour >= 0 && hour < kHoursPerDay);
  if (keying_ == LayerKeying::kHourOfDay) return hour;
  return static_cast<int>(weekday) * kHoursPerDay + hour;
}

int Memory::layer_of(const WeekTime& time) const { return layer_of(time.weekday, time.hour()); }

double Memory::v(int layer, CellIndex cell) const {
  const CellState* state = find(layer, cell);
  return state ? state->v : 0.0;
}

const CellState* Memory::find(int layer, CellIndex cell) const {
  if (!grid_.contains(cell)) return nullptr;
  const auto& cells = layers_[layer];
  const auto it = cells.find(grid_.linear(cell));
  return it == cells.end() ? nullptr : &it->second;
}

CellState& Memory::touch(int layer, CellIndex cell) {
  assert(grid_.contains(cell));
  return layers_[layer][grid_.linear(cell)];
}

void Memory::erase(int layer, CellIndex cell) { layers_[layer].erase(grid_.linear(cell)); }

std::size_t Memory::cell_count() const {
  return std::accumulate(layers_.begin(), layers_.end(), std::size_t{0},
                         [](std::size_t sum, const auto& cells) { return sum + cells.size(); });
}

std::vector<std::pair<CellIndex, const CellState*>> Memory::sorted_cells(int layer) const {
  std::vector<std::pair<std::int64_t, const CellState*>> by_index;
  by_index.reserve(layers_[layer].size());
  for (const auto& [index, state] : layers_[layer]) by_index.emplace_back(index, &state);
  std::sort(by_index.begin(), by_index.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<std::pair<CellIndex, const CellState*>> out;
  out.reserve(by_index.size());
  for (const auto& [index, state] : by_index) out.emplace_back(grid_.from_linear(index), state);
  return out;
}

}  // namespace groundhog::conditioning
