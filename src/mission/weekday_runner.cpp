#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

#include <groundhog/conditioning/conditioning_unit.h>
#include <groundhog/conditioning/rescorla_wagner.h>
#include <groundhog/mission/weekday_runner.h>
#include <groundhog/planning/taut_path.h>

namespace groundhog::mission {
namespace {

using conditioning::EventType;

// Objects this close to the dock [m] (beyond their own size and the robot's radius) could touch the waiting
// robot, so the runner steps physics instead of skipping while they are about.
constexpr double kDockClearance = 0.5;

double distance_to_polyline(const Eigen::Vector2d& p, const std::vector<Eigen::Vector2d>& line) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 1; i < line.size(); ++i) {
    const Eigen::Vector2d ab = line[i] - line[i - 1];
    const double len2 = ab.squaredNorm();
    const double u = len2 > 0.0 ? std::clamp((p - line[i - 1]).dot(ab) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, (line[i - 1] + u * ab - p).norm());
  }
  return best;
}

// The calendar windows of everything that could reach the robot waiting at its dock.
std::vector<sim::CalendarWindow> windows_near(const Pose2& dock, const sim::SimulationConfig& config) {
  std::vector<sim::CalendarWindow> near;
  const double reach = config.robot.radius + kDockClearance;
  for (const sim::CrowdFlowConfig& flow : config.world.crowd_flows) {
    if (distance_to_polyline(dock.p_W, flow.route) <= flow.lateral_spread + flow.radius + reach + 0.3) {
      near.push_back(flow.window);
    }
  }
  for (const sim::CrowdReplayConfig& replay : config.world.crowd_replays) {
    const Eigen::Vector2d margin = Eigen::Vector2d::Constant(replay.radius + reach);
    if ((dock.p_W.array() >= (replay.region_min - margin).array()).all() &&
        (dock.p_W.array() <= (replay.region_max + margin).array()).all()) {
      near.push_back(replay.window);
    }
  }
  for (const sim::BoxConfig& box : config.world.boxes) {
    for (const auto& placement : box.placements) {
      if (placement && (placement->p_W - dock.p_W).norm() <= 0.5 * box.size.norm() + reach) {
        near.push_back(box.window);
        break;
      }
    }
  }
  return near;
}

// The planner of the thesis's route driver: every remembered cell is avoided while a way round exists; where
// none does, a cell's V weighs so much that the way goes through the smallest V (a cell of V = 10 costs as
// much as 100 of its length of free floor).
planning::PlannerConfig thesis_driver_config(const RunConfig& c) {
  planning::PlannerConfig driver = c.planner;
  driver.forbid_above = c.conditioning.erase_below;  // every remembered cell holds at least this
  driver.v_weight = 1000.0;
  return driver;
}

}  // namespace

const char* errand_status_name(ErrandStatus status) {
  switch (status) {
    case ErrandStatus::kDone:
      return "done";
    case ErrandStatus::kTimedOut:
      return "timed_out";
    case ErrandStatus::kNoPath:
      return "no_path";
  }
  return "?";
}

Eigen::AlignedBox2d planning_bounds(const conditioning::Grid& g, const sim::WorldConfig& world) {
  Eigen::AlignedBox2d box(g.origin(), g.origin() + g.cell_size() * Eigen::Vector2d(g.cols(), g.rows()));
  if (world.map) {
    box.extend(world.map->origin());
    box.extend(world.map->origin() + world.map->size());
  }
  return box;
}

Eigen::AlignedBox2d planning_bounds(const RunConfig& c) { return planning_bounds(c.grid, c.sim.world); }

struct WeekdayRunner::Impl : conditioning::UpdateListener {
  // The outcome of driving one leg.
  enum class Leg { kArrived, kTimedOut, kNoPath, kInterrupted };

