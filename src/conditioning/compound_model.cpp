#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdio>
#include <string>

#include <groundhog/conditioning/compound_model.h>

namespace groundhog::conditioning {
namespace {}  // namespace

CompoundModel::CompoundModel(const CompoundConfig& compound, const ConditioningConfig& config,
                             const Grid& grid)
    : LearningModel(grid), compound_(compound), config_(config) {
  assert(!find_problem(config_));
}

int CompoundModel::table_of(const Cue& cue) {
  assert(cue.hour >= 0 && cue.hour < kHoursPerDay);
  switch (cue.kind) {
    case CueKind::kPlace:
      return 0;
    case CueKind::kHour:
      return 1 + cue.hour;
    case CueKind::kWeekdayHour:
      return 1 + kHoursPerDay + static_cast<int>(cue.weekday) * kHoursPerDay + cue.hour;
  }
  return 0;
}

Cue CompoundModel::cue_of_table(int table) {
  if (table == 0) return {};
  if (table <= kHoursPerDay) return {CueKind::kHour, table - 1};
  const int rest = table - 1 - kHoursPerDay;
  return {CueKind::kWeekdayHour, rest % kHoursPerDay, static_cast<Weekday>(rest / kHoursPerDay)};
}

double CompoundModel::salience(CueKind kind) const {
  switch (kind) {
    case CueKind::kPlace:
      return compound_.alpha_place;
    case CueKind::kHour:
      return compound_.alpha_hour;
    case CueKind::kWeekdayHour:
      return compound_.alpha_weekday_hour;
  }
  return 0.0;
}

CompoundModel::Present CompoundModel::present(const WeekTime& time) const {
  Present cues;
  const int hour = time.hour();
  if (presents(CueKind::kPlace)) cues.items[cues.size++] = {CueKind::kPlace, 0};
  if (presents(CueKind::kHour)) cues.items[cues.size++] = {CueKind::kHour, hour};
  if (presents(CueKind::kWeekdayHour)) cues.items[cues.size++] = {CueKind::kWeekdayHour, hour, time.weekday};
  return cues;
}

double CompoundModel::sum(const Present& cues, std::int64_t linear) const {
  double total = 0.0;
  for (const Cue& cue : cues) {
    const Table& table = tables_[static_cast<std::size_t>(table_of(cue))];
    if (const auto it = table.find(linear); it != table.end()) total += it->second;
  }
  return total;
}

Update CompoundModel::change(UpdateKind kind, const WeekTime& time, const Cue& cue, CellIndex cell) const {
  Update u;
  u.kind = kind;
  u.time = time;
  if (cue.kind != CueKind::kPlace) u.hour = cue.hour;
  if (cue.kind == CueKind::kWeekdayHour) u.weekday = cue.weekday;
  u.cell = cell;
  return u;
}

void CompoundModel::on_event(const ModelEvent& event) {
  const Present cues = present(event.time);
  const std::int64_t linear = grid().linear(event.cell);
  // Every present cue learns from the same error, that of the compound's prediction before the trial.
  const double error = config_.lambda_present - sum(cues, linear);
  const double beta = config_.beta_of(event.type);
  for (const Cue& cue : cues) {
    const double delta = salience(cue.kind) * beta * error;
    if (delta == 0.0) continue;
    double& v = tables_[static_cast<std::size_t>(table_of(cue))][linear];
    // Saliences whose sum times beta exceeds 1 overshoot lambda_present; the next event brings the sum back.
    Update u =
        change(delta > 0.0 ? UpdateKind::kIncrease : UpdateKind::kDecrease, event.time, cue, event.cell);
    u.event = event.type;
    u.v_before = v;
    v += delta;
    u.v_after = v;
    u.robot = event.robot;
    u.event_position = event.position;
    u.sensed = event.sensed;
    report(u);
  }
}

void CompoundModel::on_pass(const ModelPass& pass) {
  const Present cues = present(pass.time);
  const std::int64_t linear = grid().linear(pass.cell);
  // As the thesis's rule, a pass changes only what is remembered of the cell.
  const bool remembered = std::any_of(cues.begin(), cues.end(), [&](const Cue& cue) {
    return tables_[static_cast<std::size_t>(table_of(cue))].contains(linear);
  });
  if (!remembered) return;
  const double error = config_.lambda_absent - sum(cues, linear);
  if (error == 0.0) return;
  for (const Cue& cue : cues) {
    Table& table = tables_[static_cast<std::size_t>(table_of(cue))];
    const double delta = salience(cue.kind) * compound_.beta_absent * error;
    auto it = table.find(linear);
    const double before = it == table.end() ? 0.0 : it->second;
    const double after = before + delta;
    const bool forgotten = std::abs(after) < compound_.forget_below;
    // A cue that would be born forgotten is not stored at all.
    if (it == table.end() && (delta == 0.0 || forgotten)) continue;
    if (it == table.end()) it = table.emplace(linear, 0.0).first;
    if (delta != 0.0) {
      Update u =
          change(delta > 0.0 ? UpdateKind::kIncrease : UpdateKind::kDecrease, pass.time, cue, pass.cell);
      u.v_before = before;
      u.v_after = after;
      u.robot = pass.robot;
      report(u);
      it->second = after;
    }
    if (forgotten) {
      Update u = change(UpdateKind::kErase, pass.time, cue, pass.cell);
      u.v_before = after;
      u.v_after = 0.0;
      u.robot = pass.robot;
      report(u);
      table.erase(it);
    }
  }
}

CostMap CompoundModel::cost_map(const WeekTime& when) const {
  const Present cues = present(when);
  std::vector<std::int64_t> cells;
  for (const Cue& cue : cues) {
    for (const auto& [linear, v] : tables_[static_cast<std::size_t>(table_of(cue))]) cells.push_back(linear);
  }
  std::sort(cells.begin(), cells.end());
  cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
  CostMap map;
  map.grid = grid();
  map.hour = when.hour();
  if (presents(CueKind::kWeekdayHour)) map.weekday = when.weekday;
  for (std::int64_t linear : cells) {
    const double v = std::clamp(sum(cues, linear), config_.lambda_absent, config_.lambda_present);
    if (v > 0.0) map.cells.push_back({grid().from_linear(linear), v});
  }
  // "V of the place + 08:00-09:00 cues (every weekday)", naming the cues the map sums.
  const std::string hours = hours_text(map.hour);
  std::string parts;
  const auto add = [&](const std::string& part) { parts += (parts.empty() ? "" : " + ") + part; };
  if (presents(CueKind::kPlace)) add("the place");
  if (presents(CueKind::kHour)) add(hours);
  if (presents(CueKind::kWeekdayHour)) add(std::string(weekday_name(when.weekday)) + " " + hours);
  map.what = "V of " + parts + " cues";
  if (!map.weekday) map.what += presents(CueKind::kHour) ? " (every weekday)" : " (every hour)";
  return map;
}

std::int64_t CompoundModel::map_key(const WeekTime& when) const {
  if (presents(CueKind::kWeekdayHour))
    return static_cast<std::int64_t>(when.weekday) * kHoursPerDay + when.hour();
  if (presents(CueKind::kHour)) return when.hour();
  return 0;  // the place alone: one map at every hour
}

std::size_t CompoundModel::stored_count() const {
  std::size_t count = 0;
  for (const Table& table : tables_) count += table.size();
  return count;
}

std::optional<double> CompoundModel::find(const Cue& cue, CellIndex cell) const {
  if (!grid().contains(cell)) return std::nullopt;
  const Table& table = tables_[static_cast<std::size_t>(table_of(cue))];
  const auto it = table.find(grid().linear(cell));
  if (it == table.end()) return std::nullopt;
  return it->second;
}

void CompoundModel::set(const Cue& cue, CellIndex cell, double v) {
  assert(grid().contains(cell));
  tables_[static_cast<std::size_t>(table_of(cue))][grid().linear(cell)] = v;
}

std::vector<StoredCue> CompoundModel::sorted_cues() const {
  std::vector<StoredCue> out;
  out.reserve(stored_count());
  std::vector<std::pair<std::int64_t, double>> cells;
  for (int t = 0; t < kTableCount; ++t) {
    cells.assign(tables_[static_cast<std::size_t>(t)].begin(), tables_[static_cast<std::size_t>(t)].end());
    std::sort(cells.begin(), cells.end());
    const Cue cue = cue_of_table(t);
    for (const auto& [linear, v] : cells) out.push_back({cue, grid().from_linear(linear), v});
  }
  return out;
}

}  // namespace groundhog::conditioning
