#include <algorithm>
#include <cassert>
#include <charconv>
#include <string>
#include <vector>

#include <groundhog/conditioning/memory.h>

namespace groundhog::conditioning {

Memory::Memory(Grid grid, LayerKeying keying)
    : grid_(std::move(grid)),
      keying_(keying),
      tables_(static_cast<std::size_t>(conditioning::layer_count(keying))) {}

int Memory::layer_of(Weekday weekday, int hour) const {
  assert(hour >= 0 && hour < kHoursPerDay);
  return layer_index(keying_, weekday, hour);
}

int Memory::layer_of(const WeekTime& time) const { return layer_of(time.weekday, time.hour()); }

double Memory::v(int layer, CellIndex cell) const {
  const CellState* state = find(layer, cell);
  return state ? state->v : 0.0;
}

namespace {

std::int64_t page_of(std::int64_t linear) { return linear >> CellTable::kKeyBits; }
CellTable::Key key_of(std::int64_t linear) {
  return static_cast<CellTable::Key>(linear & ((std::int64_t{1} << CellTable::kKeyBits) - 1));
}

}  // namespace

const CellState* Memory::find_far(int layer, std::int64_t linear) const {
  const auto it = far_.find({layer, page_of(linear)});
  return it == far_.end() ? nullptr : it->second.find(key_of(linear));
}

CellState& Memory::touch_far(int layer, std::int64_t linear) {
  return far_[{layer, page_of(linear)}].touch(key_of(linear));
}

void Memory::erase(int layer, CellIndex cell) {
  const std::int64_t linear = grid_.linear(cell);
  const std::int64_t page = page_of(linear);
  if (page == 0) {
    tables_[static_cast<std::size_t>(layer)].erase(key_of(linear));
    return;
  }
  const auto it = far_.find({layer, page});
  if (it == far_.end()) return;
  it->second.erase(key_of(linear));
  if (it->second.size() == 0) far_.erase(it);
}

std::size_t Memory::cell_count(int layer) const {
  std::size_t count = tables_[static_cast<std::size_t>(layer)].size();
  for (auto it = far_.lower_bound({layer, 1}); it != far_.end() && it->first.first == layer; ++it)
    count += it->second.size();
  return count;
}

std::size_t Memory::cell_count() const {
  std::size_t count = 0;
  for (const CellTable& cells : tables_) count += cells.size();
  for (const auto& [where, cells] : far_) count += cells.size();
  return count;
}

std::size_t Memory::allocated_bytes() const {
  std::size_t bytes = tables_.capacity() * sizeof(CellTable);
  for (const CellTable& cells : tables_) bytes += cells.allocated_bytes();
  // A map node: the key and table, and about four pointers' worth of tree links and allocation.
  for (const auto& [where, cells] : far_)
    bytes += sizeof(where) + sizeof(cells) + 32 + cells.allocated_bytes();
  return bytes;
}

std::vector<std::pair<CellIndex, const CellState*>> Memory::sorted_cells(int layer) const {
  std::vector<std::pair<std::int64_t, const CellState*>> by_index;
  by_index.reserve(cell_count(layer));
  for_each_cell(layer, [&](CellIndex cell, const CellState& state) {
    by_index.emplace_back(grid_.linear(cell), &state);
  });
  std::sort(by_index.begin(), by_index.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<std::pair<CellIndex, const CellState*>> out;
  out.reserve(by_index.size());
  for (const auto& [index, state] : by_index) out.emplace_back(grid_.from_linear(index), state);
  return out;
}

bool operator==(const Memory& a, const Memory& b) {
  // far_ holds no empty table (erase drops it), so that equal memories have the same pages.
  return a.grid_ == b.grid_ && a.keying_ == b.keying_ && a.tables_ == b.tables_ && a.far_ == b.far_;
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

std::string find_mismatch(const Grid& m, const Grid& grid) {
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
  if (differences.empty()) return {};
  std::string message = "the memory's grid " + differences[0];
  for (std::size_t i = 1; i < differences.size(); ++i) message += "; it " + differences[i];
  return message;
}

std::string find_mismatch(const Memory& memory, const Grid& grid, std::optional<LayerKeying> keying) {
  if (std::string problem = find_mismatch(memory.grid(), grid); !problem.empty()) return problem;
  if (keying && memory.keying() != *keying) {
    return std::string("the memory's keying (") + keying_name(memory.keying()) + ") is not the scenario's (" +
           keying_name(*keying) + ")";
  }
  return {};
}

}  // namespace groundhog::conditioning