  Impl(const RunConfig& c, std::optional<conditioning::Memory> memory)
      : config(c),
        calendar(c.calendar),
        start_of_workday(c.start_time - WorkCalendar::start_of_day(c.calendar.at(c.start_time).day)),
        unit(c.conditioning,
             memory ? std::move(*memory) : conditioning::Memory(c.grid, c.conditioning.keying)),
        planner(c.sim.world, planning_bounds(c), c.sim.robot.radius, c.planner),
        follower(c.follower),
        near_dock(windows_near(c.missions.dock, c.sim)),
        next_tick(std::ceil(c.start_time)) {
    assert(unit.memory().grid() == c.grid);
    if (c.missions.route_driver == RouteDriver::kThesis && !c.missions.route.empty())
      driver_planner.emplace(c.sim.world, planning_bounds(c), c.sim.robot.radius, thesis_driver_config(c));
    unit.set_listener(this);
    start_afresh(c.start_time);
  }

  // Each day starts from what the scenario defines, as after a night on the charger: the world built anew
  // (the robot on its start pose, the boxes at their first placements), the robot's track forgotten; only
  // the memory carries over. So a day continued from a saved memory is the day of one longer run.
  void start_afresh(double t) {
    sim.emplace(config.sim, config.seed, calendar, t);
    unit.reset_robot_track();
    follower = planning::PathFollower(config.follower);
    clear_temporary_obstacles();
    next_tick = std::ceil(t);
    second_events.clear();
    planned_layer = -1;
    learned_dirty = true;
    replan_wanted = false;
    new_layer = false;
    last_position = sim->true_pose().p_W;
  }

  // --- the conditioning tick, once a simulated second ---

  void on_update(const conditioning::Update& update) override {
    ++today.updates;
    if (update.layer == planned_layer) {
      learned_dirty = true;
      for (const Eigen::Vector2d& p : follower.remaining()) {
        if (config.grid.cell_of(p) == update.cell) {
          replan_wanted = true;
          break;
        }
      }
    }
    if (observer != nullptr) observer->on_update(update);
  }

  void record_events() {
    for (const conditioning::Event& event : sim->events()) {
      switch (event.type) {
        case EventType::kHitLeft:
        case EventType::kHitFront:
        case EventType::kHitRight:
          ++today.bumps;
          ++leg_bumps;
          mark_temporary_obstacle(event);
          break;
        case EventType::kDanger:
          ++today.dangers;
          mark_temporary_obstacle(event);  // a wheel drop marks the edge as a bump marks an obstacle
          break;
        case EventType::kApproach:
          ++today.approaches;
          break;
        case EventType::kApproached:
          ++today.approached;
          break;
      }
      second_events.push_back(event);
    }
  }

  // Where the bumper closed, from the pose when sensed, as a navigation stack's bumper layer marks it.
  void mark_temporary_obstacle(const conditioning::Event& event) {
    planning::GridPlanner& p = planner_in_use();
    if (p.config().bump_radius <= 0.0) return;
    p.add_temporary_obstacle(conditioning::event_position(event.robot, event.type, config.conditioning),
                             p.config().bump_radius);
  }

  void clear_temporary_obstacles() {
    planner.clear_temporary_obstacles();
    if (driver_planner) driver_planner->clear_temporary_obstacles();
  }

  // Ticks at every whole second that time has reached.
  void tick_due() {
    while (sim->time() + 1e-9 >= next_tick) tick_at(next_tick);
  }

  void tick_at(double t) {
    const WeekTime now = calendar.at(t);
    if (observer != nullptr) {
      for (const conditioning::Event& event : second_events) {
        observer->on_event(
            {event, now, conditioning::place_event(event, sim->pose(), config.conditioning, config.grid)});
      }
    }
    if (config.conditioning_enabled) {
      const conditioning::TickReport report = unit.tick({now, sim->pose(), second_events});
      today.off_grid_events += report.off_grid_events;
    }
    second_events.clear();
    next_tick = t + 1.0;
    if (observer != nullptr) observer->on_progress(t, today);
    if (stop != nullptr && stop->load(std::memory_order_relaxed)) interrupted = true;
  }

  // --- planning ---

  int layer_now() const { return unit.memory().layer_of(sim->now()); }

