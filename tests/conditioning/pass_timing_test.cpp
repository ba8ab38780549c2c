#include <vector>

#include <gtest/gtest.h>

#include <groundhog/conditioning/conditioning_unit.h>
#include <groundhog/conditioning/rescorla_wagner_model.h>

#include "model_test_support.h"

namespace groundhog::conditioning {
namespace {

using testing::at;

// The thesis's grid (0.4 m cells from (0, 0)); the robot faces north, its front event 0.25 m above it.
const Pose2 kBelow{1.0, 1.0, deg_to_rad(90.0)};    // cell (2, 2)
const Pose2 kInDoor{1.0, 1.25, deg_to_rad(90.0)};  // cell (2, 3), its front event in (2, 3) too
const CellIndex kDoor{2, 3};

class Unit {
 public:
  explicit Unit(PassTiming pass, double refractory_s = 0.0, ExploreConfig explore = {})
      : unit_(ConditioningConfig{}, pass,
              std::make_unique<RescorlaWagnerModel>(
                  ConditioningConfig{}, Memory(Grid({0.0, 0.0}, 0.4, 10, 10), LayerKeying::kHourOfDay),
                  refractory_s),
              explore) {}

  TickReport tick(const WeekTime& now, const Pose2& robot, std::vector<EventType> types = {}) {
    std::vector<Event> events;
    for (EventType type : types) events.push_back({type, robot, now});
    return unit_.tick({now, robot, events});
  }
  double v(CellIndex cell, int hour = 12) const { return memory_of(unit_.model()).v(hour, cell); }
  // One trial of the box in the door: the robot's centre enters its cell, then it hits the box there,
  // then it backs out.
  void trial(double& t) {
    tick(at(Weekday::kMonday, 12, t++), kInDoor);
    tick(at(Weekday::kMonday, 12, t++), kInDoor, {EventType::kHitFront});
    tick(at(Weekday::kMonday, 12, t++), kBelow);
  }
  ConditioningUnit& unit() { return unit_; }

