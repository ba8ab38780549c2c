#pragma once

#include <Eigen/Core>

#include <groundhog/conditioning/conditioning_config.h>

namespace groundhog::conditioning {

/// One Rescorla-Wagner trial: V + alpha * beta * (lambda - V) (eq. 4.1 with alpha kept).
constexpr double rescorla_wagner(double v, double alpha, double beta, double lambda) {
  return v + alpha * beta * (lambda - v);
}

/// Where an event happened (eq. 4.2): d metres from the robot's centre, at the event type's angle from
/// its heading.
Eigen::Vector2d event_position(const Pose2& robot, EventType type, const ConditioningConfig& config);

}  // namespace groundhog::conditioning