  // The route's driver plans the route's legs when the scenario has one; the path planner all else.
  planning::GridPlanner& planner_in_use() {
    return driving_route && driver_planner ? *driver_planner : planner;
  }

  void refresh_learned_cost() {
    if (!config.conditioning_enabled) return;
    planned_layer = layer_now();
    planner_in_use().set_learned_cost(unit.memory(), planned_layer, config.conditioning.lambda_present);
    learned_dirty = false;
  }

  bool plan_to(const Pose2& goal) {
    if (learned_dirty || (config.conditioning_enabled && layer_now() != planned_layer))
      refresh_learned_cost();
    planning::GridPlanner& p = planner_in_use();
    planning::PlanResult result = p.plan(sim->pose().p_W, goal.p_W);
    replan_wanted = false;
    new_layer = false;
    if (!result.ok()) return false;
    if (&p != &planner) result.path = planning::pull_taut(p, result.path);
    follower.set_path(result.path);
    return true;
  }

  // The static map's shortest path length between two places [m], ignoring what was learned.
  double shortest(const Pose2& from, const Pose2& to) {
    planner.clear_learned_cost();
    const planning::PlanResult result = planner.plan(from.p_W, to.p_W);
    learned_dirty = true;  // the learned cost must be stamped again before the next plan
    return result.ok() ? result.length : 0.0;
  }

  // --- driving ---

  void step(const sim::DriveCommand& command) {
    sim->step(command);
    const Eigen::Vector2d p = sim->true_pose().p_W;
    today.distance += (p - last_position).norm();
    leg_distance += (p - last_position).norm();
    last_position = p;
    record_events();
    const std::int64_t hour_before = calendar.at(next_tick - 1.0).absolute_hour();
    tick_due();
    if (calendar.at(next_tick - 1.0).absolute_hour() != hour_before) new_layer = true;
  }

  Leg drive_to(const Pose2& goal, double deadline) {
    bool has_path = plan_to(goal);
    while (true) {
      if (interrupted) return Leg::kInterrupted;
      if (sim->time() >= deadline) return has_path ? Leg::kTimedOut : Leg::kNoPath;
      if (has_path && follower.reached() && !sim->reflex_active()) return Leg::kArrived;
      const sim::DriveCommand command = has_path ? follower.command(sim->pose()) : sim::DriveCommand{};
      const double second = next_tick;
      step(command);
      // Plan again after a reflex, when V changed on the path or the hour changed; a robot without a path
      // tries again every second.
      const bool reflex_over = sim->take_reflex_finished();
      if (reflex_over ||
          (!sim->reflex_active() && (replan_wanted || new_layer || (!has_path && next_tick != second)))) {
        if (has_path) {
          ++today.replans;
          ++leg_replans;
        }
        has_path = plan_to(goal);
      }
    }
  }

  // Brings the robot to rest, so that waiting is standing still (both when skipping and when stepping).
  void settle(double until) {
    constexpr double kAtRest = 1e-4;  // [m/s] and [rad/s]
    while (!interrupted && sim->time() + 1e-9 < until) {
      const sim::DriveCommand v = sim->world().robot_velocity();
      if (!sim->reflex_active() && std::abs(v.v) < kAtRest && std::abs(v.omega) < kAtRest) break;
      step({0.0, 0.0});
    }
    sim->take_reflex_finished();
  }

  // Waits at the dock until t, skipping physics where nothing can reach the robot.
  void wait_until(double t) {
    settle(t);
    while (!interrupted && sim->time() < t) {
      const double busy_from = next_near_window(sim->time(), t);
      if (config.skip_idle && busy_from > sim->time()) {
        skip_to(busy_from);
      } else {
        // Step through while something could reach the robot, a second at a time.
        const double until = std::min(t, std::floor(sim->time()) + 1.0);
        while (!interrupted && sim->time() + 1e-9 < until) step({0.0, 0.0});
        if (sim->time() + 1e-9 >= t) break;
      }
    }
  }

