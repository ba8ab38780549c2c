#pragma once

#include <cstdint>

#include <groundhog/core/pose2.h>
#include <groundhog/core/random.h>
#include <groundhog/sim/robot_config.h>

namespace groundhog::sim {

/// The pose the robot believes it has: the true motion, with seeded noise growing with the distance
/// travelled and the angle turned. Without noise it is the true pose exactly.
class Odometry {
 public:
  Odometry(const OdometryNoise& noise, std::uint64_t seed, const Pose2& start);

  /// Follows the true pose's change since the last update.
  void update(const Pose2& true_pose);
  const Pose2& pose() const { return pose_; }

 private:
  OdometryNoise noise_;
  Random random_;
  Pose2 last_true_;
  Pose2 pose_;
};

}  // namespace groundhog::sim
