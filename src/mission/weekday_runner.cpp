#include <algorithm>
#include <cassert>
#include <cmath>

#include <groundhog/mission/navigator.h>
#include <groundhog/mission/weekday_runner.h>

#include "dock_watch.h"

namespace groundhog::mission {

const char* errand_status_name(ErrandStatus status) {
  switch (status) {
    case ErrandStatus::kDone:
      return "done";
    case ErrandStatus::kTimedOut:
      return "timed_out";
    case ErrandStatus::kNoPath:
      return "no_path";
    case ErrandStatus::kStuck:
      return "stuck";
    case ErrandStatus::kHurtRepeatedly:
      return "hurt_repeatedly";
    case ErrandStatus::kDayEnded:
      return "day_ended";
  }
  return "?";
}

DayStats& DayStats::operator+=(const DayStats& d) {
  errands += d.errands;
  errands_ok += d.errands_ok;
  timeouts += d.timeouts;
  bumps += d.bumps;
  dangers += d.dangers;
  approaches += d.approaches;
  approached += d.approached;
  distance += d.distance;
  errand_time += d.errand_time;
  errand_distance += d.errand_distance;
  errand_shortest += d.errand_shortest;
  replans += d.replans;
  updates += d.updates;
  off_grid_events += d.off_grid_events;
  return *this;
}

void DayStats::count(conditioning::EventType type) {
  switch (type) {
    case conditioning::EventType::kHitLeft:
    case conditioning::EventType::kHitFront:
    case conditioning::EventType::kHitRight:
      ++bumps;
      return;
    case conditioning::EventType::kDanger:
      ++dangers;
      return;
    case conditioning::EventType::kApproach:
      ++approaches;
      return;
    case conditioning::EventType::kApproached:
      ++approached;
      return;
  }
}

struct WeekdayRunner::Impl {
  Impl(const RunConfig& c, std::unique_ptr<conditioning::LearningModel> model)
      : config(c),
        calendar(c.calendar()),
        start_of_workday(c.start_time),
        nav(c, std::move(model)),
        dock(c.missions.dock, c.sim) {}

  // Waits at the dock until t, skipping physics where nothing can reach the robot.
  void wait_until(double t) {
    nav.settle(t);
    while (!nav.interrupted() && nav.time() < t) {
      const double busy_from = config.skip_idle ? dock.first_busy(calendar, nav.time(), t) : nav.time();
      if (config.skip_idle && busy_from > nav.time()) {
        nav.skip_to(busy_from);
      } else {
        // Step through while something could reach the robot, a second at a time.
        nav.stand_until(std::min(t, std::floor(nav.time()) + 1.0));
        if (nav.time() + 1e-9 >= t) break;
      }
    }
  }

  // One trip: there and, for an errand, back to the dock, within the day: at midnight (day_end [s]) what is
  // under way ends and what is still due is not begun. A robot that cannot get home is carried there.
  void run_trip(const std::string& place, const Pose2& goal, bool and_back, const std::string& trigger,
                double day_end) {
    DayStats& today = nav.today();
    ErrandRecord record;
    record.day = today.day;
    record.place = place;
    record.start = nav.time();
    if (nav.time() >= day_end) {
      record.status = ErrandStatus::kDayEnded;
      record.end = nav.time();
      count(record, today);
      return;
    }
    // What was bumped into on earlier trips may have gone; forgotten first, so that the shortest way is the
    // static map's.
    nav.clear_temporary_obstacles();
    record.shortest = nav.shortest(nav.simulation().pose(), goal) +
                      (and_back ? nav.shortest(goal, config.missions.dock) : 0.0);
    const DayStats before = today;  // the trip's counts are what it adds
    const double deadline = std::min(nav.time() + config.missions.errand_timeout, day_end);
    nav.begin_trip();
    DriveOutcome outcome = nav.drive_to(goal, deadline);
    if (outcome == DriveOutcome::kArrived && !trigger.empty()) nav.simulation().world().fire_trigger(trigger);
    if (outcome == DriveOutcome::kArrived && and_back) outcome = nav.drive_to(config.missions.dock, deadline);
    if (outcome == DriveOutcome::kInterrupted) return;
    record.status = outcome == DriveOutcome::kArrived          ? ErrandStatus::kDone
                    : nav.time() >= day_end                    ? ErrandStatus::kDayEnded
                    : outcome == DriveOutcome::kNoPath         ? ErrandStatus::kNoPath
                    : outcome == DriveOutcome::kHurtRepeatedly ? ErrandStatus::kHurtRepeatedly
                                                               : nav.why_timed_out();
    if (and_back && outcome != DriveOutcome::kArrived) {
      // Try once more to get home, then carry the robot there. The watch goes on: a trip given up as hurt
      // repeatedly is not driven home through more of the same, it is carried at once.
      const DriveOutcome home =
          nav.drive_to(config.missions.dock, std::min(nav.time() + config.missions.errand_timeout, day_end));
      if (home == DriveOutcome::kInterrupted) return;
      if (!nav.path_end_reached()) nav.teleport(config.missions.dock);
    }
    record.end = nav.time();
    record.distance = today.distance - before.distance;
    record.bumps = today.bumps - before.bumps;
    record.replans = today.replans - before.replans;
    count(record, today);
  }