  // The first moment in [from, to) when a window near the dock is open; `to` if none is.
  double next_near_window(double from, double to) const {
    if (!config.skip_idle) return from;
    double first = to;
    for (const sim::CalendarWindow& window : near_dock) {
      for (std::int64_t day = calendar.at(from).day; WorkCalendar::start_of_day(day) < to; ++day) {
        const WeekTime start_of = calendar.at(WorkCalendar::start_of_day(day));
        if (!window.on(start_of.weekday)) continue;
        const double open = WorkCalendar::start_of_day(day) + window.from;
        const double close = WorkCalendar::start_of_day(day) + window.to;
        if (close > from) first = std::min(first, std::max(open, from));
      }
    }
    return first;
  }

  // Jumps ahead without physics. The robot stays in its cell, so the only conditioning ticks that can do
  // anything are those at hour changes: those are run, at their exact times.
  void skip_to(double t) {
    // The first tick after the robot came to rest may see it in a new cell: run it, then only hour changes.
    if (next_tick <= t) {
      sim->skip_to(next_tick);
      record_events();
      tick_at(next_tick);
    }
    while (!interrupted) {
      const double next_hour = std::ceil(next_tick / kSecondsPerHour) * kSecondsPerHour;
      if (next_hour > t) break;
      sim->skip_to(next_hour);
      record_events();
      tick_at(next_hour);
    }
    if (interrupted) return;
    sim->skip_to(t);
    record_events();
    next_tick = std::max(next_tick, std::ceil(t));
    last_position = sim->true_pose().p_W;
    if (observer != nullptr) observer->on_progress(t, today);
    if (stop != nullptr && stop->load(std::memory_order_relaxed)) interrupted = true;
  }

  // One trip: there and, for an errand, back to the dock. A robot that cannot get home is carried there.
  void run_trip(const std::string& place, const Pose2& goal, bool and_back, const std::string& trigger) {
    ErrandRecord record;
    record.day = calendar.at(sim->time()).day;
    record.place = place;
    record.start = sim->time();
    record.shortest = shortest(sim->pose(), goal) + (and_back ? shortest(goal, config.missions.dock) : 0.0);
    leg_distance = 0.0;
    leg_bumps = 0;
    leg_replans = 0;
    const double deadline = sim->time() + config.missions.errand_timeout;
    clear_temporary_obstacles();  // what was bumped into on earlier trips may have gone
    Leg leg = drive_to(goal, deadline);
    if (leg == Leg::kArrived && !trigger.empty()) sim->world().fire_trigger(trigger);
    if (leg == Leg::kArrived && and_back) leg = drive_to(config.missions.dock, deadline);
    if (leg == Leg::kInterrupted) return;
    record.status = leg == Leg::kArrived  ? ErrandStatus::kDone
                    : leg == Leg::kNoPath ? ErrandStatus::kNoPath
                                          : ErrandStatus::kTimedOut;
    if (and_back && leg != Leg::kArrived) {
      // Try once more to get home, then carry the robot there.
      if (drive_to(config.missions.dock, sim->time() + config.missions.errand_timeout) == Leg::kInterrupted)
        return;
      if (!follower.reached()) {
        sim->teleport(config.missions.dock);
        last_position = sim->true_pose().p_W;
      }
    }
    record.end = sim->time();
    record.distance = leg_distance;
    record.bumps = leg_bumps;
    record.replans = leg_replans;
    ++today.errands;
    if (record.status == ErrandStatus::kDone) {
      ++today.errands_ok;
      today.errand_time += record.end - record.start;
      today.errand_distance += record.distance;
      today.errand_shortest += record.shortest;
    } else {
      ++today.timeouts;
    }
    if (observer != nullptr) observer->on_errand(record);
  }

