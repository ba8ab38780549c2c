#pragma once

#include <Eigen/Core>

namespace groundhog::sim {

/// A velocity command for a differential-drive base: forward speed and turn rate.
struct DriveCommand {
  double v = 0.0;      ///< forward speed [m/s], negative backwards
  double omega = 0.0;  ///< turn rate [rad/s], positive counter-clockwise
};

/// The Kobuki base's limits (THESIS_NOTES.md: about 0.7 m/s and 180 deg/s at the top).
struct DriveLimits {
  double max_speed = 0.7;                   ///< [m/s]
  double max_turn_rate = 3.14159265358979;  ///< [rad/s]
  double max_accel = 1.0;                   ///< [m/s^2]
  double max_turn_accel = 6.0;              ///< [rad/s^2]
  double wheel_separation = 0.23;           ///< [m]
};

/// Turns a wanted command into one the base can follow this step: each wheel within the top speed, the
/// change from the current command within the acceleration limits.
class DiffDrive {
 public:
  explicit DiffDrive(const DriveLimits& limits = {}) : limits_(limits) {}

  /// The command after one step of dt [s] towards `wanted`, starting from the current one.
  DriveCommand shape(const DriveCommand& wanted, const DriveCommand& current, double dt) const;
  /// Left and right wheel speeds [m/s] of a command.
  Eigen::Vector2d wheel_speeds(const DriveCommand& command) const;
  const DriveLimits& limits() const { return limits_; }

 private:
  DriveLimits limits_;
};

}  // namespace groundhog::sim
