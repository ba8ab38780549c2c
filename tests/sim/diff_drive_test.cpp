#include <gtest/gtest.h>

#include <groundhog/sim/diff_drive.h>

namespace groundhog::sim {
namespace {

// Speed changes are limited by the acceleration limits.
TEST(DiffDrive, LimitsAcceleration) {
  const DiffDrive drive;
  const DriveCommand shaped = drive.shape({0.7, 3.0}, {0.0, 0.0}, 0.1);
  EXPECT_NEAR(shaped.v, 0.1, 1e-12);
  EXPECT_NEAR(shaped.omega, 0.6, 1e-12);
}

// No wheel turns faster than the top speed: a fast arc slows down, keeping its curvature.
TEST(DiffDrive, KeepsWheelsWithinTopSpeed) {
  const DiffDrive drive;
  const DriveCommand shaped = drive.shape({0.7, 2.0}, {0.7, 2.0}, 1.0);
  const Eigen::Vector2d wheels = drive.wheel_speeds(shaped);
  EXPECT_LE(wheels.cwiseAbs().maxCoeff(), 0.7 + 1e-12);
  EXPECT_NEAR(shaped.omega / shaped.v, 2.0 / 0.7, 1e-9);
}

// Wheel speeds follow v -+ omega * separation / 2.
TEST(DiffDrive, WheelSpeeds) {
  const DiffDrive drive;
  const Eigen::Vector2d wheels = drive.wheel_speeds({0.5, 1.0});
  EXPECT_NEAR(wheels.x(), 0.5 - 0.115, 1e-12);
  EXPECT_NEAR(wheels.y(), 0.5 + 0.115, 1e-12);
}

}  // namespace
}  // namespace groundhog::sim
