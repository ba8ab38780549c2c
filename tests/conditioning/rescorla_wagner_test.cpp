#include <gtest/gtest.h>

#include <groundhog/conditioning/rescorla_wagner.h>

namespace groundhog::conditioning {
namespace {

// beta = 0.3 from V = 0 with lambda = 100 gives 30, 51, 65.7, 75.99 (4.3): two trials lift V above 40.
TEST(RescorlaWagner, AcquisitionWithBeta03) {
  const double expected[] = {30.0, 51.0, 65.7, 75.99, 83.193};
  double v = 0.0;
  for (double e : expected) {
    v = rescorla_wagner(v, 1.0, 0.3, 100.0);
    EXPECT_NEAR(v, e, 1e-9);
  }
}

// beta = 0.4 ("I am in danger") lifts V to 40, then 64: one trial is enough.
TEST(RescorlaWagner, AcquisitionWithBeta04) {
  const double first = rescorla_wagner(0.0, 1.0, 0.4, 100.0);
  EXPECT_NEAR(first, 40.0, 1e-12);
  EXPECT_NEAR(rescorla_wagner(first, 1.0, 0.4, 100.0), 64.0, 1e-12);
}

// Each extinction trial (lambda = 0) multiplies V by 1 - beta.
TEST(RescorlaWagner, ExtinctionMultipliesByOneMinusBeta) {
  double v = 51.0;
  v = rescorla_wagner(v, 1.0, 0.3, 0.0);
  EXPECT_NEAR(v, 35.7, 1e-12);
  v = rescorla_wagner(v, 1.0, 0.3, 0.0);
  EXPECT_NEAR(v, 24.99, 1e-12);
}

// Alpha scales the step.
TEST(RescorlaWagner, AlphaScalesTheStep) { EXPECT_NEAR(rescorla_wagner(0.0, 0.5, 0.3, 100.0), 15.0, 1e-12); }

// Table 5.1: the robot at (0.91, 0.79, 85.56 deg) with d = 0.25 m puts the bumper events at (0.75, 0.98),
// (0.93, 1.04) and (1.10, 0.95), to the table's two decimals.
TEST(EventPosition, MatchesTable51) {
  const ConditioningConfig config;
  const Pose2 robot(0.91, 0.79, deg_to_rad(85.56));
  const Eigen::Vector2d left = event_position(robot, EventType::kHitLeft, config);
  const Eigen::Vector2d front = event_position(robot, EventType::kHitFront, config);
  const Eigen::Vector2d right = event_position(robot, EventType::kHitRight, config);
  EXPECT_NEAR(left.x(), 0.75, 0.005);
  EXPECT_NEAR(left.y(), 0.98, 0.005);
  EXPECT_NEAR(front.x(), 0.93, 0.005);
  EXPECT_NEAR(front.y(), 1.04, 0.005);
  EXPECT_NEAR(right.x(), 1.10, 0.005);
  EXPECT_NEAR(right.y(), 0.95, 0.005);
}

// Danger, approach and approached lie straight ahead (Table 4.1), at the event distance.
TEST(EventPosition, NonBumperEventsLieAhead) {
  const ConditioningConfig config;
  const Pose2 robot(1.0, 2.0, deg_to_rad(90.0));
  for (EventType type : {EventType::kDanger, EventType::kApproach, EventType::kApproached}) {
    const Eigen::Vector2d p = event_position(robot, type, config);
    EXPECT_NEAR(p.x(), 1.0, 1e-12);
    EXPECT_NEAR(p.y(), 2.25, 1e-12);
  }
}

}  // namespace
}  // namespace groundhog::conditioning
