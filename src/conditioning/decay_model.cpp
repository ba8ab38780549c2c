#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>

#include <groundhog/conditioning/decay_model.h>

namespace groundhog::conditioning {
namespace {

// "Mon 08:00", the moment a map answers for.
std::string moment_text(const WeekTime& when) {
  char text[32];
  const int minute = static_cast<int>(when.second_of_day / 60.0) % 60;
  std::snprintf(text, sizeof text, "%s %02d:%02d", std::string(weekday_name(when.weekday)).c_str(),
                when.hour(), minute);
  return text;
}

CostMap empty_map(const Grid& grid, const WeekTime& when, std::string what) {
  CostMap map;
  map.grid = grid;
  map.hour = when.hour();
  map.what = std::move(what);
  return map;
}

}  // namespace

DecayModel::DecayModel(const ConditioningConfig& config, const DecayConfig& decay, const Grid& grid)
    : LearningModel(grid), config_(config), decay_(decay) {
  assert(!find_problem(config_));
  assert(decay_.time_s > 0.0);
}

double DecayModel::value_at(const Trace& trace, double t) const {
  const double dt = std::max(0.0, t - trace.t0);
  const double floor = config_.lambda_absent;
  if (decay_.shape == DecayShape::kExponential)
    return floor + (trace.v0 - floor) * std::exp(-dt / decay_.time_s);
  return std::max(floor, trace.v0 - (config_.lambda_present - floor) * dt / decay_.time_s);
}

double DecayModel::live_value(const Trace& trace, double t) const {
  const double v = value_at(trace, t);
  return v < config_.erase_below || v <= config_.lambda_absent ? config_.lambda_absent : v;
}

double DecayModel::v(CellIndex cell, const WeekTime& when) const {
  if (!grid().contains(cell)) return config_.lambda_absent;
  const auto it = traces_.find(grid().linear(cell));
  return it == traces_.end() ? config_.lambda_absent : live_value(it->second, when.absolute_seconds());
}

void DecayModel::restore(CellIndex cell, Trace trace) {
  assert(grid().contains(cell));
  assert(trace.v0 >= config_.lambda_absent && trace.v0 <= config_.lambda_present);
  traces_[grid().linear(cell)] = trace;
}

void DecayModel::forget(std::map<std::int64_t, Trace>::iterator it, const WeekTime& when, double v) {
  Update u;
  u.kind = UpdateKind::kErase;
  u.time = when;
  u.cell = grid().from_linear(it->first);
  u.v_before = v;
  u.v_after = config_.lambda_absent;
  u.robot = last_robot_;
  traces_.erase(it);
  report(u);
}

void DecayModel::on_time(const WeekTime& now) {
  const std::int64_t hour = now.absolute_hour();
  if (hour == swept_hour_) return;
  swept_hour_ = hour;
  const double t = now.absolute_seconds();
  for (auto it = traces_.begin(); it != traces_.end();) {
    const auto here = it++;
    if (live_value(here->second, t) == config_.lambda_absent) forget(here, now, value_at(here->second, t));
  }
}

void DecayModel::on_event(const ModelEvent& event) {
  last_robot_ = event.robot;
  const double t = event.time.absolute_seconds();
  const std::int64_t linear = grid().linear(event.cell);
  auto it = traces_.find(linear);
  // A cell that has fallen below erase_below is forgotten before it is raised again, so that every
  // forgotten cell has its erase row.
  if (it != traces_.end() && live_value(it->second, t) == config_.lambda_absent) {
    forget(it, event.time, value_at(it->second, t));
    it = traces_.end();
  }
  Update u;
  u.kind = UpdateKind::kIncrease;
  u.time = event.time;
  u.cell = event.cell;
  u.event = event.type;
  u.v_before = it == traces_.end() ? config_.lambda_absent : value_at(it->second, t);
  u.v_after =
      u.v_before + config_.alpha * config_.beta_of(event.type) * (config_.lambda_present - u.v_before);
  u.robot = event.robot;
  u.event_position = event.position;
  u.sensed = event.sensed;
  traces_[linear] = {u.v_after, t};
  report(u);
}

void DecayModel::on_pass(const ModelPass& pass) { last_robot_ = pass.robot; }

CostMap DecayModel::cost_map(const WeekTime& when) const {
  CostMap map = empty_map(grid(), when, "V at " + moment_text(when) + " (decaying, every hour)");
  const double t = when.absolute_seconds();
  for (const auto& [linear, trace] : traces_) {
    const double v = live_value(trace, t);
    if (v > config_.lambda_absent) map.cells.push_back({grid().from_linear(linear), v});
  }
  return map;
}

PermanentModel::PermanentModel(const ConditioningConfig& config, const Grid& grid)
    : LearningModel(grid), config_(config) {
  assert(!find_problem(config_));
}

bool PermanentModel::restore(CellIndex cell) {
  assert(grid().contains(cell));
  return marked_.insert(grid().linear(cell)).second;
}

void PermanentModel::on_event(const ModelEvent& event) {
  if (!marked_.insert(grid().linear(event.cell)).second) return;
  Update u;
  u.kind = UpdateKind::kIncrease;
  u.time = event.time;
  u.cell = event.cell;
  u.event = event.type;
  u.v_before = config_.lambda_absent;
  u.v_after = config_.lambda_present;
  u.robot = event.robot;
  u.event_position = event.position;
  u.sensed = event.sensed;
  report(u);
}

CostMap PermanentModel::cost_map(const WeekTime& when) const {
  CostMap map = empty_map(grid(), when, "cells marked for good (every hour)");
  if (config_.lambda_present <= 0.0) return map;
  for (const std::int64_t linear : marked_)
    map.cells.push_back({grid().from_linear(linear), config_.lambda_present});
  return map;
}

}  // namespace groundhog::conditioning
