#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include <groundhog/sim/reflexes.h>

namespace groundhog::sim {
namespace {

using conditioning::Event;
using conditioning::EventType;

constexpr double kFar = std::numeric_limits<double>::infinity();

// Integrates a command for dt, as the drive would.
Pose2 advance(const Pose2& p, const DriveCommand& c, double dt) {
  return Pose2(p.x() + c.v * std::cos(p.theta) * dt, p.y() + c.v * std::sin(p.theta) * dt,
               wrap_angle(p.theta + c.omega * dt));
}

// The robot at the origin facing +x meets `type`; the reflex drives it, for at most 10 s, until it ends.
// Returns where it stopped.
Pose2 react_and_drive(Reflexes& reflexes, EventType type, bool left_is_freer = true) {
  Pose2 pose(0, 0, 0);
  const Event event{type, pose, {}};
  reflexes.react(std::span(&event, 1), pose, 0.0, left_is_freer);
  EXPECT_TRUE(reflexes.active());
  for (double t = 0.0; reflexes.active() && t < 10.0; t += 1.0 / 60.0)
    pose = advance(pose, reflexes.command({0.5, 0.0}, pose, t, kFar), 1.0 / 60.0);
  return pose;
}

// With a turn angle, after a left hit the robot backs off 0.15 m, then turns right (away from the hit).
TEST(Reflexes, LeftHitBacksOffThenTurnsRight) {
  ReflexConfig config;
  config.turn_angle = deg_to_rad(45.0);
  Reflexes reflexes(config);
  const Pose2 pose = react_and_drive(reflexes, EventType::kHitLeft);
  EXPECT_NEAR(pose.x(), -0.15, 0.01);
  EXPECT_NEAR(pose.theta, -deg_to_rad(45), 0.03);
  EXPECT_TRUE(reflexes.take_finished());
  EXPECT_FALSE(reflexes.take_finished());
}

// After a front hit the robot turns towards the side the depth scan saw freer: left when the left is.
TEST(Reflexes, FrontHitTurnsTowardsTheFreerSide) {
  ReflexConfig config;
  config.turn_angle = deg_to_rad(45.0);
  for (const bool left_is_freer : {true, false}) {
    Reflexes reflexes(config);
    const Pose2 pose = react_and_drive(reflexes, EventType::kHitFront, left_is_freer);
    EXPECT_NEAR(pose.theta, (left_is_freer ? 1.0 : -1.0) * deg_to_rad(45), 0.03) << left_is_freer;
  }
}

// A reflex that cannot finish (the robot held where it is, backing into something) gives up after its 5 s
// timeout, and the planner is told to plan again.
TEST(Reflexes, GivesUpAfterItsTimeout) {
  Reflexes reflexes;
  const Pose2 held(0, 0, 0);
  const Event hit{EventType::kHitRight, held, {}};
  reflexes.react(std::span(&hit, 1), held, 0.0, true);
  double t = 0.0;
  while (reflexes.active() && t < 10.0) {
    reflexes.command({0.5, 0.0}, held, t, kFar);  // it never moves
    t += 1.0 / 60.0;
  }
  EXPECT_FALSE(reflexes.active());
  EXPECT_NEAR(t, 5.0, 0.05);
  EXPECT_TRUE(reflexes.take_finished());
}

// By default a bump only backs off, as the thesis's reflex does ("the robot moves back", 4.1).
TEST(Reflexes, BumpByDefaultOnlyBacksOff) {
  Reflexes reflexes;
  const Pose2 pose = react_and_drive(reflexes, EventType::kHitRight);
  EXPECT_NEAR(pose.x(), -0.15, 0.01);
  EXPECT_DOUBLE_EQ(pose.theta, 0.0);
  EXPECT_TRUE(reflexes.take_finished());
}

// After a wheel drop the robot backs off and does not turn, even with a turn angle for bumps.
TEST(Reflexes, DangerBacksOffWithoutTurning) {
  ReflexConfig config;
  config.turn_angle = deg_to_rad(45.0);
  Reflexes reflexes(config);
  const Pose2 pose = react_and_drive(reflexes, EventType::kDanger);
  EXPECT_NEAR(pose.x(), -0.25, 0.01);
  EXPECT_DOUBLE_EQ(pose.theta, 0.0);
}

// Near an obstacle the wanted speed is cut down towards creep speed; far away it passes unchanged.
TEST(Reflexes, SlowsDownNearSomethingAhead) {
  Reflexes reflexes;
  const Pose2 pose;
  EXPECT_DOUBLE_EQ(reflexes.command({0.6, 0.2}, pose, 0.0, kFar).v, 0.6);
  const double mid = reflexes.command({0.6, 0.2}, pose, 0.0, 0.625).v;
  EXPECT_NEAR(mid, 0.1 + 0.5 * 0.5, 1e-9);
  EXPECT_DOUBLE_EQ(reflexes.command({0.6, 0.2}, pose, 0.0, 0.3).v, 0.1);
  // Nearer than the sensor can see: keep creeping.
  EXPECT_DOUBLE_EQ(reflexes.command({0.6, 0.2}, pose, 0.0, std::numeric_limits<double>::quiet_NaN()).v, 0.1);
}

// Approach events start no reflex.
TEST(Reflexes, ApproachStartsNoReflex) {
  Reflexes reflexes;
  const Event approach{EventType::kApproach, Pose2(), {}};
  reflexes.react(std::span(&approach, 1), Pose2(), 0.0, true);
  EXPECT_FALSE(reflexes.active());
}

}  // namespace
}  // namespace groundhog::sim
