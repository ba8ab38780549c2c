#include <cmath>
#include <complex>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include <groundhog/conditioning/frequency_model.h>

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
ModelPass pass(const WeekTime& when, CellIndex cell = kCell) { return {cell, when, Pose2{}}; }

// 1 event and 3 passes with Beta(0, 1): (1 + 0) / (1 + 3 + 0 + 1) = 1/5, a cost of 20.
TEST(FrequencyModel, OneEventAndThreePassesGiveAFifth) {
  FrequencyModel model(ConditioningConfig{}, FrequencyConfig{}, kGrid);
  model.on_event(hit(on_day(0, 8)));
  EXPECT_DOUBLE_EQ(model.v(8, kCell), 50.0);  // 1 / 2
  for (int day = 1; day <= 3; ++day) model.on_pass(pass(on_day(day, 8, 60.0)));
  EXPECT_DOUBLE_EQ(model.v(8, kCell), 20.0);
  const CostMap map = model.cost_map(on_day(4, 8));
  ASSERT_EQ(map.cells.size(), 1u);
  EXPECT_DOUBLE_EQ(map.cells[0].v, 20.0);
}

// The prior Beta(1, 1) makes one event (1 + 1) / (1 + 1 + 1) = 2/3: 66.667.
TEST(FrequencyModel, ThePriorWeighsIn) {
  FrequencyModel model(ConditioningConfig{}, FrequencyConfig{1.0, 1.0}, kGrid);
  model.on_event(hit(on_day(0, 8)));
  EXPECT_NEAR(model.v(8, kCell), 200.0 / 3.0, 1e-12);
}

// Three events in one cell at one tick are one event trial with one row: 1/2, not 3/4.
TEST(FrequencyModel, EventsOfOneTickInOneCellAreOneTrial) {
  FrequencyModel model(ConditioningConfig{}, FrequencyConfig{}, kGrid);
  RecordingListener listener;
  model.set_listener(&listener);
  for (int i = 0; i < 3; ++i) model.on_event(hit(on_day(0, 8)));
  model.on_event(hit(on_day(0, 8), {5, 5}));  // another cell at the same tick is its own trial
  model.on_event(hit(on_day(0, 8, 1.0)));     // the next tick is another trial: 2/3
  EXPECT_NEAR(model.v(8, kCell), 200.0 / 3.0, 1e-12);
  EXPECT_DOUBLE_EQ(model.v(8, {5, 5}), 50.0);
  ASSERT_EQ(listener.updates.size(), 3u);
  EXPECT_EQ(listener.updates[0].v_before, 0.0);
  EXPECT_DOUBLE_EQ(listener.updates[0].v_after, 50.0);
  EXPECT_EQ(listener.updates[0].hour, 8);
}

// A pass lowers a stored cell with a decrease row; in a cell never hurt at that hour it stores nothing.
TEST(FrequencyModel, PassesCountOnlyInCellsHurtThere) {
  FrequencyModel model(ConditioningConfig{}, FrequencyConfig{}, kGrid);
  RecordingListener listener;
  model.set_listener(&listener);
  model.on_event(hit(on_day(0, 8)));
  model.on_pass(pass(on_day(0, 9)));  // another hour layer
  model.on_pass(pass(on_day(0, 8, 30.0), {5, 5}));
  EXPECT_EQ(model.stored_count(), 1u);
  model.on_pass(pass(on_day(0, 8, 30.0)));
  ASSERT_EQ(listener.updates.size(), 2u);
  EXPECT_EQ(listener.updates[1].kind, UpdateKind::kDecrease);
  EXPECT_DOUBLE_EQ(listener.updates[1].v_before, 50.0);
  EXPECT_NEAR(listener.updates[1].v_after, 100.0 / 3.0, 1e-12);
  EXPECT_TRUE(model.cost_map(on_day(0, 9)).empty());
}

// Under weekday keying Monday's layer is not Tuesday's, and the map names its weekday.
TEST(FrequencyModel, WeekdayKeyingTellsDaysApart) {
  ConditioningConfig config;
  config.keying = LayerKeying::kWeekdayHour;
  FrequencyModel model(config, FrequencyConfig{}, kGrid);
  model.on_event(hit(on_day(0, 8)));
  EXPECT_EQ(model.cost_map(on_day(0, 8)).cells.size(), 1u);
  EXPECT_EQ(model.cost_map(on_day(0, 8)).weekday, Weekday::kMonday);
  EXPECT_TRUE(model.cost_map(on_day(1, 8)).empty());
  EXPECT_EQ(model.map_key(on_day(5, 8)), model.map_key(on_day(0, 8)));
}

// The candidate periods: the day and its harmonics, the week and its, each once.
TEST(FremenModel, CandidatePeriods) {
  EXPECT_EQ(fremen_periods(5 * kSecondsPerDay),
            (std::vector<double>{86400.0, 43200.0, 28800.0, 432000.0, 216000.0, 144000.0}));
  EXPECT_EQ(fremen_periods(kSecondsPerDay), (std::vector<double>{86400.0, 43200.0, 28800.0}));
}

// Feeds hourly observations from day 0 08:00 to day 5 07:00, an event at 08:00 every day, passes at every
// other hour: 120 observations, 5 events, p0 = 1/24.
void feed_daily_hazard(LearningModel& model) {
  for (int k = 0; k < 120; ++k) {
    const int hours = 8 + k;
    const WeekTime when = on_day(hours / 24, hours % 24);
    if (when.hour() == 8) {
      model.on_event(hit(when));
    } else {
      model.on_pass(pass(when));
    }
  }
}

