#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include <groundhog/conditioning/cost_map.h>
#include <groundhog/conditioning/event.h>
#include <groundhog/conditioning/grid.h>
#include <groundhog/conditioning/rescorla_wagner.h>
#include <groundhog/conditioning/update.h>
#include <groundhog/core/week_time.h>
#include <groundhog/sim/person_state.h>

namespace groundhog::mission {

/// How one errand (or route leg) ended. Expected outcomes, not errors. A time-out says why: hurt again and
/// again in one place, stuck where it stood, or still under way (kTimedOut); kDayEnded: midnight came
/// before it was done or begun.
enum class ErrandStatus { kDone, kTimedOut, kNoPath, kStuck, kHurtRepeatedly, kDayEnded };
const char* errand_status_name(ErrandStatus status);

struct ErrandRecord {
  std::int64_t day = 0;  ///< 0-based simulated weekday
  std::string place;
  double start = 0.0;  ///< [s] since midnight of day 0
  double end = 0.0;    ///< [s]
  ErrandStatus status = ErrandStatus::kDone;
  double distance = 0.0;  ///< driven [m]
  double shortest = 0.0;  ///< the static map's shortest path there and back [m]; 0 if unknown
  int bumps = 0;
  int replans = 0;
};

/// What one simulated weekday came to.
struct DayStats {
  std::int64_t day = 0;  ///< 0-based
  Weekday weekday = Weekday::kMonday;
  int errands = 0;
  int errands_ok = 0;
  int timeouts = 0;
  int bumps = 0;  ///< bumper events
  int dangers = 0;
  int approaches = 0;            ///< "I approach something"
  int approached = 0;            ///< "something approaches me"
  double distance = 0.0;         ///< driven [m]
  double errand_time = 0.0;      ///< summed duration of the errands done [s]
  double errand_distance = 0.0;  ///< summed driven length of the errands done [m]
  double errand_shortest = 0.0;  ///< summed shortest length of the errands done [m]
  int replans = 0;
  std::int64_t updates = 0;
  std::int64_t off_grid_events = 0;

  /// Adds another stretch's counts and sums; the day and weekday stay this one's.
  DayStats& operator+=(const DayStats& d);
  /// Counts an event in its kind's count (bumps, dangers, approaches, approached).
  void count(conditioning::EventType type);
};

/// An event as the tick that read it placed it.
struct PlacedEvent {
  conditioning::Event event;  ///< as sensed: its type, the robot's pose and the time then
  WeekTime tick;              ///< the tick that read it from the buffer
  conditioning::Placement placed;
};

/// Where the robot and the people are after a physics step (or a run of free steps).
struct MotionSample {
  double t = 0.0;   ///< [s] since midnight of day 0
  double dt = 0.0;  ///< [s] since the sample before, within the same day's simulation
  Eigen::Vector2d robot = Eigen::Vector2d::Zero();  ///< the robot's true position [m]
  double robot_radius = 0.0;                        ///< [m]
  std::span<const sim::PersonState> people;         ///< valid during the call
  double robot_heading = 0.0;                       ///< the robot's true heading [rad]
};

/// Receives what a run does, so that front ends can log it without the core knowing about files.
class RunObserver {
 public:
  virtual ~RunObserver() = default;
  virtual void on_update(const conditioning::Update&) {}
  /// Every event the interpreter raised, at the tick that read it (also when conditioning is off).
  virtual void on_event(const PlacedEvent&) {}
  virtual void on_errand(const ErrandRecord&) {}
  virtual void on_day_end(const DayStats&) {}
  /// Called about once per simulated second while driving, and at each skip.
  virtual void on_progress(double /*t*/, const DayStats& /*today*/) {}
  /// After every physics step or run of free steps while the robot drives or stands (not while it waits
  /// in a skip, where nothing can reach it).
  virtual void on_motion(const MotionSample&) {}
  /// At the first tick of each hour, before the tick learns: the cost map the planner reads then.
  virtual void on_hour(const WeekTime& /*start*/, const conditioning::CostMap& /*map*/) {}
};

/// Passes everything on to several observers, in order.
class ObserverList : public RunObserver {
 public:
  explicit ObserverList(std::vector<RunObserver*> observers) : observers_(std::move(observers)) {}
  void on_update(const conditioning::Update& u) override {
    for (RunObserver* o : observers_) o->on_update(u);
  }
  void on_event(const PlacedEvent& e) override {
    for (RunObserver* o : observers_) o->on_event(e);
  }
  void on_errand(const ErrandRecord& r) override {
    for (RunObserver* o : observers_) o->on_errand(r);
  }
  void on_day_end(const DayStats& d) override {
    for (RunObserver* o : observers_) o->on_day_end(d);
  }
  void on_progress(double t, const DayStats& today) override {
    for (RunObserver* o : observers_) o->on_progress(t, today);
  }
  void on_motion(const MotionSample& s) override {
    for (RunObserver* o : observers_) o->on_motion(s);
  }
  void on_hour(const WeekTime& start, const conditioning::CostMap& map) override {
    for (RunObserver* o : observers_) o->on_hour(start, map);
  }

 private:
  std::vector<RunObserver*> observers_;
};

}  // namespace groundhog::mission
