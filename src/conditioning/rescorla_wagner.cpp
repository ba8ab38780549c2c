#include <cmath>

#include <groundhog/conditioning/rescorla_wagner.h>

namespace groundhog::conditioning {

Eigen::Vector2d event_position(const Pose2& robot, EventType type, const ConditioningConfig& config) {
  const double direction = robot.theta + config.angle_of(type);
  return robot.p_W + config.event_distance * Eigen::Vector2d(std::cos(direction), std::sin(direction));
}

}  // namespace groundhog::conditioning