  void run_day(std::int64_t day) {
    today = DayStats{};
    today.day = day;
    today.weekday = calendar.at(WorkCalendar::start_of_day(day)).weekday;
    const double midnight = WorkCalendar::start_of_day(day);
    const MissionConfig& m = config.missions;
    if (!m.route.empty() && midnight + m.route_start >= sim->time()) {
      wait_until(midnight + m.route_start);
      driving_route = true;
      learned_dirty = true;  // the driver's planner takes the hour's V afresh
      for (const RouteStep& step : m.route) {
        if (interrupted) break;
        run_trip(step.place, step.goal, false, step.trigger);
      }
      driving_route = false;
      learned_dirty = true;
    }
    for (const Errand& errand : m.errands) {
      if (interrupted) break;
      const double at = midnight + errand.start;
      if (at < midnight + start_of_workday) continue;  // before the day began
      wait_until(at);
      if (!interrupted) run_trip(errand.place, errand.goal, true, "");
    }
    wait_until(WorkCalendar::start_of_day(day + 1));
    if (interrupted) return;
    days.push_back(today);
    add_to_totals(today);
    if (observer != nullptr) observer->on_day_end(today);
  }

  void add_to_totals(const DayStats& d) {
    totals.errands += d.errands;
    totals.errands_ok += d.errands_ok;
    totals.timeouts += d.timeouts;
    totals.bumps += d.bumps;
    totals.dangers += d.dangers;
    totals.approaches += d.approaches;
    totals.approached += d.approached;
    totals.distance += d.distance;
    totals.errand_time += d.errand_time;
    totals.errand_distance += d.errand_distance;
    totals.errand_shortest += d.errand_shortest;
    totals.replans += d.replans;
    totals.updates += d.updates;
    totals.off_grid_events += d.off_grid_events;
  }

  RunConfig config;
  WorkCalendar calendar;
  double start_of_workday;  // [s] since midnight: when each day of the run begins
  std::optional<sim::Simulation> sim;
  conditioning::ConditioningUnit unit;
  planning::GridPlanner planner;
  std::optional<planning::GridPlanner> driver_planner;  // the thesis's route driver's, when it drives
  bool driving_route = false;                           // a route leg is being driven
  planning::PathFollower follower;
  std::vector<sim::CalendarWindow> near_dock;
  RunObserver* observer = nullptr;
  const std::atomic<bool>* stop = nullptr;
  bool interrupted = false;

  double next_tick;  // [s] the next whole second at which the conditioning unit ticks
  std::vector<conditioning::Event> second_events;
  int planned_layer = -1;
  bool learned_dirty = true;
  bool replan_wanted = false;  // V changed on the path ahead
  bool new_layer = false;      // the hour changed: plan over its layer

  Eigen::Vector2d last_position;
  double leg_distance = 0.0;
  int leg_bumps = 0;
  int leg_replans = 0;
  DayStats today;
  DayStats totals;
  std::vector<DayStats> days;
};

WeekdayRunner::WeekdayRunner(const RunConfig& config, std::optional<conditioning::Memory> memory)
    : impl_(std::make_unique<Impl>(config, std::move(memory))) {}

WeekdayRunner::~WeekdayRunner() = default;

void WeekdayRunner::set_observer(RunObserver* observer) { impl_->observer = observer; }

RunStatus WeekdayRunner::run(const std::atomic<bool>* stop) {
  Impl& r = *impl_;
  r.stop = stop;
  const std::int64_t first = r.calendar.at(r.sim->time()).day;
  for (std::int64_t day = first; day < first + r.config.days && !r.interrupted; ++day) {
    // Never back in time, should the day before have run past midnight.
    if (day != first)
      r.start_afresh(std::max(WorkCalendar::start_of_day(day) + r.start_of_workday, r.sim->time()));
    r.run_day(day);
  }
  return r.interrupted ? RunStatus::kInterrupted : RunStatus::kDone;
}

const conditioning::Memory& WeekdayRunner::memory() const { return impl_->unit.memory(); }
double WeekdayRunner::time() const { return impl_->sim->time(); }
const DayStats& WeekdayRunner::totals() const { return impl_->totals; }
const std::vector<DayStats>& WeekdayRunner::days() const { return impl_->days; }
const sim::Simulation& WeekdayRunner::simulation() const { return *impl_->sim; }

}  // namespace groundhog::mission
