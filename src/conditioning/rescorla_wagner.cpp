#include <cmath>

#include <groundhog/conditioning/rescorla_wagner.h>

namespace groundhog::conditioning {

Eigen::Vector2d event_position(const Pose2& robot, EventType type, const ConditioningConfig& config) {
  const double direction = robot.theta + config.angle_of(type);
  return robot.p_W + config.event_distance * Eigen::Vector2d(std::cos(direction), std::sin(direction));
}

Placement place_event(const Event& event, const Pose2& tick_pose, const ConditioningConfig& config,
                      const Grid& grid) {
  const Pose2& robot = config.event_pose == EventPose::kTick ? tick_pose : event.robot;
  const Eigen::Vector2d position = event_position(robot, event.type, config);
  return {robot, position, grid.cell_of(position)};
}

}  // namespace groundhog::conditioning
