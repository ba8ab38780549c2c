#include <optional>
#include <vector>

#include <gtest/gtest.h>

#include <groundhog/conditioning/pearce_hall_model.h>

#include "model_test_support.h"

namespace groundhog::conditioning {
namespace {

using testing::at;
using testing::RecordingListener;

// A 10 x 10 grid of 0.40 m cells, lambda 100 and 0, erase_below 10, S = 0.5, gamma = 0.5, a first alpha of 1.
class PearceHallModelTest : public ::testing::Test {
 protected:
  void SetUp() override { make(LayerKeying::kHourOfDay); }
  void make(LayerKeying keying) {
    PearceHallConfig ph;
    ph.salience = 0.5;
    ph.gamma = 0.5;
    ph.initial_alpha = 1.0;
    ConditioningConfig config;
    config.keying = keying;
    model_.emplace(ph, config, Grid({0.0, 0.0}, 0.4, 10, 10));
    model_->set_listener(&listener_);
  }
  PearceHallModel& model() { return *model_; }

  void hit(const WeekTime& when, EventType type = EventType::kHitFront) {
    model_->on_event({type, cell_, when, Pose2(1.0, 1.0, 0.0), {1.2, 1.4}, when});
  }
  void pass(const WeekTime& when) { model_->on_pass({cell_, when, Pose2(1.0, 1.4, 0.0)}); }
  const AssociativeCue& cue(int layer = 12) {
    const AssociativeCue* c = model_->find(layer, cell_);
    EXPECT_NE(c, nullptr);
    static const AssociativeCue none;
    return c != nullptr ? *c : none;
  }

