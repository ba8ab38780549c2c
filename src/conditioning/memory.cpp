#include <algorithm>
#include <cassert>
#include <charconv>
#include <numeric>
#include <string>
#include <vector>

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

// The shortest text that reads back as the same double: two values that differ never print the same.
std::string exact(double x) {
  char text[32];
  const auto result = std::to_chars(text, text + sizeof text, x);
  return std::string(text, result.ptr);
}

std::string point(const Eigen::Vector2d& p) {
  std::string text = "(";
  text += exact(p.x());
  text += ", ";
  text += exact(p.y());
  text += ')';
  return text;
}

const char* keying_name(LayerKeying keying) {
  return keying == LayerKeying::kHourOfDay ? "hour_of_day" : "weekday_hour";
}

}  // namespace

std::string find_mismatch(const Memory& memory, const Grid& grid, std::optional<LayerKeying> keying) {
  const Grid& m = memory.grid();
  // Each property that differs, by name.
  std::vector<std::string> differences;
  if (m.cols() != grid.cols() || m.rows() != grid.rows()) {
    differences.push_back("is " + std::to_string(m.cols()) + " x " + std::to_string(m.rows()) +
                          " cells, the scenario's " + std::to_string(grid.cols()) + " x " +
                          std::to_string(grid.rows()));
  }
  if (m.origin() != grid.origin())
    differences.push_back("has its origin at " + point(m.origin()) + ", the scenario's at " +
                          point(grid.origin()));
  if (m.cell_size() != grid.cell_size()) {
    differences.push_back("has cells of " + exact(m.cell_size()) + " m, the scenario's of " +
                          exact(grid.cell_size()) + " m");
  }
  if (!differences.empty()) {
    std::string message = "the memory's grid " + differences[0];
    for (std::size_t i = 1; i < differences.size(); ++i) message += "; it " + differences[i];
    return message;
  }
  if (keying && memory.keying() != *keying) {
    return std::string("the memory's keying (") + keying_name(memory.keying()) + ") is not the scenario's (" +
           keying_name(*keying) + ")";
  }
  return {};
}

}  // namespace groundhog::conditioning
