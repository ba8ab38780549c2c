#pragma once

#include <Eigen/Core>

#include <groundhog/core/config_problem.h>
#include <groundhog/core/pose2.h>

namespace groundhog::sim {

/// The Kobuki base's limits (THESIS_NOTES.md: about 0.7 m/s and 180 deg/s at the top).
struct DriveLimits {
  double max_speed = 0.7;                   ///< [m/s]
  double max_turn_rate = 3.14159265358979;  ///< [rad/s]
  double max_accel = 1.0;                   ///< [m/s^2]
  double max_turn_accel = 6.0;              ///< [rad/s^2]
  double wheel_separation = 0.23;           ///< [m]
};

/// The three bumpers cover the front half of the base: left, front and right sectors as on a Kobuki.
struct BumperConfig {
  double front_half_width = deg_to_rad(30.0);  ///< the front bumper spans +-this from the heading [rad]
  double side_limit = deg_to_rad(90.0);        ///< the side bumpers reach this far from the heading [rad]
};

/// The most rays a depth fan may have: far beyond any real sensor, it keeps a typo from asking for absurd
/// work.
inline constexpr int kMaxDepthRays = 1'000;

/// The Kinect's depth as a fan of rays in the plane.
struct DepthConfig {
  double field_of_view = deg_to_rad(57.0);  ///< [rad]
  int rays = 31;
  double min_range = 0.5;  ///< [m]: nearer than this the Kinect sees nothing valid
  double max_range = 4.0;  ///< [m]
  double rate = 10.0;      ///< scans per second [Hz]
  Eigen::Vector2d mount = Eigen::Vector2d(0.05, 0.0);  ///< the sensor in the robot frame [m]
};

/// Seeded random errors of the odometry; zero gives the exact pose.
struct OdometryNoise {
  double translation = 0.0;  ///< standard deviation per square root of metre travelled [m/sqrt(m)]
  double rotation = 0.0;     ///< standard deviation per square root of radian turned [rad/sqrt(rad)]
};

/// A TurtleBot on a Kobuki base.
struct RobotConfig {
  double radius = 0.18;  ///< [m]: 0.36 m across
  double mass = 6.3;     ///< [kg], a TurtleBot 2 with its Kinect
  DriveLimits drive;
  BumperConfig bumpers;
  DepthConfig depth;
  OdometryNoise odometry;
  Pose2 start;  ///< where the robot is at the start of the run (its dock)
};

/// The first thing wrong with a robot: its size, drive limits, bumpers, noise, depth sensor, start.
ConfigProblem find_problem(const RobotConfig& config);

}  // namespace groundhog::sim
