#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include <groundhog/conditioning/decay_model.h>
#include <groundhog/conditioning/frequency_model.h>

namespace groundhog::conditioning {
namespace {

// exp(-i 2 pi t / T), its phase taken from t mod T so that late times lose no precision.
std::complex<double> rotation(double t, double period) {
  const double phase = 2.0 * std::numbers::pi * std::fmod(t, period) / period;
  return {std::cos(phase), -std::sin(phase)};
}

}  // namespace

FrequencyModel::FrequencyModel(const ConditioningConfig& config, const FrequencyConfig& frequency,
                               const Grid& grid)
    : LearningModel(grid), config_(config), frequency_(frequency) {
  assert(!find_problem(config_));
  assert(frequency_.prior_events >= 0.0 && frequency_.prior_passes >= 0.0);
  assert(frequency_.prior_events + frequency_.prior_passes > 0.0);
}

int FrequencyModel::layer_of(const WeekTime& when) const {
  return layer_index(config_.keying, when.weekday, when.hour());
}

double FrequencyModel::cost(const Counts& counts) const {
  const double e = static_cast<double>(counts.events) + frequency_.prior_events;
  const double all =
      static_cast<double>(counts.events + counts.passes) + frequency_.prior_events + frequency_.prior_passes;
  return config_.lambda_present * e / all;
}

double FrequencyModel::v(int layer, CellIndex cell) const {
  if (!grid().contains(cell)) return 0.0;
  const auto it = counts_.find({layer, grid().linear(cell)});
  return it == counts_.end() ? 0.0 : cost(it->second);
}

void FrequencyModel::restore(int layer, CellIndex cell, Counts counts) {
  assert(layer >= 0 && layer < layer_count() && grid().contains(cell));
  assert(counts.events >= 1 && counts.passes >= 0);
  counts_[{layer, grid().linear(cell)}] = counts;
}

Update FrequencyModel::change(UpdateKind kind, const WeekTime& time, int layer, CellIndex cell) const {
  Update u;
  u.kind = kind;
  u.time = time;
  u.hour = layer % kHoursPerDay;
  if (config_.keying == LayerKeying::kWeekdayHour) u.weekday = static_cast<Weekday>(layer / kHoursPerDay);
  u.cell = cell;
  return u;
}

void FrequencyModel::on_event(const ModelEvent& event) {
  const double t = event.time.absolute_seconds();
  const int layer = layer_of(event.time);
  const Key key{layer, grid().linear(event.cell)};
  if (t != last_trial_s_) {
    last_trial_s_ = t;
    last_trial_cells_.clear();
  }
  // One trial a tick: the second event of the tick in a cell changes nothing.
  if (std::find(last_trial_cells_.begin(), last_trial_cells_.end(), key) != last_trial_cells_.end()) return;
  last_trial_cells_.push_back(key);
  Update u = change(UpdateKind::kIncrease, event.time, layer, event.cell);
  u.event = event.type;
  Counts& counts = counts_[key];
  u.v_before = counts.events == 0 ? 0.0 : cost(counts);
  ++counts.events;
  u.v_after = cost(counts);
  u.robot = event.robot;
  u.event_position = event.position;
  u.sensed = event.sensed;
  report(u);
}

void FrequencyModel::on_pass(const ModelPass& pass) {
  const int layer = layer_of(pass.time);
  const auto it = counts_.find({layer, grid().linear(pass.cell)});
  if (it == counts_.end()) return;
  Update u = change(UpdateKind::kDecrease, pass.time, layer, pass.cell);
  u.v_before = cost(it->second);
  ++it->second.passes;
  u.v_after = cost(it->second);
  u.robot = pass.robot;
  report(u);
}

CostMap FrequencyModel::cost_map(const WeekTime& when) const {
  const int layer = layer_of(when);
  CostMap map;
  map.grid = grid();
  map.hour = when.hour();
  if (config_.keying == LayerKeying::kWeekdayHour) map.weekday = when.weekday;
  for (auto it = counts_.lower_bound({layer, 0}); it != counts_.end() && it->first.first == layer; ++it) {
    const double v = cost(it->second);
    if (v > 0.0) map.cells.push_back({grid().from_linear(it->first.second), v});
  }
  map.what = "share of trials with an event, layer " + std::to_string(layer) + " (" +
             hours_text(map.hour, map.weekday) + ")";
  return map;
}

std::vector<double> fremen_periods(double week_s) {
  std::vector<double> periods;
  for (const double base : {kSecondsPerDay, week_s}) {
    for (const double harmonic : {1.0, 2.0, 3.0}) {
      const double period = base / harmonic;
      if (std::find(periods.begin(), periods.end(), period) == periods.end()) periods.push_back(period);
    }
  }
  assert(periods.size() <= FremenModel::kMaxPeriods);
  return periods;
}

FremenModel::FremenModel(const ConditioningConfig& config, const FremenConfig& fremen, const Grid& grid)
    : LearningModel(grid), config_(config), fremen_(fremen), periods_(fremen_periods(fremen.week_s)) {
  assert(!find_problem(config_));
  assert(fremen_.order >= 0 && fremen_.order <= 3);
}

std::vector<std::complex<double>> FremenModel::spectrum(const Cell& cell) const {
  assert(cell.observations > 0);
  const double n = static_cast<double>(cell.observations);
  const double p0 = static_cast<double>(cell.events) / n;
  std::vector<std::complex<double>> gamma(periods_.size());
  for (std::size_t i = 0; i < periods_.size(); ++i) gamma[i] = (cell.a[i] - p0 * cell.b[i]) / n;
  return gamma;
}

double FremenModel::probability(const Cell& cell, double t) const {
  double p = static_cast<double>(cell.events) / static_cast<double>(cell.observations);
  const std::vector<std::complex<double>> gamma = spectrum(cell);
  std::vector<std::size_t> order(gamma.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  // The strongest first; of equal amplitudes the earlier period, so that the choice is repeatable.
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t x, std::size_t y) { return std::abs(gamma[x]) > std::abs(gamma[y]); });
  const std::size_t kept = std::min(order.size(), static_cast<std::size_t>(fremen_.order));
  for (std::size_t k = 0; k < kept; ++k) {
    const std::size_t i = order[k];
    // 2 Re(g exp(+i w t)) = 2 |g| cos(w t + arg g): the component's share of s at t.
    p += 2.0 * (gamma[i] * std::conj(rotation(t, periods_[i]))).real();
  }
  return std::clamp(p, 0.0, 1.0);
}

