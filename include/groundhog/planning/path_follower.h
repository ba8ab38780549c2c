#pragma once

#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include <groundhog/core/config_problem.h>
#include <groundhog/core/pose2.h>
#include <groundhog/sim/drive_command.h>

namespace groundhog::planning {

struct FollowerConfig {
  double lookahead = 0.4;        ///< pure-pursuit lookahead distance [m]
  double max_speed = 0.5;        ///< cruising speed [m/s]
  double max_turn_rate = 2.0;    ///< [rad/s]
  double goal_tolerance = 0.15;  ///< the goal is reached within this distance [m]
  double rotate_in_place = 1.0;  ///< turn on the spot when the heading error exceeds this [rad]
  /// Near the goal the speed is at most sqrt(2 * approach_decel * distance left) [m/s^2]: half the Kobuki's
  /// 1 m/s^2, so that the base can always brake as asked and stops inside the tolerance, not past the goal.
  double approach_decel = 0.5;
  /// The speed falls linearly with the heading error, to this fraction of max_speed at rotate_in_place, so
  /// that the robot keeps moving (and turning, omega being speed times curvature) until it turns on the spot.
  double min_speed_fraction = 0.2;
};

/// The first thing wrong with the settings, or none; that the robot can drive them is the run's check.
ConfigProblem find_problem(const FollowerConfig& config);

/// Pure pursuit: steers towards the point one lookahead ahead on the path, slowing for sharp turns and at
/// the goal; turns on the spot when the path lies behind. Paths of one point, or with repeated points, are
/// followed as well.
class PathFollower {
 public:
  /// The config must pass find_problem.
  explicit PathFollower(const FollowerConfig& config = {});

  /// Starts following a path [m], world frame; an empty path gives zero commands and is never reached.
  void set_path(std::vector<Eigen::Vector2d> path);
  const std::vector<Eigen::Vector2d>& path() const { return path_; }
  /// The command for the current pose; zero once the goal is reached.
  sim::DriveCommand command(const Pose2& pose);
  /// Whether a command found the robot within goal_tolerance of the last point, at the end of the path.
  bool reached() const { return reached_; }
  /// The part of the path not yet passed: from the start of the segment the robot is on, as of the last
  /// command; empty once the goal is reached.
  std::span<const Eigen::Vector2d> remaining() const;

 private:
  FollowerConfig config_;
  std::vector<Eigen::Vector2d> path_;
  std::vector<double> arc_;   // arc length from the first point to each point [m]
  std::size_t progress_ = 0;  // index of the path segment the robot is on
  bool reached_ = false;
};

}  // namespace groundhog::planning
