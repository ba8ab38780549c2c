#include <vector>

#include <gtest/gtest.h>

#include <groundhog/conditioning/compound_model.h>

#include "model_test_support.h"

namespace groundhog::conditioning {
namespace {

using testing::at;
using testing::RecordingListener;

constexpr Cue kPlace{CueKind::kPlace, 0};

// The saliences and rates the hand-worked numbers use, whatever the defaults.
CompoundConfig saliences(double place, double hour, double weekday_hour = 0.0, double forget_below = 1.0) {
  CompoundConfig c;
  c.alpha_place = place;
  c.alpha_hour = hour;
  c.alpha_weekday_hour = weekday_hour;
  c.beta_absent = 0.3;
  c.forget_below = forget_below;
  return c;
}
Cue hour_cue(int hour) { return {CueKind::kHour, hour}; }

// A 10 x 10 grid of 0.40 m cells, the thesis's rates (beta 0.3 hits, 0.4 danger; lambda 100 and 0) and the
// compound's saliences as given.
class CompoundModelTest : public ::testing::Test {
 protected:
  void make(const CompoundConfig& compound) {
    model_.emplace(compound, ConditioningConfig{}, Grid({0.0, 0.0}, 0.4, 10, 10));
    model_->set_listener(&listener_);
  }
  CompoundModel& model() { return *model_; }

  void hit(const WeekTime& when, EventType type = EventType::kHitFront) {
    model_->on_event({type, cell_, when, Pose2(1.0, 1.0, 0.0), {1.2, 1.4}, when});
  }
  void pass(const WeekTime& when) { model_->on_pass({cell_, when, Pose2(1.0, 1.4, 0.0)}); }
  // The cell's cost in the map of a moment; 0 when not listed.
  double cost(const WeekTime& when) {
    for (const CostCell& c : model_->cost_map(when).cells) {
      if (c.cell == cell_) return c.v;
    }
    return 0.0;
  }

  const CellIndex cell_{2, 3};
  std::optional<CompoundModel> model_;
  RecordingListener listener_;