double FremenModel::v(CellIndex cell, const WeekTime& when) const {
  if (!grid().contains(cell)) return 0.0;
  const auto it = cells_.find(grid().linear(cell));
  return it == cells_.end() ? 0.0 : config_.lambda_present * probability(it->second, when.absolute_seconds());
}

void FremenModel::restore(CellIndex cell, const Cell& state) {
  assert(grid().contains(cell));
  assert(state.events >= 1 && state.events <= state.observations);
  cells_[grid().linear(cell)] = state;
}

void FremenModel::observe(Cell& cell, double t, bool event) const {
  ++cell.observations;
  if (event) ++cell.events;
  for (std::size_t i = 0; i < periods_.size(); ++i) {
    const std::complex<double> r = rotation(t, periods_[i]);
    if (event) cell.a[i] += r;
    cell.b[i] += r;
  }
}

void FremenModel::on_event(const ModelEvent& event) {
  const double t = event.time.absolute_seconds();
  Cell& cell = cells_[grid().linear(event.cell)];
  Update u;
  u.kind = UpdateKind::kIncrease;
  u.time = event.time;
  u.cell = event.cell;
  u.event = event.type;
  u.v_before = cell.observations == 0 ? 0.0 : config_.lambda_present * probability(cell, t);
  observe(cell, t, true);
  u.v_after = config_.lambda_present * probability(cell, t);
  u.robot = event.robot;
  u.event_position = event.position;
  u.sensed = event.sensed;
  report(u);
}

void FremenModel::on_pass(const ModelPass& pass) {
  const auto it = cells_.find(grid().linear(pass.cell));
  if (it == cells_.end()) return;
  const double t = pass.time.absolute_seconds();
  Update u;
  u.kind = UpdateKind::kDecrease;
  u.time = pass.time;
  u.cell = pass.cell;
  u.v_before = config_.lambda_present * probability(it->second, t);
  observe(it->second, t, false);
  u.v_after = config_.lambda_present * probability(it->second, t);
  u.robot = pass.robot;
  report(u);
}

CostMap FremenModel::cost_map(const WeekTime& when) const {
  CostMap map;
  map.grid = grid();
  map.hour = when.hour();
  map.weekday = when.weekday;  // the week's components tell weekdays apart
  const double t = when.absolute_seconds();
  for (const auto& [linear, cell] : cells_) {
    const double v = config_.lambda_present * probability(cell, t);
    if (v > 0.0) map.cells.push_back({grid().from_linear(linear), v});
  }
  char moment[48];
  std::snprintf(moment, sizeof moment, "%s %02d:%02d", std::string(weekday_name(when.weekday)).c_str(),
                when.hour(), static_cast<int>(when.second_of_day / 60.0) % 60);
  map.what =
      "FreMEn p of an event at " + std::string(moment) + " (order " + std::to_string(fremen_.order) + ")";
  return map;
}

}  // namespace groundhog::conditioning
