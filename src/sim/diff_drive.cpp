#include <algorithm>
#include <cmath>

#include <groundhog/sim/diff_drive.h>

namespace groundhog::sim {

DriveCommand DiffDrive::shape(const DriveCommand& wanted, const DriveCommand& current, double dt) const {
  DriveCommand target{std::clamp(wanted.v, -limits_.max_speed, limits_.max_speed),
                      std::clamp(wanted.omega, -limits_.max_turn_rate, limits_.max_turn_rate)};
  // A wheel cannot turn faster than the base's top speed: slow both, keeping the curvature.
  const Eigen::Vector2d wheels = wheel_speeds(target);
  const double fastest = wheels.cwiseAbs().maxCoeff();
  if (fastest > limits_.max_speed) {
    const double k = limits_.max_speed / fastest;
    target.v *= k;
    target.omega *= k;
  }
  const double dv = limits_.max_accel * dt;
  const double dw = limits_.max_turn_accel * dt;
  return {std::clamp(target.v, current.v - dv, current.v + dv),
          std::clamp(target.omega, current.omega - dw, current.omega + dw)};
}

Eigen::Vector2d DiffDrive::wheel_speeds(const DriveCommand& command) const {
  const double half = 0.5 * limits_.wheel_separation * command.omega;
  return {command.v - half, command.v + half};
}

}  // namespace groundhog::sim