  // An errand or leg ended: counted in the day, and told.
  void count(const ErrandRecord& record, DayStats& today) {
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
    DayStats& today = nav.today();
    today = DayStats{};
    today.day = day;
    today.weekday = calendar.at(WorkCalendar::start_of_day(day)).weekday;
    const double midnight = WorkCalendar::start_of_day(day);
    const double day_end = WorkCalendar::start_of_day(day + 1);
    const MissionConfig& m = config.missions;
    if (!m.route.empty() && midnight + m.route_start >= nav.time()) {
      wait_until(midnight + m.route_start);
      nav.drive_route(true);
      for (const RouteStep& step : m.route) {
        if (nav.interrupted()) break;
        run_trip(step.place, step.goal, false, step.trigger, day_end);
      }
      nav.drive_route(false);
    }
    for (const Errand& errand : m.errands) {
      if (nav.interrupted()) break;
      const double at = midnight + errand.start;
      if (at < midnight + start_of_workday) continue;  // before the day began
      wait_until(at);
      if (!nav.interrupted()) run_trip(errand.place, errand.goal, true, "", day_end);
    }
    wait_until(day_end);
    if (nav.interrupted()) return;
    days.push_back(today);
    totals += today;
    if (observer != nullptr) observer->on_day_end(today);
  }

  RunConfig config;
  WorkCalendar calendar;
  double start_of_workday;  // [s] since midnight: when each day of the run begins
  Navigator nav;
  DockWatch dock;
  RunObserver* observer = nullptr;
  DayStats totals;
  std::vector<DayStats> days;
};

WeekdayRunner::WeekdayRunner(const RunConfig& config, std::unique_ptr<conditioning::LearningModel> model)
    : impl_(std::make_unique<Impl>(config, std::move(model))) {}

WeekdayRunner::~WeekdayRunner() = default;

void WeekdayRunner::set_observer(RunObserver* observer) {
  impl_->observer = observer;
  impl_->nav.set_observer(observer);
}

RunStatus WeekdayRunner::run(const std::atomic<bool>* stop) {
  Impl& r = *impl_;
  r.nav.set_stop(stop);
  const std::int64_t first = r.calendar.at(r.nav.time()).day;
  for (std::int64_t day = first; day < first + r.config.days && !r.nav.interrupted(); ++day) {
    // Never back in time, should the day before have run past midnight.
    if (day != first)
      r.nav.start_afresh(std::max(WorkCalendar::start_of_day(day) + r.start_of_workday, r.nav.time()));
    r.run_day(day);
  }
  return r.nav.interrupted() ? RunStatus::kInterrupted : RunStatus::kDone;
}

const conditioning::LearningModel& WeekdayRunner::model() const { return impl_->nav.model(); }
double WeekdayRunner::time() const { return impl_->nav.time(); }
const DayStats& WeekdayRunner::totals() const { return impl_->totals; }
const std::vector<DayStats>& WeekdayRunner::days() const { return impl_->days; }
const sim::Simulation& WeekdayRunner::simulation() const { return impl_->nav.simulation(); }

}  // namespace groundhog::mission
