#include <cassert>
#include <cstdio>

#include <groundhog/conditioning/rescorla_wagner.h>
#include <groundhog/conditioning/rescorla_wagner_model.h>

namespace groundhog::conditioning {

RescorlaWagnerModel::RescorlaWagnerModel(const ConditioningConfig& config, Memory memory, double refractory_s)
    : LearningModel(memory.grid()), config_(config), memory_(std::move(memory)), refractory_s_(refractory_s) {
  assert(!find_problem(config_));
  assert(memory_.keying() == config_.keying);
  assert(refractory_s_ >= 0.0);
}

Update RescorlaWagnerModel::change(UpdateKind kind, const WeekTime& time, int layer, CellIndex cell) const {
  Update u;
  u.kind = kind;
  u.time = time;
  u.hour = memory_.hour_of_layer(layer);
  if (memory_.keying() == LayerKeying::kWeekdayHour) u.weekday = memory_.weekday_of_layer(layer);
  u.cell = cell;
  return u;
}

bool RescorlaWagnerModel::refractory(const ModelEvent& event) {
  if (refractory_s_ <= 0.0) return false;
  const std::int64_t key = grid().linear(event.cell) * kEventTypeCount + index_of(event.type);
  const double now = event.time.absolute_seconds();
  const auto [it, fresh] = last_counted_.try_emplace(key, now);
  if (fresh) return false;
  if (now - it->second < refractory_s_) return true;
  it->second = now;
  return false;
}

void RescorlaWagnerModel::on_event(const ModelEvent& event) {
  if (refractory(event)) return;
  const int layer = memory_.layer_of(event.time);
  Update u = change(UpdateKind::kIncrease, event.time, layer, event.cell);
  u.event = event.type;
  memory_.update(layer, event.cell, [&](CellState& state) {
    u.v_before = state.v;
    state.v = rescorla_wagner(state.v, config_.alpha, config_.beta_of(event.type), config_.lambda_present);
    if (state.count_of(event.type) < config_.max_entries_per_type) state.add_entry(event.type);
    u.v_after = state.v;
  });
  u.robot = event.robot;
  u.event_position = event.position;
  u.sensed = event.sensed;
  report(u);
}

void RescorlaWagnerModel::on_pass(const ModelPass& pass) {
  const int layer = memory_.layer_of(pass.time);
  if (memory_.find(layer, pass.cell) == nullptr) return;
  double v = 0.0;
  memory_.update(layer, pass.cell, [&](CellState& state) {
    // One extinction trial for every stored entry (Fig 5.9: 51 x 0.7 x 0.7 = 24.99).
    for (EventType type : state.entries()) {
      Update u = change(UpdateKind::kDecrease, pass.time, layer, pass.cell);
      u.event = type;
      u.v_before = state.v;
      state.v = rescorla_wagner(state.v, config_.alpha, config_.beta_of(type), config_.lambda_absent);
      u.v_after = state.v;
      u.robot = pass.robot;
      report(u);
    }
    v = state.v;
  });
  if (v < config_.erase_below) {
    Update u = change(UpdateKind::kErase, pass.time, layer, pass.cell);
    u.v_before = v;
    u.v_after = config_.lambda_absent;
    u.robot = pass.robot;
    report(u);
    memory_.erase(layer, pass.cell);
  }
}

CostMap RescorlaWagnerModel::cost_map(const WeekTime& when) const {
  return layer_cost_map(memory_, memory_.layer_of(when));
}

const Memory& memory_of(const LearningModel& model) {
  assert(model.kind() == ModelKind::kRescorlaWagner);
  return static_cast<const RescorlaWagnerModel&>(model).memory();
}

CostMap layer_cost_map(const Memory& memory, int layer) {
  assert(layer >= 0 && layer < memory.layer_count());
  CostMap map;
  map.grid = memory.grid();
  map.hour = memory.hour_of_layer(layer);
  if (memory.keying() == LayerKeying::kWeekdayHour) map.weekday = memory.weekday_of_layer(layer);
  for (const auto& [cell, state] : memory.sorted_cells(layer)) {
    if (state->v > 0.0) map.cells.push_back({cell, state->v});
  }
  map.what = "V of layer " + std::to_string(layer) + " (" + hours_text(map.hour, map.weekday) + ")";
  return map;
}

}  // namespace groundhog::conditioning
