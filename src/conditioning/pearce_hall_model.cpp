#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdio>
#include <string>

#include <groundhog/conditioning/pearce_hall_model.h>

namespace groundhog::conditioning {

PearceHallModel::PearceHallModel(const PearceHallConfig& pearce_hall, const ConditioningConfig& config,
                                 const Grid& grid)
    : LearningModel(grid),
      pearce_hall_(pearce_hall),
      config_(config),
      layers_(static_cast<std::size_t>(conditioning::layer_count(config.keying))) {
  assert(!find_problem(config_));
}

int PearceHallModel::layer_of(Weekday weekday, int hour) const {
  assert(hour >= 0 && hour < kHoursPerDay);
  return layer_index(config_.keying, weekday, hour);
}

double PearceHallModel::trial(AssociativeCue& cue, double lambda) const {
  const double before = cue.v;
  cue.v += pearce_hall_.salience * cue.alpha * (lambda - before);
  // The surprise of this trial, 0..1, weighs gamma in the associability of the next.
  const double surprise = std::abs(lambda - before) / config_.lambda_present;
  cue.alpha = pearce_hall_.gamma * surprise + (1.0 - pearce_hall_.gamma) * cue.alpha;
  return before;
}

Update PearceHallModel::change(UpdateKind kind, const WeekTime& time, int layer, CellIndex cell) const {
  Update u;
  u.kind = kind;
  u.time = time;
  u.hour = hour_of_layer(layer);
  if (config_.keying == LayerKeying::kWeekdayHour) u.weekday = weekday_of_layer(layer);
  u.cell = cell;
  return u;
}

void PearceHallModel::on_event(const ModelEvent& event) {
  const int layer = layer_of(event.time);
  Layer& cues = layers_[static_cast<std::size_t>(layer)];
  const auto [it, fresh] = cues.try_emplace(grid().linear(event.cell), AssociativeCue{0.0, 0.0});
  if (fresh) it->second.alpha = pearce_hall_.initial_alpha;
  Update u = change(UpdateKind::kIncrease, event.time, layer, event.cell);
  u.event = event.type;
  u.v_before = trial(it->second, config_.lambda_present);
  u.v_after = it->second.v;
  u.robot = event.robot;
  u.event_position = event.position;
  u.sensed = event.sensed;
  report(u);
}

void PearceHallModel::on_pass(const ModelPass& pass) {
  const int layer = layer_of(pass.time);
  Layer& cues = layers_[static_cast<std::size_t>(layer)];
  const auto it = cues.find(grid().linear(pass.cell));
  if (it == cues.end()) return;
  Update u = change(UpdateKind::kDecrease, pass.time, layer, pass.cell);
  u.v_before = trial(it->second, config_.lambda_absent);
  u.v_after = it->second.v;
  u.robot = pass.robot;
  report(u);
  if (it->second.v < config_.erase_below) {
    Update erase = change(UpdateKind::kErase, pass.time, layer, pass.cell);
    erase.v_before = it->second.v;
    erase.v_after = config_.lambda_absent;
    erase.robot = pass.robot;
    report(erase);
    cues.erase(it);
  }
}

CostMap PearceHallModel::cost_map(const WeekTime& when) const {
  const int layer = layer_of(when);
  CostMap map;
  map.grid = grid();
  map.hour = hour_of_layer(layer);
  if (config_.keying == LayerKeying::kWeekdayHour) map.weekday = weekday_of_layer(layer);
  for (const auto& [cell, cue] : sorted_cues(layer)) {
    if (cue.v > 0.0) map.cells.push_back({cell, cue.v});
  }
  map.what = "V of layer " + std::to_string(layer) + " (" + hours_text(map.hour, map.weekday) + ")";
  return map;
}

std::size_t PearceHallModel::stored_count() const {
  std::size_t count = 0;
  for (const Layer& layer : layers_) count += layer.size();
  return count;
}

const AssociativeCue* PearceHallModel::find(int layer, CellIndex cell) const {
  assert(layer >= 0 && layer < layer_count());
  if (!grid().contains(cell)) return nullptr;
  const Layer& cues = layers_[static_cast<std::size_t>(layer)];
  const auto it = cues.find(grid().linear(cell));
  return it == cues.end() ? nullptr : &it->second;
}

void PearceHallModel::set(int layer, CellIndex cell, const AssociativeCue& cue) {
  assert(layer >= 0 && layer < layer_count() && grid().contains(cell));
  layers_[static_cast<std::size_t>(layer)][grid().linear(cell)] = cue;
}

std::vector<std::pair<CellIndex, AssociativeCue>> PearceHallModel::sorted_cues(int layer) const {
  const Layer& cues = layers_[static_cast<std::size_t>(layer)];
  std::vector<std::pair<std::int64_t, AssociativeCue>> by_index(cues.begin(), cues.end());
  std::sort(by_index.begin(), by_index.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<std::pair<CellIndex, AssociativeCue>> out;
  out.reserve(by_index.size());
  for (const auto& [linear, cue] : by_index) out.emplace_back(grid().from_linear(linear), cue);
  return out;
}

}  // namespace groundhog::conditioning
