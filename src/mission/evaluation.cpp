#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

#include <groundhog/mission/calendar_truth.h>
#include <groundhog/mission/evaluation.h>
#include <groundhog/planning/grid_planner.h>

namespace groundhog::mission {

bool hurts(conditioning::EventType type) {
  return type != conditioning::EventType::kApproach;  // bumps, dangers, "something approaches me"
}

namespace {

std::vector<std::int64_t> linear_cells(const conditioning::Grid& grid,
                                       const std::vector<conditioning::CellIndex>& cells) {
  std::vector<std::int64_t> out;
  out.reserve(cells.size());
  for (const conditioning::CellIndex& c : cells) out.push_back(grid.linear(c));
  return out;
}

// The hours of the day in which an errand or a route leg may be under way: from each one's start to its
// time-out.
std::vector<int> working_hours(const MissionConfig& m) {
  std::array<bool, kHoursPerDay> on{};
  const auto span = [&](double from, double to) {
    const int last = static_cast<int>(std::min(to, kSecondsPerDay - 1.0) / kSecondsPerHour);
    for (int h = static_cast<int>(from / kSecondsPerHour); h <= last; ++h)
      on[static_cast<std::size_t>(h)] = true;
  };
  for (const Errand& errand : m.errands) span(errand.start, errand.start + m.errand_timeout);
  if (!m.route.empty())
    span(m.route_start, m.route_start + static_cast<double>(m.route.size()) * m.errand_timeout);
  std::vector<int> hours;
  for (int h = 0; h < kHoursPerDay; ++h)
    if (on[static_cast<std::size_t>(h)]) hours.push_back(h);
  return hours;
}

}  // namespace

// --- PredictionScore ---

void PredictionScore::add(double p, bool harm) {
  assert(p >= 0.0 && p <= 1.0);
  Counts& counts = by_p_[p];
  if (harm) {
    ++counts.harm;
    ++positives_;
  } else {
    ++counts.harmless;
  }
  ++samples_;
  squared_error_ += (p - (harm ? 1.0 : 0.0)) * (p - (harm ? 1.0 : 0.0));
}

void PredictionScore::add(const PredictionScore& other) {
  for (const auto& [p, counts] : other.by_p_) {
    Counts& mine = by_p_[p];
    mine.harm += counts.harm;
    mine.harmless += counts.harmless;
  }
  samples_ += other.samples_;
  positives_ += other.positives_;
  squared_error_ += other.squared_error_;
}

std::optional<double> PredictionScore::brier() const {
  if (samples_ == 0) return std::nullopt;
  return squared_error_ / static_cast<double>(samples_);
}

std::optional<double> PredictionScore::auc() const {
  const std::int64_t negatives = samples_ - positives_;
  if (positives_ == 0 || negatives == 0) return std::nullopt;
  // Each harmful sample wins over the harmless ones predicted lower and ties with those at its own p.
  double wins = 0.0;
  std::int64_t harmless_below = 0;
  for (const auto& [p, counts] : by_p_) {
    wins += static_cast<double>(counts.harm) *
            (static_cast<double>(harmless_below) + 0.5 * static_cast<double>(counts.harmless));
    harmless_below += counts.harmless;
  }
  return wins / (static_cast<double>(positives_) * static_cast<double>(negatives));
}

void PeopleExposure::add(const PeopleExposure& other) {
  if (other.min_gap && (!min_gap || *other.min_gap < *min_gap)) min_gap = other.min_gap;
  within_intimate += other.within_intimate;
  within_personal += other.within_personal;
}

// --- RunEvaluation ---

RunEvaluation::RunEvaluation(const RunConfig& config, const std::vector<bool>& reachable)
    : config_(config),
      calendar_(config.calendar()),
      scored_hours_(working_hours(config.missions)),
      p_(reachable.size(), 0.0),
      harmful_(reachable.size(), 0) {
  assert(static_cast<std::int64_t>(reachable.size()) == config.grid.cell_count());
  for (std::size_t k = 0; k < reachable.size(); ++k)
    if (reachable[k]) reachable_.push_back(static_cast<std::int64_t>(k));
  const conditioning::GroundTruth truth = calendar_truth(config);
  for (const conditioning::HarmRegion& region : truth.regions()) {
    Harm& harm =
        harms_.emplace_back(conditioning::GroundTruth(config.grid, {region}, config.sim.robot.radius));
    harm.ever.assign(reachable.size(), false);
  }
  first_day_ = calendar_.at(config.start()).day;
  last_day_ = first_day_ + config.days - 1;
}

bool RunEvaluation::scored(int hour) const {
  return std::binary_search(scored_hours_.begin(), scored_hours_.end(), hour);
}

DayEvaluation& RunEvaluation::day(const WeekTime& time) {
  const auto found = open_.find(time.day);
  if (found != open_.end()) return found->second;
  DayEvaluation& d = open_[time.day];
  d.day = time.day;
  d.weekday = time.weekday;
  if (time.day < first_day_ || time.day > last_day_) return d;
  for (Harm& harm : harms_) {
    bool present = false;
    for (int h = 0; h < kHoursPerDay; ++h) {
      const std::vector<conditioning::CellIndex> cells =
          harm.truth.cells_in_hour({time.day, time.weekday, h * kSecondsPerHour});
      if (cells.empty()) continue;
      present = true;
      harm.hours[static_cast<std::size_t>(h)] = true;
      for (const conditioning::CellIndex& c : cells)
        harm.ever[static_cast<std::size_t>(config_.grid.linear(c))] = true;
    }
    if (!present) continue;
    harm.present_days.push_back(time.day);
    harm.last_day = time.day;
    // Back again: what was counted since it was last gone does not count.
    harm.detour_by_day.clear();
    harm.first_used_after.reset();
  }
  return d;
}

void RunEvaluation::on_hour(const WeekTime& start, const conditioning::CostMap& map) {
  DayEvaluation& today = day(start);
  for (Harm& harm : harms_) harm.cells_now = linear_cells(config_.grid, harm.truth.cells_in_hour(start));
  if (!scored(start.hour())) return;
  // The hour's harm is its objects' together; the scratch planes are cleared where set, after the scoring.
  const double lambda = config_.conditioning.lambda_present;
  for (const conditioning::CostCell& c : map.cells)
    p_[static_cast<std::size_t>(config_.grid.linear(c.cell))] = std::clamp(c.v / lambda, 0.0, 1.0);
  for (const Harm& harm : harms_)
    for (const std::int64_t k : harm.cells_now) harmful_[static_cast<std::size_t>(k)] = 1;
  for (const std::int64_t k : reachable_) {
    const auto i = static_cast<std::size_t>(k);
    today.prediction.add(p_[i], harmful_[i] != 0);
  }
  for (const conditioning::CostCell& c : map.cells)
    p_[static_cast<std::size_t>(config_.grid.linear(c.cell))] = 0.0;
  for (const Harm& harm : harms_)
    for (const std::int64_t k : harm.cells_now) harmful_[static_cast<std::size_t>(k)] = 0;
}

void RunEvaluation::on_event(const PlacedEvent& e) {
  if (!hurts(e.event.type)) return;
  ++day(e.tick).hurt;
  if (!e.placed.cell) return;
  const std::int64_t cell = config_.grid.linear(*e.placed.cell);
  for (Harm& harm : harms_) {
    if (std::binary_search(harm.cells_now.begin(), harm.cells_now.end(), cell))
      ++harm.hurt_by_day[e.tick.day];
  }
}

void RunEvaluation::on_errand(const ErrandRecord& record) {
  if (record.status != ErrandStatus::kDone) return;
  const WeekTime start = calendar_.at(record.start);
  for (Harm& harm : harms_) {
    if (harm.last_day < 0 || start.day <= harm.last_day ||
        !harm.hours[static_cast<std::size_t>(start.hour())])
      continue;
    harm.detour_by_day[start.day] += std::max(0.0, record.distance - record.shortest);
  }
}

void RunEvaluation::on_motion(const MotionSample& s) {
  const WeekTime now = calendar_.at(s.t);
  DayEvaluation& today = day(now);
  if (!s.people.empty()) {
    double gap = std::numeric_limits<double>::infinity();
    for (const sim::PersonState& person : s.people)
      gap = std::min(gap, (person.p_W - s.robot).norm() - s.robot_radius - person.radius);
    PeopleExposure& e = today.people;
    if (!e.min_gap || gap < *e.min_gap) e.min_gap = gap;
    if (gap < kIntimateDistance) e.within_intimate += s.dt;
    if (gap < kPersonalDistance) e.within_personal += s.dt;
  }
  const std::optional<conditioning::CellIndex> cell = config_.grid.cell_of(s.robot);
  if (!cell) return;
  const auto k = static_cast<std::size_t>(config_.grid.linear(*cell));
  for (Harm& harm : harms_) {
    if (harm.last_day < 0 || now.day <= harm.last_day || harm.first_used_after) continue;
    if (harm.hours[static_cast<std::size_t>(now.hour())] && harm.ever[k]) harm.first_used_after = now.day;
  }
}

void RunEvaluation::on_day_end(const DayStats& stats) {
  const WeekTime midnight{stats.day, stats.weekday, 0.0};
  days_.push_back(day(midnight));  // a day with nothing asked of it is begun here
  open_.erase(stats.day);
}

std::vector<DayEvaluation> RunEvaluation::unfinished() const {
  std::vector<DayEvaluation> out;
  for (const auto& [d, evaluation] : open_)
    if (d <= last_day_) out.push_back(evaluation);
  return out;
}

std::vector<HarmEvaluation> RunEvaluation::harms() const {
  // The last day the run reached.
  std::int64_t last_run_day = days_.empty() ? first_day_ : days_.back().day;
  for (const auto& [d, evaluation] : open_)
    if (d <= last_day_) last_run_day = std::max(last_run_day, d);
  std::vector<HarmEvaluation> out;
  for (const Harm& harm : harms_) {
    HarmEvaluation& e = out.emplace_back();
    e.name = harm.truth.regions().front().name;
    e.days_present = static_cast<int>(harm.present_days.size());
    if (!harm.present_days.empty()) {
      e.first_day = harm.present_days.front();
      e.last_day = harm.present_days.back();
    }
    for (const auto& [day, hurt] : harm.hurt_by_day) {
      e.hurt += hurt;
      ++e.days_hurt;
    }
    if (harm.hurt_by_day.empty()) {
      e.days_until_avoided = 0;
    } else if (const std::int64_t last_hurt = harm.hurt_by_day.rbegin()->first; last_hurt < harm.last_day) {
      // Its days up to and with the last that hurt.
      e.days_until_avoided =
          static_cast<int>(std::upper_bound(harm.present_days.begin(), harm.present_days.end(), last_hurt) -
                           harm.present_days.begin());
    }
    if (harm.last_day >= 0 && harm.last_day < last_run_day) {
      e.gone_day = harm.last_day + 1;
      const std::int64_t until = harm.first_used_after.value_or(last_run_day + 1);
      if (harm.first_used_after) e.days_until_reused = static_cast<int>(*harm.first_used_after - *e.gone_day);
      for (const auto& [day, metres] : harm.detour_by_day)
        if (day < until) e.detour_after_gone += metres;
    }
  }
  return out;
}

std::vector<bool> reachable_cells(const RunConfig& config, const Eigen::Vector2d& from) {
  const planning::GridPlanner planner(config.sim.world, planning_bounds(config), config.sim.robot.radius,
                                      config.planner);
  const planning::Reach reached = planner.reachable_from(from);
  const double res = planner.resolution();
  const conditioning::Grid& grid = config.grid;
  std::vector<bool> out(static_cast<std::size_t>(grid.cell_count()), false);
  const auto cell_at = [&](int i, int j) {
    return grid.cell_of(planner.origin() + res * Eigen::Vector2d(i + 0.5, j + 0.5));
  };
  for (int j = 0; j < planner.height(); ++j) {
    for (const planning::Reach::Run& run : reached.row(j)) {
      for (int i = run.first; i <= run.last;) {
        const std::optional<conditioning::CellIndex> cell = cell_at(i, j);
        if (!cell) {
          ++i;
          continue;
        }
        out[static_cast<std::size_t>(grid.linear(*cell))] = true;
        // On to the first centre of the run in another cell: from a centre before where this cell's column
        // ends, a centre at a time, so that cell_of tells each cell as it would from every centre.
        const double edge = grid.origin().x() + grid.cell_size() * (cell->x + 1);
        int next =
            std::max(i + 1, static_cast<int>(std::floor((edge - planner.origin().x()) / res - 0.5)) - 1);
        while (next <= run.last && cell_at(next, j) == cell) ++next;
        i = next;
      }
    }
  }
  return out;
}

}  // namespace groundhog::mission
