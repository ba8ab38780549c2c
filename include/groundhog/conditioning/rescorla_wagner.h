#pragma once

#include <optional>

#include <Eigen/Core>

#include <groundhog/conditioning/conditioning_config.h>
#include <groundhog/conditioning/grid.h>

namespace groundhog::conditioning {

/// One Rescorla-Wagner trial: V + alpha * beta * (lambda - V) (eq. 4.1 with alpha kept).
constexpr double rescorla_wagner(double v, double alpha, double beta, double lambda) {
  return v + alpha * beta * (lambda - v);
}

/// Where an event happened (eq. 4.2): d metres from the robot's centre, at the event type's angle from
/// its heading.
Eigen::Vector2d event_position(const Pose2& robot, EventType type, const ConditioningConfig& config);

/// Where the conditioning unit puts an event.
struct Placement {
  Pose2 robot;                    ///< the pose eq. 4.2 was applied to (world frame)
  Eigen::Vector2d position;       ///< eq. 4.2's point [m]
  std::optional<CellIndex> cell;  ///< its cell; empty when it fell off the grid
};

/// Places an event read by the tick at `tick_pose`: from that pose or from the event's own, as
/// config.event_pose says. The one place that decides where an event happened.
Placement place_event(const Event& event, const Pose2& tick_pose, const ConditioningConfig& config,
                      const Grid& grid);

}  // namespace groundhog::conditioning