// A hazard at 08:00 every day: the day's harmonics each have g = (1/24) e^{-i 2 pi k / 3}, the week's are 0.
// Order 3 recovers the peak: p(08:00) = 1/24 + 3 x 2/24 = 7/24 (29.167), p(20:00) = 1/24 - 2/24 < 0, so 0.
TEST(FremenModel, RecoversADailyPeakAtItsHour) {
  FremenConfig fremen;
  fremen.order = 3;
  FremenModel model(ConditioningConfig{}, fremen, kGrid);
  feed_daily_hazard(model);
  EXPECT_NEAR(model.v(kCell, on_day(7, 8)), 700.0 / 24.0, 1e-9);
  EXPECT_NEAR(model.v(kCell, on_day(7, 20)), 0.0, 1e-9);
  EXPECT_LT(model.v(kCell, on_day(7, 10)), model.v(kCell, on_day(7, 8)));
  const std::vector<std::complex<double>> gamma = model.spectrum(model.cells().begin()->second);
  EXPECT_NEAR(std::abs(gamma[0]), 1.0 / 24.0, 1e-12);
  EXPECT_NEAR(std::arg(gamma[0]), -2.0 * std::numbers::pi / 3.0, 1e-9);
  EXPECT_NEAR(std::abs(gamma[3]), 0.0, 1e-12);
}

// Order 1 keeps one of the day's harmonics, each peaking at 08:00: 1/24 + 2/24 = 1/8 (12.5); order 0 is the
// mean, 1/24 (4.1667), at every hour.
TEST(FremenModel, OrderChoosesTheComponentsKept) {
  FremenConfig fremen;
  fremen.order = 1;
  FremenModel first(ConditioningConfig{}, fremen, kGrid);
  feed_daily_hazard(first);
  EXPECT_NEAR(first.v(kCell, on_day(7, 8)), 12.5, 1e-9);
  fremen.order = 0;
  FremenModel mean(ConditioningConfig{}, fremen, kGrid);
  feed_daily_hazard(mean);
  EXPECT_NEAR(mean.v(kCell, on_day(7, 8)), 100.0 / 24.0, 1e-12);
  EXPECT_NEAR(mean.v(kCell, on_day(7, 20)), 100.0 / 24.0, 1e-12);
}

// The running sums give the textbook spectrum with the mean of all observations, not of those before each.
TEST(FremenModel, RunningSumsAreExact) {
  FremenModel model(ConditioningConfig{}, FremenConfig{}, kGrid);
  const std::vector<std::pair<double, bool>> seen = {{30000.0, true},   {31000.0, false},  {118000.0, true},
                                                     {200000.0, false}, {201000.0, false}, {380000.0, true}};
  for (const auto& [t, event] : seen) {
    const WeekTime when =
        on_day(static_cast<std::int64_t>(t / kSecondsPerDay), 0, std::fmod(t, kSecondsPerDay));
    if (event) {
      model.on_event(hit(when));
    } else {
      model.on_pass(pass(when));
    }
  }
  const std::vector<std::complex<double>> gamma = model.spectrum(model.cells().begin()->second);
  const double p0 = 0.5;
  for (std::size_t i = 0; i < model.periods().size(); ++i) {
    std::complex<double> sum;
    for (const auto& [t, event] : seen)
      sum += ((event ? 1.0 : 0.0) - p0) * std::polar(1.0, -2.0 * std::numbers::pi * t / model.periods()[i]);
    EXPECT_NEAR(std::abs(gamma[i] - sum / 6.0), 0.0, 1e-12) << model.periods()[i];
  }
}

// One event alone: p0 = 1, every g 0, a cost of 100 at any time; rows: increase 0 -> 100, then a pass
// (decrease) 100 -> 50 with order 0.
TEST(FremenModel, RowsGiveTheCostAtTheirMoment) {
  FremenConfig fremen;
  fremen.order = 0;
  FremenModel model(ConditioningConfig{}, fremen, kGrid);
  RecordingListener listener;
  model.set_listener(&listener);
  model.on_event(hit(on_day(0, 8)));
  EXPECT_DOUBLE_EQ(model.v(kCell, on_day(3, 17)), 100.0);
  model.on_pass(pass(on_day(1, 8)));
  ASSERT_EQ(listener.updates.size(), 2u);
  EXPECT_EQ(listener.updates[0].kind, UpdateKind::kIncrease);
  EXPECT_EQ(listener.updates[0].v_before, 0.0);
  EXPECT_DOUBLE_EQ(listener.updates[0].v_after, 100.0);
  EXPECT_EQ(listener.updates[1].kind, UpdateKind::kDecrease);
  EXPECT_DOUBLE_EQ(listener.updates[1].v_after, 50.0);
  EXPECT_FALSE(listener.updates[1].hour.has_value());
}

// Passes in a cell never hurt are not stored, and it costs nothing.
TEST(FremenModel, OnlyPassesStoreNothing) {
  FremenModel model(ConditioningConfig{}, FremenConfig{}, kGrid);
  model.on_pass(pass(on_day(0, 8)));
  EXPECT_EQ(model.stored_count(), 0u);
  EXPECT_TRUE(model.cost_map(on_day(0, 8)).empty());
}

}  // namespace
}  // namespace groundhog::conditioning
