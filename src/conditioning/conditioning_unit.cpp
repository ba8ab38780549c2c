#include <algorithm>
#include <cassert>

#include <groundhog/conditioning/conditioning_unit.h>
#include <groundhog/conditioning/rescorla_wagner.h>

namespace groundhog::conditioning {

ConditioningUnit::ConditioningUnit(const ConditioningConfig& config, Memory memory)
    : config_(config), memory_(std::move(memory)) {
  assert(!find_problem(config_));
  assert(memory_.keying() == config_.keying);
}

TickReport ConditioningUnit::tick(const TickInput& input) {
  TickReport report;
  const int layer = memory_.layer_of(input.now);
  raised_this_tick_.clear();

  // Algorithm 1: every event of the last second raises V where it happened, at the current hour.
  for (const Event& event : input.events) increase(input, event, layer, report);

  // Algorithm 2: lower V in the robot's cell when it has just entered it or the hour has changed.
  const std::optional<CellIndex> cell = memory_.grid().cell_of(input.robot.p_W);
  const std::int64_t hour = input.now.absolute_hour();
  if (!cell) {
    report.robot_off_grid = true;
  } else if (cell != previous_cell_ || hour != previous_hour_) {
    const bool raised =
        std::find(raised_this_tick_.begin(), raised_this_tick_.end(), *cell) != raised_this_tick_.end();
    if (!raised) decrease(input, *cell, layer, report);
  }
  previous_cell_ = cell;
  previous_hour_ = hour;
  return report;
}

void ConditioningUnit::increase(const TickInput& input, const Event& event, int layer, TickReport& report) {
  const Placement placed = place_event(event, input.robot, config_, memory_.grid());
  const std::optional<CellIndex>& cell = placed.cell;
  if (!cell) {
    ++report.off_grid_events;
    ++off_grid_events_;
    return;
  }
  CellState& state = memory_.touch(layer, *cell);
  const double before = state.v;
  state.v = rescorla_wagner(state.v, config_.alpha, config_.beta_of(event.type), config_.lambda_present);
  if (state.count_of(event.type) < config_.max_entries_per_type) state.add_entry(event.type);
  raised_this_tick_.push_back(*cell);
  ++report.increases;
  notify({UpdateKind::kIncrease, input.now, layer, *cell, event.type, before, state.v, placed.robot,
          placed.position, event.time});
}

void ConditioningUnit::decrease(const TickInput& input, CellIndex cell, int layer, TickReport& report) {
  const CellState* found = memory_.find(layer, cell);
  if (found == nullptr) return;
  CellState& state = memory_.touch(layer, cell);
  // One extinction trial for every stored entry (Fig 5.9: 51 x 0.7 x 0.7 = 24.99).
  for (EventType type : state.entries()) {
    const double before = state.v;
    state.v = rescorla_wagner(state.v, config_.alpha, config_.beta_of(type), config_.lambda_absent);
    ++report.decreases;
    notify({UpdateKind::kDecrease, input.now, layer, cell, type, before, state.v, input.robot, std::nullopt,
            std::nullopt});
  }
  if (state.v < config_.erase_below) {
    notify({UpdateKind::kErase, input.now, layer, cell, std::nullopt, state.v, config_.lambda_absent,
            input.robot, std::nullopt, std::nullopt});
    memory_.erase(layer, cell);
    ++report.erased_cells;
  }
}

void ConditioningUnit::notify(const Update& update) const {
  if (listener_ != nullptr) listener_->on_update(update);
}

}  // namespace groundhog::conditioning
