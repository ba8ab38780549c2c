#pragma once

#include <span>

#include <groundhog/conditioning/event.h>
#include <groundhog/core/config_problem.h>
#include <groundhog/core/pose2.h>
#include <groundhog/sim/drive_command.h>

namespace groundhog::sim {

/// The behavior planner's reflexes (4.1) and their sizes.
struct ReflexConfig {
  double back_off_distance = 0.15;         ///< after a bump [m]
  double danger_back_off_distance = 0.25;  ///< after a wheel drop [m]
  double back_off_speed = 0.15;            ///< [m/s]
  /// Turn away from the hit side after backing off [rad]; 0, the thesis's reflex, only backs off (4.1).
  double turn_angle = 0.0;
  double turn_rate = 1.5;       ///< [rad/s]
  double slow_distance = 0.9;   ///< start slowing when something ahead is nearer than this [m]
  double stop_distance = 0.35;  ///< the speed reaches creep speed at this range [m]
  double creep_speed = 0.1;     ///< the slowest forward speed near an obstacle [m/s]
  double timeout = 5.0;         ///< a reflex gives up after this long (blocked behind too) [s]
};

/// Reflexes take over the drive after a bump (stop, back off, turn away from the hit side) or a wheel drop
/// (stop, back off), and slow the robot down when something is near ahead.
class Reflexes {
 public:
  explicit Reflexes(const ReflexConfig& config = {}) : config_(config) {}

  /// Starts the reflex for the events of this step, if any calls for one (danger outranks a bump).
  /// `left_is_freer` says which way to turn after a front hit.
  void react(std::span<const conditioning::Event> events, const Pose2& pose, double t, bool left_is_freer);
  /// The command to drive now: the reflex's while one runs, else the wanted command slowed near obstacles.
  /// `nearest_ahead` [m] is the depth sensor's nearest range ahead (NaN: nearer than it can measure).
  DriveCommand command(const DriveCommand& wanted, const Pose2& pose, double t, double nearest_ahead);
  /// Whether a reflex drives the robot now.
  bool active() const { return phase_ != Phase::kIdle; }
  /// True once after a reflex has ended: the path planner should plan again.
  bool take_finished() {
    const bool finished = finished_;
    finished_ = false;
    return finished;
  }

 private:
  enum class Phase { kIdle, kBackOff, kTurn };

  ReflexConfig config_;
  Phase phase_ = Phase::kIdle;
  Pose2 phase_start_;
  double started_at_ = 0.0;  // [s]
  double back_off_ = 0.0;    // [m] to back off in this reflex
  double turn_ = 0.0;        // [rad] to turn after it, signed
  bool finished_ = false;
  bool near_ = false;  // the last valid depth reading was within the slow-down range
};

/// The first thing wrong with the reflexes' distances, speeds and times.
ConfigProblem find_problem(const ReflexConfig& config);

}  // namespace groundhog::sim