 private:
  ConditioningUnit unit_;
};

// Passes counted on leaving: entering a remembered cell lowers nothing; leaving it after a visit with
// nothing happening lowers it once per entry, 30 -> 21.
TEST(PassTiming, LeavingLowersWhenTheVisitEnds) {
  Unit unit(PassTiming::kLeave);
  unit.tick(at(Weekday::kMonday, 12, 0), Pose2(1.0, 1.0, deg_to_rad(90.0)), {EventType::kHitFront});
  const CellIndex hit{2, 3};
  ASSERT_DOUBLE_EQ(unit.v(hit), 30.0);
  unit.tick(at(Weekday::kMonday, 12, 1), Pose2(1.0, 1.4, 0.0));  // enters (2, 3)
  unit.tick(at(Weekday::kMonday, 12, 2), Pose2(1.0, 1.4, 0.0));
  EXPECT_DOUBLE_EQ(unit.v(hit), 30.0);
  unit.tick(at(Weekday::kMonday, 12, 3), kBelow);  // leaves it
  EXPECT_DOUBLE_EQ(unit.v(hit), 21.0);
}

// A visit that ends with the hour counts in its own hour's layer, not the next one's.
TEST(PassTiming, AVisitEndingWithTheHourCountsInItsHour) {
  Unit unit(PassTiming::kLeave);
  unit.tick(at(Weekday::kMonday, 12, 3590), kBelow, {EventType::kHitFront});  // layer 12: 30 in (2, 3)
  unit.tick(at(Weekday::kMonday, 12, 3599), Pose2(1.0, 1.4, 0.0));
  unit.tick(at(Weekday::kMonday, 13, 0), Pose2(1.0, 1.4, 0.0));
  EXPECT_DOUBLE_EQ(unit.v(kDoor, 12), 21.0);
  EXPECT_DOUBLE_EQ(unit.v(kDoor, 13), 0.0);
}

// The box in the door with passes on entering: each trial is two decreases (two entries, x 0.7 each) and
// one increase (+ 0.3 (100 - V)), so V tends to 30 / (1 - 0.7^3) = 45.662 however many trials.
TEST(PassTiming, EnteringCapsTheBoxInTheDoor) {
  Unit unit(PassTiming::kEnter);
  double t = 0.0;
  for (int k = 0; k < 40; ++k) unit.trial(t);
  EXPECT_NEAR(unit.v(kDoor), 30.0 / (1.0 - 0.343), 1e-6);
}

// With passes on leaving the hurt visit lowers nothing: V = 100 - 70 x 0.7^(n - 1) after n trials.
TEST(PassTiming, LeavingLiftsTheCeiling) {
  Unit unit(PassTiming::kLeave);
  double t = 0.0;
  for (int k = 0; k < 5; ++k) unit.trial(t);
  EXPECT_NEAR(unit.v(kDoor), 100.0 - 70.0 * 0.7 * 0.7 * 0.7 * 0.7, 1e-9);  // 83.193
}

// A visit cut short (the robot carried off, reset_robot_track) is not judged: nothing is lowered.
TEST(PassTiming, AVisitCutShortIsNotJudged) {
  Unit unit(PassTiming::kLeave);
  unit.tick(at(Weekday::kMonday, 12, 0), kBelow, {EventType::kHitFront});
  unit.tick(at(Weekday::kMonday, 12, 1), Pose2(1.0, 1.4, 0.0));  // a visit of (2, 3) begins
  unit.unit().reset_robot_track();
  unit.tick(at(Weekday::kMonday, 12, 5), Pose2(3.0, 3.0, 0.0));  // carried elsewhere
  EXPECT_DOUBLE_EQ(unit.v(kDoor), 30.0);
}

// rescorla_wagner.refractory_s: a second hit of one type in one cell within 10 s is not counted; one at
// 12 s is (30, then 30 + 0.3 x 70 = 51).
TEST(Refractory, ASecondEventWithinTheTimeIsNotCounted) {
  Unit unit(PassTiming::kEnter, 10.0);
  unit.tick(at(Weekday::kMonday, 12, 0), kBelow, {EventType::kHitFront});
  unit.tick(at(Weekday::kMonday, 12, 5), kBelow, {EventType::kHitFront});
  EXPECT_DOUBLE_EQ(unit.v(kDoor), 30.0);
  unit.tick(at(Weekday::kMonday, 12, 12), kBelow, {EventType::kHitFront});
  EXPECT_DOUBLE_EQ(unit.v(kDoor), 51.0);
}

// Another type in the same cell is another count.
TEST(Refractory, OtherTypesAreCountedApart) {
  Unit unit(PassTiming::kEnter, 10.0);
  unit.tick(at(Weekday::kMonday, 12, 0), kBelow, {EventType::kHitFront});
  unit.tick(at(Weekday::kMonday, 12, 1), kBelow, {EventType::kDanger});  // 30 + 0.4 x 70 = 58
  EXPECT_DOUBLE_EQ(unit.v(kDoor), 58.0);
}

// learning.explore: a cell not tried at noon for a day costs half its V at noon; tried an hour ago, all.
TEST(Explore, ACellNotTriedForLongCostsAShareOfItsV) {
  ExploreConfig explore;
  explore.after_s = kSecondsPerDay;
  Unit unit(PassTiming::kEnter, 0.0, explore);
  unit.tick(at(Weekday::kMonday, 12, 0), kBelow, {EventType::kHitFront});
  const CostMap soon = unit.unit().cost_map(at(Weekday::kMonday, 12, 1800));
  ASSERT_EQ(soon.cells.size(), 1u);
  EXPECT_DOUBLE_EQ(soon.cells[0].v, 30.0);
  const CostMap next_day = unit.unit().cost_map({1, Weekday::kTuesday, 12 * kSecondsPerHour});
  ASSERT_EQ(next_day.cells.size(), 1u);
  EXPECT_DOUBLE_EQ(next_day.cells[0].v, 15.0);
}

// A memory learned at 14:00 before the run: a cell never tried at 14:00 counts from its last try at any
// hour (passed at 12:00), not from the run's start (10:00). With after_s 3 h, at 14:30 it was tried 2.5 h
// ago and costs all its V; at 15:30 (layer 15 holds it too) 3.5 h ago: half.
TEST(Explore, ACellNeverTriedAtThisHourCountsFromItsLastTry) {
  ExploreConfig explore;
  explore.after_s = 3.0 * kSecondsPerHour;
  Memory memory(Grid({0.0, 0.0}, 0.4, 10, 10), LayerKeying::kHourOfDay);
  for (int layer : {14, 15}) memory.store(layer, kDoor, CellState(40.0, {EventType::kDanger}));
  ConditioningUnit unit(ConditioningConfig{}, PassTiming::kEnter,
                        std::make_unique<RescorlaWagnerModel>(ConditioningConfig{}, std::move(memory)),
                        explore);
  unit.tick({at(Weekday::kMonday, 10, 0), Pose2(3.0, 3.0, 0.0), {}});  // the run's first tick, elsewhere
  unit.tick({at(Weekday::kMonday, 12, 0), Pose2(1.0, 1.4, 0.0), {}});  // passes kDoor, nothing at 12:00
  EXPECT_DOUBLE_EQ(unit.cost_map(at(Weekday::kMonday, 14, 1800)).cells.at(0).v, 40.0);
  EXPECT_DOUBLE_EQ(unit.cost_map(at(Weekday::kMonday, 15, 1800)).cells.at(0).v, 20.0);
}

// What a loaded memory holds and the run never tried counts from the run's first tick: with after_s
// 30 min, all its V at 12:15, half at 12:45.
TEST(Explore, ALoadedMemoryCountsFromTheRunsStart) {
  ExploreConfig explore;
  explore.after_s = 1800.0;
  Memory memory(Grid({0.0, 0.0}, 0.4, 10, 10), LayerKeying::kHourOfDay);
  memory.store(12, kDoor, CellState(40.0, {EventType::kDanger}));
  ConditioningUnit unit(ConditioningConfig{}, PassTiming::kEnter,
                        std::make_unique<RescorlaWagnerModel>(ConditioningConfig{}, std::move(memory)),
                        explore);
  unit.tick({at(Weekday::kMonday, 12, 0), Pose2(3.0, 3.0, 0.0), {}});  // the run's first tick, elsewhere
  EXPECT_DOUBLE_EQ(unit.cost_map(at(Weekday::kMonday, 12, 900)).cells.at(0).v, 40.0);
  EXPECT_DOUBLE_EQ(unit.cost_map(at(Weekday::kMonday, 12, 2700)).cells.at(0).v, 20.0);
}

// Off (the default), the cost map is the model's.
TEST(Explore, OffTheMapIsTheModels) {
  Unit unit(PassTiming::kEnter);
  unit.tick(at(Weekday::kMonday, 12, 0), kBelow, {EventType::kHitFront});
  const CostMap later = unit.unit().cost_map({4, Weekday::kFriday, 12 * kSecondsPerHour});
  ASSERT_EQ(later.cells.size(), 1u);
  EXPECT_DOUBLE_EQ(later.cells[0].v, 30.0);
}

}  // namespace
}  // namespace groundhog::conditioning
