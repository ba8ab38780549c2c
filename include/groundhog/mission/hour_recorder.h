#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include <Eigen/Core>

#include <groundhog/core/calendar_window.h>
#include <groundhog/core/pose2.h>
#include <groundhog/core/week_time.h>
#include <groundhog/mission/run_observer.h>
#include <groundhog/sim/box_state.h>
#include <groundhog/sim/person_state.h>
#include <groundhog/sim/simulation.h>

namespace groundhog::mission {

/// What happened in each hour of the current day, as a front end draws it: where the robot went, the events
/// placed, where it was last, and which of the calendar's boxes were there. Fed from a RunObserver's calls;
/// the day is forgotten at on_day_end, once it has been drawn.
class HourRecorder {
 public:
  /// The trail takes a point once the robot is farther than this from its last one [m]: a robot waiting at
  /// its dock all day adds nothing.
  static constexpr double kTrailStep = 0.02;

  /// Kept in the hour of the tick that placed it: the layer it raised.
  void on_event(const PlacedEvent& e);
  /// The simulation at time t [s] since midnight of day 0, during the day `today`: the robot's true pose in
  /// the hour of t, and where the boxes stand in their current turn.
  void on_progress(double t, const DayStats& today, const sim::Simulation& sim);
  /// The day is over: its hours start empty again.
  void on_day_end();

  /// Where the robot has been in an hour (0..23) of today, oldest first [m].
  std::span<const Eigen::Vector2d> trail(int hour) const { return trail_[hour]; }
  /// The events placed in an hour of today, in order.
  std::span<const PlacedEvent> events(int hour) const { return events_[hour]; }
  /// The robot's true pose when last seen in an hour of today; none if it was not seen then.
  const std::optional<Pose2>& last_pose(int hour) const { return last_pose_[hour]; }
  /// The people in the world at that moment, as the picture of the hour shows them with the robot.
  std::span<const sim::PersonState> people(int hour) const { return people_[hour]; }
  /// The boxes there during an hour of today: those whose window is open at the middle of the hour, where
  /// they stood when the robot was last seen (a trigger may have moved a box on to its next placement).
  std::vector<sim::BoxState> boxes(int hour) const;

 private:
  // A box that has a placement in its current turn.
  struct PlacedBox {
    sim::BoxState state;
    CalendarWindow window;
  };

  std::array<std::vector<Eigen::Vector2d>, kHoursPerDay> trail_;
  std::array<std::vector<PlacedEvent>, kHoursPerDay> events_;
  std::array<std::optional<Pose2>, kHoursPerDay> last_pose_;
  std::array<std::vector<sim::PersonState>, kHoursPerDay> people_;
  std::int64_t day_ = 0;
  Weekday weekday_ = Weekday::kMonday;
  std::vector<PlacedBox> boxes_;
};

}  // namespace groundhog::mission
