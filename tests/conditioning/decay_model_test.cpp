#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include <groundhog/conditioning/decay_model.h>
#include <groundhog/conditioning/models.h>

#include "model_test_support.h"

namespace groundhog::conditioning {
namespace {

using testing::on_day;
using testing::RecordingListener;

const Grid kGrid({0.0, 0.0}, 0.4, 10, 10);
const CellIndex kCell{2, 3};

ModelEvent hit(const WeekTime& when, CellIndex cell = kCell) {
  return {EventType::kHitFront, cell, when, Pose2{1.0, 1.0, 0.0}, kGrid.center(cell), when};
}

DecayConfig exponential_per_day() { return {DecayShape::kExponential, kSecondsPerDay}; }

// A hit gives 30; with tau = 1 day it is 30 / e = 11.036 a day later.
TEST(DecayModel, FallsExponentiallyWithTime) {
  DecayModel model(ConditioningConfig{}, exponential_per_day(), kGrid);
  model.on_event(hit(on_day(0, 8)));
  EXPECT_DOUBLE_EQ(model.v(kCell, on_day(0, 8)), 30.0);
  EXPECT_NEAR(model.v(kCell, on_day(1, 8)), 30.0 / std::exp(1.0), 1e-12);
  EXPECT_NEAR(model.v(kCell, on_day(1, 8)), 11.036, 1e-3);
}

// Linear with T = 1 day: 100 per day, so a hit of 30 is at 30 - 100 x 6 h / 24 h = 5 after six hours, and
// below erase_below (10) it counts as forgotten: 0.
TEST(DecayModel, FallsLinearlyAndCountsAsForgottenBelowEraseBelow) {
  DecayModel model(ConditioningConfig{}, {DecayShape::kLinear, kSecondsPerDay}, kGrid);
  model.on_event(hit(on_day(0, 8)));
  EXPECT_NEAR(model.value_at(model.traces().begin()->second, 4.8 * kSecondsPerHour + 8 * kSecondsPerHour),
              10.0,
              1e-9);                                                            // 30 - 100 x 4.8 / 24 = 10
  EXPECT_NEAR(model.v(kCell, on_day(0, 12)), 30.0 - 100.0 * 4.0 / 24.0, 1e-9);  // 13.333
  EXPECT_EQ(model.v(kCell, on_day(0, 14)), 0.0);
}

// A second hit raises the decayed value: 30 / e a day later, then 11.036 + 0.3 (100 - 11.036) = 37.725.
TEST(DecayModel, RaisesTheDecayedValue) {
  DecayModel model(ConditioningConfig{}, exponential_per_day(), kGrid);
  RecordingListener listener;
  model.set_listener(&listener);
  model.on_event(hit(on_day(0, 8)));
  model.on_event(hit(on_day(1, 8)));
  const double decayed = 30.0 / std::exp(1.0);
  ASSERT_EQ(listener.updates.size(), 2u);
  EXPECT_NEAR(listener.updates[1].v_before, decayed, 1e-12);
  EXPECT_NEAR(listener.updates[1].v_after, decayed + 0.3 * (100.0 - decayed), 1e-12);
  EXPECT_NEAR(model.v(kCell, on_day(1, 8)), 37.725, 1e-3);
  EXPECT_EQ(listener.updates[1].kind, UpdateKind::kIncrease);
  EXPECT_FALSE(listener.updates[1].hour.has_value());
}

// Two hits in one second count both, as in the thesis: 30 then 51.
TEST(DecayModel, CountsEveryEventOfASecond) {
  DecayModel model(ConditioningConfig{}, exponential_per_day(), kGrid);
  model.on_event(hit(on_day(0, 8)));
  model.on_event(hit(on_day(0, 8)));
  EXPECT_DOUBLE_EQ(model.v(kCell, on_day(0, 8)), 51.0);
}

// Passes change nothing: the value falls with time alone.
TEST(DecayModel, PassesDoNothing) {
  DecayModel model(ConditioningConfig{}, exponential_per_day(), kGrid);
  RecordingListener listener;
  model.set_listener(&listener);
  model.on_event(hit(on_day(0, 8)));
  model.on_pass({kCell, on_day(0, 9), Pose2{}});
  EXPECT_EQ(listener.updates.size(), 1u);
  EXPECT_NEAR(model.v(kCell, on_day(0, 9)), 30.0 * std::exp(-1.0 / 24.0), 1e-12);
}

// A moment before the last update sees V0, no growth backwards.
TEST(DecayModel, NoGrowthBackwards) {
  DecayModel model(ConditioningConfig{}, exponential_per_day(), kGrid);
  model.on_event(hit(on_day(1, 8)));
  EXPECT_DOUBLE_EQ(model.v(kCell, on_day(0, 8)), 30.0);
}

// 30 falls below 10 after tau ln 3 = 26.37 h: the first tick of the next hour (day 1, 11:00) erases it with
// one row, V 30 e^{-27/24} = 9.74 before.
TEST(DecayModel, ForgetsOnceAnHourWithAnEraseRow) {
  DecayModel model(ConditioningConfig{}, exponential_per_day(), kGrid);
  RecordingListener listener;
  model.set_listener(&listener);
  model.on_event(hit(on_day(0, 8)));
  model.on_time(on_day(1, 10));
  model.on_time(on_day(1, 10, 30.0));
  EXPECT_EQ(model.stored_count(), 1u);  // 30 e^{-26/24} = 10.15
  model.on_time(on_day(1, 11));
  EXPECT_EQ(model.stored_count(), 0u);
  ASSERT_EQ(listener.updates.size(), 2u);
  EXPECT_EQ(listener.updates[1].kind, UpdateKind::kErase);
  EXPECT_NEAR(listener.updates[1].v_before, 30.0 * std::exp(-27.0 / 24.0), 1e-12);
  EXPECT_EQ(listener.updates[1].v_after, 0.0);
  EXPECT_EQ(listener.updates[1].map_key, on_day(1, 11).absolute_hour());
}

// A forgotten cell hit again before the hourly sweep is erased first, then raised from 0 to 30.
TEST(DecayModel, AForgottenCellHitAgainStartsFromZero) {
  DecayModel model(ConditioningConfig{}, exponential_per_day(), kGrid);
  RecordingListener listener;
  model.set_listener(&listener);
  model.on_event(hit(on_day(0, 8)));
  model.on_event(hit(on_day(2, 8, 10.0)));
  ASSERT_EQ(listener.updates.size(), 3u);
  EXPECT_EQ(listener.updates[1].kind, UpdateKind::kErase);
  EXPECT_EQ(listener.updates[2].v_before, 0.0);
  EXPECT_DOUBLE_EQ(listener.updates[2].v_after, 30.0);
}

// The cost map lists the cells' values of its moment, row-major, with the absolute hour as its key.
TEST(DecayModel, CostMapIsTheValueOfItsMoment) {
  DecayModel model(ConditioningConfig{}, exponential_per_day(), kGrid);
  model.on_event(hit(on_day(0, 8), {5, 5}));
  model.on_event(hit(on_day(0, 8), {1, 2}));
  const CostMap map = model.cost_map(on_day(0, 20));
  ASSERT_EQ(map.cells.size(), 2u);
  EXPECT_EQ(map.cells[0].cell, (CellIndex{1, 2}));
  EXPECT_NEAR(map.cells[0].v, 30.0 * std::exp(-0.5), 1e-12);  // 18.196
  EXPECT_EQ(map.hour, 20);
  EXPECT_FALSE(map.weekday.has_value());
  EXPECT_NE(model.map_key(on_day(0, 20)), model.map_key(on_day(1, 20)));
}

// An event marks its cell at 100 at every hour, with one increase row; later events there report nothing.
TEST(PermanentModel, MarksACellForGoodWithOneRow) {
  PermanentModel model(ConditioningConfig{}, kGrid);
  RecordingListener listener;
  model.set_listener(&listener);
  model.on_event(hit(on_day(0, 8)));
  model.on_event(hit(on_day(0, 8)));
  model.on_event(hit(on_day(3, 15)));
  ASSERT_EQ(listener.updates.size(), 1u);
  EXPECT_EQ(listener.updates[0].v_before, 0.0);
  EXPECT_EQ(listener.updates[0].v_after, 100.0);
  for (const WeekTime& when : {on_day(0, 3), on_day(4, 23)}) {
    const CostMap map = model.cost_map(when);
    ASSERT_EQ(map.cells.size(), 1u);
    EXPECT_EQ(map.cells[0].v, 100.0);
  }
}

// Passes and time change nothing.
TEST(PermanentModel, PassesAndTimeDoNothing) {
  PermanentModel model(ConditioningConfig{}, kGrid);
  model.on_event(hit(on_day(0, 8)));
  model.on_pass({kCell, on_day(0, 9), Pose2{}});
  model.on_time(on_day(30, 9));
  EXPECT_EQ(model.cost_map(on_day(30, 9)).cells.size(), 1u);
  EXPECT_EQ(model.map_key(on_day(0, 9)), model.map_key(on_day(30, 9)));
}

// The factory builds each model by its kind.
TEST(Models, FactoryBuildsTheCellModels) {
  for (ModelKind kind :
       {ModelKind::kDecay, ModelKind::kPermanent, ModelKind::kFrequency, ModelKind::kFremen}) {
    LearningConfig learning;
    learning.model = kind;
    EXPECT_EQ(make_model(learning, ConditioningConfig{}, kGrid)->kind(), kind);
  }
}

}  // namespace
}  // namespace groundhog::conditioning
