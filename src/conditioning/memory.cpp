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

namespace {

std::string describe(const Grid& g) {
  const auto number = [](double x) {
    std::string text = std::to_string(x);
    text.erase(text.find_last_not_of('0') + 1);
    if (text.back() == '.') text.pop_back();
    return text;
  };
  return std::to_string(g.cols()) + " x " + std::to_string(g.rows()) + " cells from (" +
         number(g.origin().x()) + ", " + number(g.origin().y()) + "), " + number(g.cell_size()) + " m";
}

const char* keying_name(LayerKeying keying) {
  return keying == LayerKeying::kHourOfDay ? "hour_of_day" : "weekday_hour";
}

}  // namespace

std::string find_mismatch(const Memory& memory, const Grid& grid, std::optional<LayerKeying> keying) {
  if (!(memory.grid() == grid))
    return "the memory's grid (" + describe(memory.grid()) + ") is not the scenario's (" + describe(grid) +
           ")";
  if (keying && memory.keying() != *keying) {
    return std::string("the memory's keying (") + keying_name(memory.keying()) + ") is not the scenario's (" +
           keying_name(*keying) + ")";
  }
  return {};
}

}  // namespace groundhog::conditioning
