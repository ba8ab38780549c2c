#include <gtest/gtest.h>

#include <groundhog/core/pose2.h>

namespace groundhog {
namespace {

// Angles wrap into (-pi, pi], with pi itself kept as pi.
TEST(WrapAngle, WrapsIntoHalfOpenRange) {
  EXPECT_NEAR(wrap_angle(3 * kPi / 2), -kPi / 2, 1e-12);
  EXPECT_NEAR(wrap_angle(-3 * kPi / 2), kPi / 2, 1e-12);
  EXPECT_DOUBLE_EQ(wrap_angle(kPi), kPi);
  EXPECT_DOUBLE_EQ(wrap_angle(-kPi), kPi);
  EXPECT_NEAR(wrap_angle(0.25 + 4 * kPi), 0.25, 1e-12);
}

// Degrees convert to radians and back.
TEST(Angles, ConvertDegrees) {
  EXPECT_DOUBLE_EQ(deg_to_rad(180.0), kPi);
  EXPECT_DOUBLE_EQ(rad_to_deg(kPi / 4), 45.0);
}

}  // namespace
}  // namespace groundhog
