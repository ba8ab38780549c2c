#pragma once

#include <array>
#include <limits>
#include <optional>
#include <vector>

#include <groundhog/conditioning/event.h>
#include <groundhog/core/config_problem.h>
#include <groundhog/core/pose2.h>
#include <groundhog/core/week_time.h>
#include <groundhog/sim/drive_command.h>
#include <groundhog/sim/world.h>

namespace groundhog::sim {

/// Thresholds of the interpreter's depth rules (docs/sensors.md explains them).
struct InterpreterConfig {
  bool approach_events = true;    ///< raise "I approach something" at all
  bool approached_events = true;  ///< raise "something approaches me" at all
  /// A depth rule fires only after its condition has held in this many consecutive scans.
  int consecutive_scans = 2;
  /// "I approach something": the nearest obstacle ahead is nearer than this [m] ...
  double approach_distance = 1.0;
  /// ... and the robot drives forward at least this fast [m/s] ...
  double approach_min_speed = 0.05;
  /// ... and the obstacle comes closer no faster than the robot's own motion explains, give or take this
  /// [m/s].
  double approach_tolerance = 0.15;
  /// "something approaches me": the nearest obstacle is nearer than this [m] ...
  double approached_distance = 2.0;
  /// ... and comes closer at least this much faster than the robot's own motion explains [m/s].
  double approached_margin = 0.4;
  /// An approach rule fires again only after its condition has been false this long [s].
  double rearm_time = 2.0;
  /// Depth rules are skipped while the robot turns faster than this [rad/s]: rotation sweeps the fan.
  double max_turn_rate = 0.5;
  /// Range changes larger than this between two scans are a different obstacle, not a motion [m].
  double max_jump = 0.3;
  /// Only rays within this angle of the heading count as "ahead" [rad].
  double ahead_half_angle = deg_to_rad(20.0);
  /// The depth rules look only at what the static map does not explain: a ray whose range is within
  /// mapped_tolerance [m] of the same ray cast on the static world alone (the map, walls, furniture) is the
  /// map, not something approaching. Off, the thesis's rule: any return counts.
  bool ignore_mapped = false;
  double mapped_tolerance = 0.15;
  /// A bumper's press, or a wheel drop, raises its event only when that bumper or the wheel drop has been
  /// released this long before [s], so that a contact that flickers as a person keeps pushing, or a wheel
  /// that lifts and drops again while the robot backs off, is one event (a switch's debounce). 0, the
  /// thesis's rule: every press.
  double bump_rearm_time = 0.0;
};

/// What the robot senses at one moment, as the interpreter reads it.
struct SensorFrame {
  WeekTime time;
  double t = 0.0;         ///< [s] since midnight of day 0
  Pose2 pose;             ///< the odometry pose
  DriveCommand velocity;  ///< measured forward speed [m/s] and turn rate [rad/s]
  std::array<bool, kBumperCount> bumpers{};
  std::array<bool, 2> wheels_dropped{};  ///< left, right
  const DepthScan* depth = nullptr;      ///< a new scan, or nullptr when none arrived this step
  /// The same rays cast on the static world alone, with a scan when the interpreter ignores what the map
  /// explains; else nullptr.
  const DepthScan* mapped = nullptr;
};

/// The interpreter unit (4.1): turns sensor data into the thesis's events. Bumpers and wheel drop raise an
/// event on each press (a rising edge); the depth scan raises "I approach something" and "something
/// approaches me" by the rules of InterpreterConfig.
class Interpreter {
 public:
  explicit Interpreter(const InterpreterConfig& config = {}) : config_(config) {}

  /// Appends the events of this frame to `out`.
  void interpret(const SensorFrame& frame, std::vector<conditioning::Event>& out);

  /// The nearest valid range ahead in the last scan [m], +inf if none; NaN if something is nearer than the
  /// sensor's minimum range.
  double nearest_ahead() const { return nearest_ahead_; }

 private:
  void interpret_depth(const SensorFrame& frame, std::vector<conditioning::Event>& out);
  void raise(conditioning::EventType type, const SensorFrame& frame,
             std::vector<conditioning::Event>& out) const;

  InterpreterConfig config_;
  std::array<bool, kBumperCount> bumpers_{};
  bool dropped_ = false;
  // [s] when each bumper and the wheel drop were last released; long ago at first.
  static constexpr double kLongAgo = -std::numeric_limits<double>::infinity();
  std::array<double, kBumperCount> bumper_released_{kLongAgo, kLongAgo, kLongAgo};
  double drop_released_ = kLongAgo;
  std::optional<double> previous_range_;  // [m] nearest ahead in the previous scan
  double previous_time_ = 0.0;            // [s]
  double nearest_ahead_ = 0.0;
  double approach_last_true_ = 0.0;  // [s] when each condition last held
  double approached_last_true_ = 0.0;
  bool approach_armed_ = true;
  bool approached_armed_ = true;
  int approach_streak_ = 0;  // consecutive scans in which each condition held
  int approached_streak_ = 0;
};

/// The nearest range ahead in a scan: the smallest valid range of the rays within `half_angle` of the
/// heading; NaN if any such ray sees something nearer than the minimum range; +inf if none sees anything.
double nearest_range_ahead(const DepthScan& scan, double half_angle);
/// The same over the rays the static world does not explain: those whose range is not within `tolerance`
/// [m] of `mapped`'s (the same rays on the static world alone), both nothing within range counting as alike.
double nearest_unmapped_ahead(const DepthScan& scan, const DepthScan& mapped, double half_angle,
                              double tolerance);

/// The first thing wrong with an interpreter's thresholds.
ConfigProblem find_problem(const InterpreterConfig& config);

}  // namespace groundhog::sim
