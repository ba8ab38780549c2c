// The thesis's limit (c) through the conditioning unit, model by model: a hazard the robot's centre has
// entered before it is hit (a box in a door), ten trials in a row.
#include <cmath>
#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include <groundhog/conditioning/conditioning_unit.h>
#include <groundhog/conditioning/models.h>

namespace groundhog::conditioning {
namespace {

const Grid kGrid({0.0, 0.0}, 0.4, 10, 10);
const CellIndex kHazard{2, 3};
// Facing north at (1.0, 1.25), in cell (2, 3): a front event 0.25 m ahead, at (1.0, 1.5), is in the same
// cell.
const Pose2 kInHazard{1.0, 1.25, deg_to_rad(90.0)};
const Pose2 kAway{1.0, 0.5, deg_to_rad(90.0)};  // cell (2, 1)

// The hazard cell's cost after ten trials, each: away, enter the cell, hit there a second later, back away.
// Every trial is within one hour, seconds apart.
double after_ten_trials(ModelKind kind, PassTiming pass) {
  LearningConfig learning;
  learning.model = kind;
  learning.pass = pass;
  learning.fremen.order = 0;
  ConditioningUnit unit(ConditioningConfig{}, pass, make_model(learning, ConditioningConfig{}, kGrid));
  const WeekTime start{0, Weekday::kMonday, 12 * kSecondsPerHour};
  for (int trial = 0; trial < 10; ++trial) {
    WeekTime now = start;
    now.second_of_day += 10.0 * trial;
    const auto tick = [&](double dt, const Pose2& robot, bool hit) {
      WeekTime t = now;
      t.second_of_day += dt;
      std::vector<Event> events;
      if (hit) events.push_back({EventType::kHitFront, robot, t});
      unit.tick({t, robot, events});
    };
    tick(0.0, kAway, false);
    tick(1.0, kInHazard, false);
    tick(2.0, kInHazard, true);
    tick(3.0, kAway, false);
  }
  const CostMap map = unit.model().cost_map({0, Weekday::kMonday, 12 * kSecondsPerHour + 100.0});
  for (const CostCell& c : map.cells) {
    if (c.cell == kHazard) return c.v;
  }
  return 0.0;
}

// The thesis's rule on entering: a decrease for each of two entries (x 0.49) and +30 a trial, towards
// 30 / (1 - 0.49 x 0.7) = 45.66; on leaving 100 (1 - 0.7^10) = 97.18.
TEST(ModelLimits, ThesisRuleHasACeilingOnEntering) {
  EXPECT_NEAR(after_ten_trials(ModelKind::kRescorlaWagner, PassTiming::kEnter), 45.66, 0.05);
  EXPECT_NEAR(after_ten_trials(ModelKind::kRescorlaWagner, PassTiming::kLeave), 97.18, 0.01);
}

// decay ignores passes: 100 (1 - 0.7^10) = 97.18 less what 90 s of decay with tau = 2 days take (0.02);
// permanent is 100 at once.
TEST(ModelLimits, DecayAndPermanentLiftTheCeiling) {
  EXPECT_NEAR(after_ten_trials(ModelKind::kDecay, PassTiming::kEnter), 97.18, 0.03);
  EXPECT_DOUBLE_EQ(after_ten_trials(ModelKind::kPermanent, PassTiming::kEnter), 100.0);
}

// frequency on entering: the first pass finds nothing stored, then 9 passes and 10 events, 10 / (10 + 9 + 1)
// = 1/2; on leaving no pass counts, 10 / 11 = 90.91.
TEST(ModelLimits, FrequencyTendsToAHalfOnEntering) {
  EXPECT_DOUBLE_EQ(after_ten_trials(ModelKind::kFrequency, PassTiming::kEnter), 50.0);
  EXPECT_NEAR(after_ten_trials(ModelKind::kFrequency, PassTiming::kLeave), 1000.0 / 11.0, 1e-9);
}

// fremen (order 0, its mean) on entering: 10 events of 19 observations, 52.63; on leaving 10 of 10, 100.
TEST(ModelLimits, FremenTendsToAHalfOnEntering) {
  EXPECT_NEAR(after_ten_trials(ModelKind::kFremen, PassTiming::kEnter), 1000.0 / 19.0, 1e-9);
  EXPECT_NEAR(after_ten_trials(ModelKind::kFremen, PassTiming::kLeave), 100.0, 1e-9);
}

// rw_compound on entering: one extinction a pass (x 0.7 of the sum, the saliences adding to 1) and +30 a
// trial, towards 30 / (1 - 0.7 x 0.7) = 58.82, 58.78 after ten; on leaving as the thesis's, 97.18.
TEST(ModelLimits, CompoundRaisesTheCeilingOnEntering) {
  EXPECT_NEAR(after_ten_trials(ModelKind::kCompound, PassTiming::kEnter),
              30.0 / 0.51 * (1.0 - std::pow(0.49, 10)), 1e-9);
  EXPECT_NEAR(after_ten_trials(ModelKind::kCompound, PassTiming::kLeave), 100.0 * (1.0 - std::pow(0.7, 10)),
              1e-9);
}

// pearce_hall on entering keeps a ceiling too. Trial by trial, with S 0.5, gamma 0.5, alpha 1 at first:
// the hit 0 -> 50 (alpha stays 1); the pass 50 -> 25 (alpha 0.75), the hit 25 -> 53.125 (alpha 0.75); ...
// after ten trials V = 58.2936 with alpha 0.5869, tending to 58.6. On leaving it climbs past 90.
TEST(ModelLimits, PearceHallHasACeilingOnEntering) {
  EXPECT_NEAR(after_ten_trials(ModelKind::kPearceHall, PassTiming::kEnter), 58.29359, 1e-5);
  EXPECT_GT(after_ten_trials(ModelKind::kPearceHall, PassTiming::kLeave), 90.0);
}

}  // namespace
}  // namespace groundhog::conditioning
