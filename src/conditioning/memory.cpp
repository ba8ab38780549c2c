#include <algorithm>
#include <bit>
#include <cassert>
#include <charconv>
#include <string>
#include <vector>

#include <groundhog/conditioning/memory.h>

namespace groundhog::conditioning {

Memory::Memory(Grid grid, LayerKeying keying)
    : grid_(std::move(grid)),
      keying_(keying),
      hours_(keying == LayerKeying::kHourOfDay ? static_cast<std::size_t>(kHoursPerDay) : 0),
      groups_(keying == LayerKeying::kWeekdayHour ? static_cast<std::size_t>(kHoursPerDay * kWeekdayCount)
                                                  : 0) {}

int Memory::layer_of(Weekday weekday, int hour) const {
  assert(hour >= 0 && hour < kHoursPerDay);
  return layer_index(keying_, weekday, hour);
}

int Memory::layer_of(const WeekTime& time) const { return layer_of(time.weekday, time.hour()); }

double Memory::v(int layer, CellIndex cell) const {
  const CellState* state = find(layer, cell);
  return state ? state->v : 0.0;
}

Memory::Groups Memory::groups_of(int layer, std::int64_t linear, const CellState* state) const {
  const std::uint8_t bit = weekday_bit(layer);
  Groups groups;
  for (; groups.count < kWeekdayCount; ++groups.count) {
    const WeekdayGroup* group = groups_.find(group_table(layer, groups.count), linear);
    if (group == nullptr) break;
    if ((group->weekdays & bit) != 0) groups.mine = groups.count;
    if (state != nullptr && static_cast<const CellState&>(*group) == *state) groups.same = groups.count;
  }
  return groups;
}

void Memory::store(int layer, CellIndex cell, CellState state) {
  assert(grid_.contains(cell));
  const std::int64_t linear = grid_.linear(cell);
  if (keying_ == LayerKeying::kHourOfDay) {
    hours_.touch(layer, linear) = state;
    return;
  }
  const std::uint8_t bit = weekday_bit(layer);
  const auto [mine, same, groups] = groups_of(layer, linear, &state);
  if (same >= 0) {
    if (same == mine) return;
    groups_.touch(group_table(layer, same), linear).weekdays |= bit;
    if (mine >= 0) leave(layer, linear, mine, groups);
    return;
  }
  if (mine >= 0) {
    WeekdayGroup& group = groups_.touch(group_table(layer, mine), linear);
    if (group.weekdays == bit) {
      static_cast<CellState&>(group) = state;
      return;
    }
    group.weekdays = static_cast<std::uint8_t>(group.weekdays & ~bit);
  }
  // Another weekday's group holds more than one weekday, so there is room for a new one.
  assert(groups < kWeekdayCount);
  WeekdayGroup& fresh = groups_.touch(group_table(layer, groups), linear);
  static_cast<CellState&>(fresh) = state;
  fresh.weekdays = bit;
}

void Memory::leave(int layer, std::int64_t linear, int group, int groups) {
  WeekdayGroup& left = groups_.touch(group_table(layer, group), linear);
  left.weekdays = static_cast<std::uint8_t>(left.weekdays & ~weekday_bit(layer));
  if (left.weekdays != 0) return;
  const int last = groups - 1;
  if (group != last) left = *groups_.find(group_table(layer, last), linear);
  groups_.erase(group_table(layer, last), linear);
}

void Memory::erase(int layer, CellIndex cell) {
  const std::int64_t linear = grid_.linear(cell);
  if (keying_ == LayerKeying::kHourOfDay) {
    hours_.erase(layer, linear);
    return;
  }
  const Groups groups = groups_of(layer, linear, nullptr);
  if (groups.mine >= 0) leave(layer, linear, groups.mine, groups.count);
}

std::size_t Memory::cell_count(int layer) const {
  if (keying_ == LayerKeying::kHourOfDay) return hours_.size(layer);
  std::size_t count = 0;
  for_each_cell(layer, [&](CellIndex, const CellState&) { ++count; });
  return count;
}

std::size_t Memory::cell_count() const {
  if (keying_ == LayerKeying::kHourOfDay) return hours_.size();
  std::size_t count = 0;
  groups_.for_each_value(
      [&](const WeekdayGroup& group) { count += static_cast<std::size_t>(std::popcount(group.weekdays)); });
  return count;
}

std::size_t Memory::allocated_bytes() const { return hours_.allocated_bytes() + groups_.allocated_bytes(); }

std::vector<std::pair<CellIndex, const CellState*>> Memory::sorted_cells(int layer) const {
  std::vector<std::pair<std::int64_t, const CellState*>> by_index;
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
  if (a.grid_ != b.grid_ || a.keying_ != b.keying_) return false;
  if (a.keying_ == LayerKeying::kHourOfDay) return a.hours_ == b.hours_;
  // The groups of a cell may stand in another order: compare what each layer reads.
  for (int layer = 0; layer < a.layer_count(); ++layer) {
    if (a.cell_count(layer) != b.cell_count(layer)) return false;
    bool same = true;
    a.for_each_cell(layer, [&](CellIndex cell, const CellState& state) {
      const CellState* there = b.find(layer, cell);
      same = same && there != nullptr && *there == state;
    });
    if (!same) return false;
  }
  return true;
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
