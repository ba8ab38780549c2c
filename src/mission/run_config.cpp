#include <string>

#include <groundhog/core/calendar_window.h>
#include <groundhog/mission/run_config.h>

namespace groundhog::mission {

// A window's days reach as far as a run can: its first day and its days, each at most kMaxDays.
static_assert(kMaxCalendarDay == 2 * std::int64_t{kMaxDays}, "a window's days reach as far as a run");

namespace {

ConfigProblem find_problem(const MissionConfig& m) {
  ConfigCheck check;
  check.in(m.errand_timeout, "timeout", 1.0, kSecondsPerDay)
      .in(m.stuck_window, "stuck_window", 1.0, kSecondsPerDay)
      .in(m.stuck_distance, "stuck_distance", 0.0, 100.0)
      .in(m.hurt_repeatedly, "hurt_repeatedly", 1, 1'000'000)
      .in(m.replan_hysteresis, "replan_hysteresis", 0.0, 100.0);
  for (std::size_t i = 0; i < m.errands.size(); ++i) {
    check.in(m.errands[i].start, "errands[" + std::to_string(i) + "].at", 0.0, kSecondsPerDay);
  }
  check.in(m.route_start, "route.start", 0.0, kSecondsPerDay);
  for (std::size_t i = 0; i < m.route.size(); ++i) {
    const RouteStep& step = m.route[i];
    check.that(step.trigger.empty() || step.trigger == sim::kBackAtStart, &step.trigger,
               "route.steps[" + std::to_string(i) + "].trigger",
               "unknown trigger '" + step.trigger + "' (known: back_at_start)");
  }
  return std::move(check).problem();
}

}  // namespace

WorkCalendar RunConfig::calendar() const {
  const auto shift = static_cast<int>(first_day % kWeekdayCount);
  return WorkCalendar(
      static_cast<Weekday>((static_cast<int>(start_weekday) + kWeekdayCount - shift) % kWeekdayCount));
}

double RunConfig::start() const { return WorkCalendar::start_of_day(first_day) + start_time; }

void RunConfig::start_at(double t) {
  const WeekTime at = calendar().at(t);
  start_weekday = at.weekday;
  first_day = at.day;
  start_time = at.second_of_day;
}

ConfigProblem find_problem(const RunConfig& c) {
  const sim::DriveLimits& drive = c.sim.robot.drive;
  ConfigCheck check;
  // The simulation's parts (world, robot, interpreter, reflexes, time_step) are the file's own sections.
  check.part(sim::find_problem(c.sim), "")
      .part(find_problem(c.missions), "missions")
      .part(planning::find_problem(c.follower), "follower")
      // The follower asks no more of the base than it can give.
      .in(c.follower.max_speed, "follower.max_speed", 0.01, drive.max_speed)
      .degrees_in(c.follower.max_turn_rate, "follower.max_turn_rate_deg", 1.0,
                  rad_to_deg(drive.max_turn_rate))
      .part(conditioning::find_problem(c.conditioning), "conditioning")
      .part(conditioning::find_problem(c.learning), "learning")
      .in(c.days, "run.days", 1, kMaxDays)
      .in(c.first_day, "run.start.day", std::int64_t{0}, std::int64_t{kMaxDays} - 1)
      .in(c.start_time, "run.start.time", 0.0, kSecondsPerDay)
      .that(c.start_time < kSecondsPerDay, &c.start_time, "run.start.time", "must be before 24:00");
  // The planner's grid covers the conditioning grid and the map.
  if (!check.failed())
    check.part(planning::find_problem(c.planner, planning_bounds(c)), "");  // its keys name the planner
  return std::move(check).problem();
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

}  // namespace groundhog::mission