  const CellIndex cell_{2, 3};
  std::optional<PearceHallModel> model_;
  RecordingListener listener_;
};

// A first hit: V = 0 + 0.5 x 1 x (100 - 0) = 50, alpha = 0.5 x |100 - 0| / 100 + 0.5 x 1 = 1. A second:
// V = 50 + 0.5 x 1 x 50 = 75, alpha = 0.5 x 0.5 + 0.5 x 1 = 0.75. A third: V = 75 + 0.5 x 0.75 x 25 = 84.375,
// alpha = 0.5 x 0.25 + 0.5 x 0.75 = 0.5: as V nears lambda the surprise, and with it the rate, falls.
TEST_F(PearceHallModelTest, HitsRaiseVAtTheRateOfTheLastSurprise) {
  hit(at(Weekday::kMonday, 12));
  EXPECT_DOUBLE_EQ(cue().v, 50.0);
  EXPECT_DOUBLE_EQ(cue().alpha, 1.0);
  hit(at(Weekday::kMonday, 12, 5));
  EXPECT_DOUBLE_EQ(cue().v, 75.0);
  EXPECT_DOUBLE_EQ(cue().alpha, 0.75);
  hit(at(Weekday::kMonday, 12, 9));
  EXPECT_DOUBLE_EQ(cue().v, 84.375);
  EXPECT_DOUBLE_EQ(cue().alpha, 0.5);
  ASSERT_EQ(listener_.updates.size(), 3u);
  EXPECT_EQ(listener_.updates[2].kind, UpdateKind::kIncrease);
  EXPECT_EQ(listener_.updates[2].hour, 12);
  EXPECT_FALSE(listener_.updates[2].weekday.has_value());
  EXPECT_DOUBLE_EQ(listener_.updates[2].v_before, 75.0);
}

// After two hits (V 75, alpha 0.75) a pass: V = 75 - 0.5 x 0.75 x 75 = 46.875, alpha = 0.5 x 0.75 + 0.5 x
// 0.75 = 0.75; one decrease row, without an event.
TEST_F(PearceHallModelTest, APassIsOneTrialWithoutTheUs) {
  hit(at(Weekday::kMonday, 12));
  hit(at(Weekday::kMonday, 12, 5));
  listener_.updates.clear();
  pass(at(Weekday::kTuesday, 12));
  EXPECT_DOUBLE_EQ(cue().v, 46.875);
  EXPECT_DOUBLE_EQ(cue().alpha, 0.75);
  ASSERT_EQ(listener_.updates.size(), 1u);
  EXPECT_EQ(listener_.updates[0].kind, UpdateKind::kDecrease);
  EXPECT_FALSE(listener_.updates[0].event.has_value());
  EXPECT_DOUBLE_EQ(listener_.updates[0].v_before, 75.0);
}

// A cue learned to the end (V 100, alpha 0) whose hazard is gone: the first pass changes no V but the
// surprise lifts alpha to 0.5 x 1 + 0 = 0.5; the second lowers V by 0.5 x 0.5 x 100 = 25 to 75 (alpha 0.5 x 1
// + 0.25 = 0.75), the third by 0.5 x 0.75 x 75 = 28.125 to 46.875: a changed schedule speeds learning up.
TEST_F(PearceHallModelTest, SurpriseSpeedsRelearningUp) {
  model().set(12, cell_, {100.0, 0.0});
  pass(at(Weekday::kMonday, 12));
  EXPECT_DOUBLE_EQ(cue().v, 100.0);
  EXPECT_DOUBLE_EQ(cue().alpha, 0.5);
  pass(at(Weekday::kMonday, 12, 10));
  EXPECT_DOUBLE_EQ(cue().v, 75.0);
  EXPECT_DOUBLE_EQ(cue().alpha, 0.75);
  pass(at(Weekday::kMonday, 12, 20));
  EXPECT_DOUBLE_EQ(cue().v, 46.875);
}

// A hit (V 50, alpha 1), then passes: 25 (alpha 0.75), 15.625 (alpha 0.5), 11.71875 (alpha 0.328125) and
// 11.71875 x (1 - 0.5 x 0.328125) = 9.796142578125 < erase_below 10: the cue and its alpha are forgotten.
TEST_F(PearceHallModelTest, APassBelowEraseBelowForgetsTheCue) {
  hit(at(Weekday::kMonday, 12));
  for (int k = 1; k <= 3; ++k) pass(at(Weekday::kMonday, 12, 10.0 * k));
  EXPECT_DOUBLE_EQ(cue().v, 11.71875);
  EXPECT_DOUBLE_EQ(cue().alpha, 0.328125);
  listener_.updates.clear();
  pass(at(Weekday::kMonday, 12, 40));
  EXPECT_EQ(model().find(12, cell_), nullptr);
  ASSERT_EQ(listener_.updates.size(), 2u);
  EXPECT_DOUBLE_EQ(listener_.updates[0].v_after, 9.796142578125);
  EXPECT_EQ(listener_.updates[1].kind, UpdateKind::kErase);
  EXPECT_DOUBLE_EQ(listener_.updates[1].v_before, 9.796142578125);
  EXPECT_DOUBLE_EQ(listener_.updates[1].v_after, 0.0);
  // Met again, the cue starts afresh: V 50, alpha 1.
  hit(at(Weekday::kMonday, 12, 50));
  EXPECT_DOUBLE_EQ(cue().v, 50.0);
}

// A pass through a cell not remembered at this hour changes nothing; the cost is V of the moment's layer.
TEST_F(PearceHallModelTest, OnlyTheMomentsLayerCounts) {
  hit(at(Weekday::kMonday, 12));
  pass(at(Weekday::kMonday, 13));
  EXPECT_EQ(model().stored_count(), 1u);
  EXPECT_EQ(listener_.updates.size(), 1u);
  const CostMap noon = model().cost_map(at(Weekday::kFriday, 12, 100));
  ASSERT_EQ(noon.cells.size(), 1u);
  EXPECT_EQ(noon.cells[0].cell, cell_);
  EXPECT_DOUBLE_EQ(noon.cells[0].v, 50.0);
  EXPECT_EQ(noon.what, "V of layer 12 (12:00-13:00, every weekday)");
  EXPECT_TRUE(model().cost_map(at(Weekday::kMonday, 13)).empty());
  EXPECT_EQ(model().map_key(at(Weekday::kMonday, 12)), model().map_key(at(Weekday::kFriday, 12)));
}

// Under weekday keying Monday's noon is not Tuesday's, and the rows name the weekday.
TEST_F(PearceHallModelTest, WeekdayKeyingTellsWeekdaysApart) {
  make(LayerKeying::kWeekdayHour);
  hit(at(Weekday::kMonday, 12));
  ASSERT_EQ(listener_.updates.size(), 1u);
  EXPECT_EQ(listener_.updates[0].weekday, Weekday::kMonday);
  EXPECT_EQ(listener_.updates[0].hour, 12);
  EXPECT_FALSE(model().cost_map(at(Weekday::kMonday, 12)).empty());
  EXPECT_TRUE(model().cost_map(at(Weekday::kTuesday, 12)).empty());
  EXPECT_EQ(model().cost_map(at(Weekday::kTuesday, 12)).weekday, Weekday::kTuesday);
}

}  // namespace
}  // namespace groundhog::conditioning
