#include <limits>

#include <gtest/gtest.h>

#include <groundhog/conditioning/conditioning_config.h>

namespace groundhog::conditioning {
namespace {

// The defaults are the thesis's and are sound.
TEST(ConditioningConfig, DefaultsAreTheThesis) {
  const ConditioningConfig config;
  EXPECT_FALSE(find_problem(config)) << find_problem(config).message();
  EXPECT_EQ(config.alpha, 1.0);
  EXPECT_EQ(config.lambda_present, 100.0);
  EXPECT_EQ(config.lambda_absent, 0.0);
  EXPECT_EQ(config.beta_of(EventType::kHitLeft), 0.3);
  EXPECT_EQ(config.beta_of(EventType::kApproached), 0.3);
  EXPECT_EQ(config.beta_of(EventType::kDanger), 0.4);
  EXPECT_EQ(config.event_distance, 0.25);
  EXPECT_EQ(config.erase_below, 10.0);
  EXPECT_EQ(config.max_entries_per_type, 2);
  EXPECT_DOUBLE_EQ(rad_to_deg(config.angle_of(EventType::kHitLeft)), 45.0);
  EXPECT_DOUBLE_EQ(rad_to_deg(config.angle_of(EventType::kHitRight)), -45.0);
}

// Out-of-range values are named.
TEST(ConditioningConfig, NamesTheBadValue) {
  ConditioningConfig config;
  config.beta[index_of(EventType::kDanger)] = 1.5;
  EXPECT_EQ(find_problem(config).message(), "beta.danger: must be in (0, 1], not 1.5");
  config = {};
  config.alpha = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(find_problem(config).message(), "alpha: must be in (0, 1], not nan");
  config = {};
  config.max_entries_per_type = 3;
  EXPECT_EQ(find_problem(config).message(), "max_entries_per_type: must be in 1..2, not 3");
  config = {};
  config.lambda_present = 150.0;
  EXPECT_EQ(find_problem(config).message(), "lambda_present: must be in [0, 100], not 150");
}

}  // namespace
}  // namespace groundhog::conditioning
