#pragma once

#include <Eigen/Core>

#include <groundhog/sim/drive_command.h>
#include <groundhog/sim/robot_config.h>

namespace groundhog::sim {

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