  void SetUp() override { make(saliences(1.0, 1.0)); }
};

// With alpha_place = alpha_hour = 1 and beta 0.3, a hit moves both cues by 0.3 (100 - 0) = 30: each 30, the
// sum 60. A second hit moves each by 0.3 (100 - 60) = 12: each 42, the sum 84.
TEST_F(CompoundModelTest, HitsRaiseEveryPresentCueByTheCompoundsError) {
  hit(at(Weekday::kMonday, 12));
  EXPECT_DOUBLE_EQ(model().v(kPlace, cell_), 30.0);
  EXPECT_DOUBLE_EQ(model().v(hour_cue(12), cell_), 30.0);
  EXPECT_DOUBLE_EQ(cost(at(Weekday::kMonday, 12)), 60.0);
  hit(at(Weekday::kMonday, 12, 5));
  EXPECT_DOUBLE_EQ(model().v(kPlace, cell_), 42.0);
  EXPECT_DOUBLE_EQ(model().v(hour_cue(12), cell_), 42.0);
  EXPECT_DOUBLE_EQ(cost(at(Weekday::kMonday, 12)), 84.0);
  EXPECT_EQ(model().stored_count(), 2u);
}

// One row a cue changed: the place cue's without an hour, the hour cue's with it.
TEST_F(CompoundModelTest, ReportsARowPerCue) {
  hit(at(Weekday::kMonday, 12));
  ASSERT_EQ(listener_.updates.size(), 2u);
  const Update& place = listener_.updates[0];
  EXPECT_EQ(place.kind, UpdateKind::kIncrease);
  EXPECT_FALSE(place.hour.has_value());
  EXPECT_FALSE(place.weekday.has_value());
  EXPECT_EQ(place.event, EventType::kHitFront);
  EXPECT_DOUBLE_EQ(place.v_before, 0.0);
  EXPECT_DOUBLE_EQ(place.v_after, 30.0);
  EXPECT_EQ(place.cell, cell_);
  const Update& hour = listener_.updates[1];
  EXPECT_EQ(hour.hour, 12);
  EXPECT_FALSE(hour.weekday.has_value());
  EXPECT_DOUBLE_EQ(hour.v_after, 30.0);
  EXPECT_EQ(hour.map_key, 12);
}

// The place cue is present at every hour: a danger at 08:00 (each cue 0.4 x 100 = 40) makes the cell cost 40
// at 09:00, where no hour cue was learned, and 80 at 08:00.
TEST_F(CompoundModelTest, ThePlaceCarriesToEveryHour) {
  hit(at(Weekday::kMonday, 8), EventType::kDanger);
  EXPECT_DOUBLE_EQ(cost(at(Weekday::kMonday, 8)), 80.0);
  EXPECT_DOUBLE_EQ(cost(at(Weekday::kMonday, 9)), 40.0);
  EXPECT_DOUBLE_EQ(cost(at(Weekday::kThursday, 17)), 40.0);
}

// After the two hits (42 and 42, sum 84) a pass moves each cue by 0.3 (0 - 84) = -25.2: each 16.8, the sum
// 33.6; two decrease rows without an event.
TEST_F(CompoundModelTest, APassLowersEveryPresentCue) {
  hit(at(Weekday::kMonday, 12));
  hit(at(Weekday::kMonday, 12, 5));
  listener_.updates.clear();
  pass(at(Weekday::kMonday, 12, 9));
  EXPECT_NEAR(model().v(kPlace, cell_), 16.8, 1e-12);
  EXPECT_NEAR(model().v(hour_cue(12), cell_), 16.8, 1e-12);
  ASSERT_EQ(listener_.updates.size(), 2u);
  for (const Update& u : listener_.updates) {
    EXPECT_EQ(u.kind, UpdateKind::kDecrease);
    EXPECT_FALSE(u.event.has_value());
    EXPECT_DOUBLE_EQ(u.v_before, 42.0);
  }
}

// A place dangerous at noon and safe at 10:00: a hit at 12:00 (place 30, 12:00 cue 30), then a pass at 10:00,
// whose compound predicts 30 (the place alone): each present cue moves by 0.3 (0 - 30) = -9, the place to 21
// and the 10:00 cue to -9, a conditioned inhibitor. The cell costs 21 - 9 = 12 at 10:00 and 21 + 30 = 51 at
// noon. A second pass at 10:00 moves each by 0.3 (0 - 12) = -3.6: the place 17.4, the 10:00 cue -12.6.
TEST_F(CompoundModelTest, ASafeHourBecomesAnInhibitor) {
  hit(at(Weekday::kMonday, 12));
  listener_.updates.clear();
  pass(at(Weekday::kTuesday, 10));
  EXPECT_DOUBLE_EQ(model().v(kPlace, cell_), 21.0);
  EXPECT_DOUBLE_EQ(model().v(hour_cue(10), cell_), -9.0);
  EXPECT_DOUBLE_EQ(cost(at(Weekday::kTuesday, 10)), 12.0);
  EXPECT_DOUBLE_EQ(cost(at(Weekday::kTuesday, 12)), 51.0);
  ASSERT_EQ(listener_.updates.size(), 2u);
  EXPECT_EQ(listener_.updates[1].hour, 10);
  EXPECT_DOUBLE_EQ(listener_.updates[1].v_before, 0.0);
  EXPECT_DOUBLE_EQ(listener_.updates[1].v_after, -9.0);
  pass(at(Weekday::kTuesday, 10, 30));
  EXPECT_NEAR(model().v(kPlace, cell_), 17.4, 1e-12);
  EXPECT_NEAR(model().v(hour_cue(10), cell_), -12.6, 1e-12);
}

// The cost is the sum clamped to lambda_absent..lambda_present, and a cell whose sum is not above 0 is not
// listed: place 10 with a 10:00 cue of -30 sums to -20 at 10:00 (not listed) and costs 10 at 11:00.
TEST_F(CompoundModelTest, TheCostIsTheSumClamped) {
  model().set(kPlace, cell_, 10.0);
  model().set(hour_cue(10), cell_, -30.0);
  EXPECT_TRUE(model().cost_map(at(Weekday::kMonday, 10)).empty());
  EXPECT_DOUBLE_EQ(cost(at(Weekday::kMonday, 11)), 10.0);
  model().set(hour_cue(11), cell_, 95.0);
  EXPECT_DOUBLE_EQ(cost(at(Weekday::kMonday, 11)), 100.0);
}

// Three cues at salience 1 and danger's beta 0.4 overshoot: a danger moves each by 40, the sum to 120 (cost
// 100); a second moves each by 0.4 (100 - 120) = -8, to 32, the sum 96: decrease rows of the danger.
TEST_F(CompoundModelTest, ThreeCuesOvershootAndComeBack) {
  make(saliences(1.0, 1.0, 1.0));
  hit(at(Weekday::kMonday, 8), EventType::kDanger);
  EXPECT_DOUBLE_EQ(cost(at(Weekday::kMonday, 8)), 100.0);
  listener_.updates.clear();
  hit(at(Weekday::kMonday, 8, 1), EventType::kDanger);
  ASSERT_EQ(listener_.updates.size(), 3u);
  for (const Update& u : listener_.updates) {
    EXPECT_EQ(u.kind, UpdateKind::kDecrease);
    EXPECT_EQ(u.event, EventType::kDanger);
    EXPECT_DOUBLE_EQ(u.v_after, 32.0);
  }
  EXPECT_DOUBLE_EQ(cost(at(Weekday::kMonday, 8)), 96.0);
}

// With the weekday-and-hour cue on, a hit on Monday at 12:00 moves three cues by 30 (sum 90); on Tuesday at
// 12:00 the cell costs the place and the 12:00 cue, 60. Its row names the weekday, and maps and keys differ
// by weekday.
TEST_F(CompoundModelTest, TheWeekdayCueTellsWeekdaysApart) {
  make(saliences(1.0, 1.0, 1.0));
  hit(at(Weekday::kMonday, 12));
  EXPECT_DOUBLE_EQ(cost(at(Weekday::kMonday, 12)), 90.0);
  EXPECT_DOUBLE_EQ(cost(at(Weekday::kTuesday, 12)), 60.0);
  ASSERT_EQ(listener_.updates.size(), 3u);
  EXPECT_EQ(listener_.updates[2].weekday, Weekday::kMonday);
  EXPECT_EQ(listener_.updates[2].hour, 12);
  EXPECT_EQ(model().cost_map(at(Weekday::kTuesday, 12)).weekday, Weekday::kTuesday);
  EXPECT_NE(model().map_key(at(Weekday::kMonday, 12)), model().map_key(at(Weekday::kTuesday, 12)));
}

// The map's key is the hour of the day when the hour cue is on, one for all hours when the place is alone.
TEST_F(CompoundModelTest, KeysFollowThePresentCues) {
  EXPECT_EQ(model().map_key(at(Weekday::kMonday, 12)), model().map_key(at(Weekday::kFriday, 12, 600)));
  EXPECT_NE(model().map_key(at(Weekday::kMonday, 12)), model().map_key(at(Weekday::kMonday, 13)));
  make(saliences(1.0, 0.0));
  EXPECT_EQ(model().map_key(at(Weekday::kMonday, 8)), model().map_key(at(Weekday::kWednesday, 17)));
}

// forget_below 10: a hit (30 and 30), a pass (each 30 - 0.3 x 60 = 12), a second pass (each 12 - 0.3 x 24 =
// 4.8): both cues fall below 10 and are forgotten, a decrease and an erase row each.
TEST_F(CompoundModelTest, ForgetsACueThatFallsBelowForgetBelow) {
  make(saliences(1.0, 1.0, 0.0, 10.0));
  hit(at(Weekday::kMonday, 12));
  pass(at(Weekday::kMonday, 12, 10));
  EXPECT_DOUBLE_EQ(model().v(kPlace, cell_), 12.0);
  listener_.updates.clear();
  pass(at(Weekday::kMonday, 12, 20));
  EXPECT_EQ(model().stored_count(), 0u);
  ASSERT_EQ(listener_.updates.size(), 4u);
  EXPECT_EQ(listener_.updates[0].kind, UpdateKind::kDecrease);
  EXPECT_NEAR(listener_.updates[0].v_after, 4.8, 1e-12);
  EXPECT_EQ(listener_.updates[1].kind, UpdateKind::kErase);
  EXPECT_NEAR(listener_.updates[1].v_before, 4.8, 1e-12);
  EXPECT_DOUBLE_EQ(listener_.updates[1].v_after, 0.0);
  EXPECT_TRUE(model().cost_map(at(Weekday::kMonday, 12)).empty());
}

// A cue a pass would create below forget_below is not stored: with forget_below 10, a hit at 12:00 then a
// pass at 10:00 moves the place to 21 and would make the 10:00 cue -9; only the place's row is reported.
TEST_F(CompoundModelTest, ACueBornForgottenIsNotStored) {
  make(saliences(1.0, 1.0, 0.0, 10.0));
  hit(at(Weekday::kMonday, 12));
  listener_.updates.clear();
  pass(at(Weekday::kMonday, 10));
  EXPECT_DOUBLE_EQ(model().v(kPlace, cell_), 21.0);
  EXPECT_FALSE(model().find(hour_cue(10), cell_).has_value());
  EXPECT_EQ(listener_.updates.size(), 1u);
  EXPECT_EQ(model().stored_count(), 2u);
}

// A pass through a cell of which nothing is remembered changes nothing.
TEST_F(CompoundModelTest, APassThroughAnUnknownCellDoesNothing) {
  pass(at(Weekday::kMonday, 12));
  EXPECT_EQ(model().stored_count(), 0u);
  EXPECT_TRUE(listener_.updates.empty());
}

// The map says which cues it sums.
TEST_F(CompoundModelTest, TheMapNamesItsCues) {
  EXPECT_EQ(model().cost_map(at(Weekday::kMonday, 8)).what,
            "V of the place + 08:00-09:00 cues (every weekday)");
  make(saliences(1.0, 1.0, 0.5));
  EXPECT_EQ(model().cost_map(at(Weekday::kTuesday, 8)).what,
            "V of the place + 08:00-09:00 + Tue 08:00-09:00 cues");
}

}  // namespace
}  // namespace groundhog::conditioning
