#pragma once

#include <cstdint>
#include <deque>
#include <map>
#include <span>
#include <utility>

#include <Eigen/Core>

#include <groundhog/conditioning/event.h>
#include <groundhog/conditioning/grid.h>
#include <groundhog/mission/mission_config.h>
#include <groundhog/mission/run_observer.h>

namespace groundhog::mission {

/// What one trip (an errand there and back, or a route leg) went through, second by second, so that a trip
/// that runs out of time can say why: hurt again and again in one place, stuck where it stood, or still
/// under way (docs/missions.md).
class TripWatch {
 public:
  explicit TripWatch(const MissionConfig& config)
      : stuck_window_(config.stuck_window),
        stuck_distance_(config.stuck_distance),
        hurt_repeatedly_(config.hurt_repeatedly) {}

  /// A new trip starts: nothing seen yet.
  void begin();
  /// The tick at t [s]: the robot's true position [m] and the cells the tick's events were placed in.
  void on_tick(double t, const Eigen::Vector2d& position,
               std::span<const std::pair<conditioning::EventType, conditioning::CellIndex>> placed);
  /// `hurt_repeatedly` events of one kind have fallen in one cell on this trip.
  bool hurt_repeatedly() const { return most_hurts_ >= hurt_repeatedly_; }
  /// Why a trip that ran out of time did: kHurtRepeatedly when `hurt_repeatedly` events of one kind fell
  /// in one cell, else kStuck when the robot stayed within `stuck_distance` of where it ended over
  /// the last `stuck_window` (MissionConfig), else kTimedOut.
  ErrandStatus why_timed_out() const;

 private:
  double stuck_window_;    // [s]
  double stuck_distance_;  // [m]
  int hurt_repeatedly_;
  std::deque<std::pair<double, Eigen::Vector2d>> recent_;  // [s], [m]: the last stuck_window of ticks
  std::map<std::pair<int, conditioning::CellIndex>, int> hurts_;
  int most_hurts_ = 0;
};

}  // namespace groundhog::mission
