#include <cmath>

#include <Eigen/Geometry>

#include <groundhog/sim/odometry.h>

namespace groundhog::sim {

Odometry::Odometry(const OdometryNoise& noise, std::uint64_t seed, const Pose2& start)
    : noise_(noise), random_(seed), last_true_(start), pose_(start) {}

void Odometry::update(const Pose2& true_pose) {
  if (noise_.translation == 0.0 && noise_.rotation == 0.0) {
    pose_ = true_pose;
    last_true_ = true_pose;
    return;
  }
  // The motion in the robot's frame at the previous pose, then noise on its length and turn.
  const Eigen::Vector2d step_R = Eigen::Rotation2Dd(-last_true_.theta) * (true_pose.p_W - last_true_.p_W);
  const double turn = wrap_angle(true_pose.theta - last_true_.theta);
  const double distance = step_R.norm();
  // Errors grow with the square root of the motion, so that they add up as a random walk.
  const Eigen::Vector2d noisy_R =
      step_R + noise_.translation * std::sqrt(distance) * Eigen::Vector2d(random_.normal(), random_.normal());
  const double noisy_turn = turn + noise_.rotation * std::sqrt(std::abs(turn)) * random_.normal();
  pose_.p_W += Eigen::Rotation2Dd(pose_.theta) * noisy_R;
  pose_.theta = wrap_angle(pose_.theta + noisy_turn);
  last_true_ = true_pose;
}

}  // namespace groundhog::sim
