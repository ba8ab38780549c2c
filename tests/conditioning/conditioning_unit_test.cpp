#include <vector>

#include <gtest/gtest.h>

#include <groundhog/conditioning/conditioning_unit.h>
#include <groundhog/conditioning/rescorla_wagner_model.h>

#include "model_test_support.h"

namespace groundhog::conditioning {
namespace {

using testing::at;
using testing::RecordingListener;

// The thesis's grid (origin (0, 0), 0.40 m cells) and defaults; the robot faces north, so a front event
// lies 0.25 m above it.
class ConditioningUnitTest : public ::testing::Test {
 protected:
  ConditioningUnitTest()
      : unit_(ConditioningConfig{}, Memory(Grid({0.0, 0.0}, 0.4, 10, 10), LayerKeying::kHourOfDay)) {
    unit_.set_listener(&listener_);
  }

  TickReport tick(const WeekTime& now, const Pose2& robot, std::vector<EventType> types = {}) {
    std::vector<Event> events;
    for (EventType type : types) events.push_back({type, robot, now});
    return unit_.tick({now, robot, events});
  }

  const Memory& memory() const { return memory_of(unit_.model()); }
  double v(CellIndex cell, int hour = 12) const { return memory().v(hour, cell); }

  const Pose2 below_{1.0, 1.0, deg_to_rad(90.0)};  // cell (2, 2); its front event falls in cell (2, 3)
  const CellIndex hit_cell_{2, 3};
  const Pose2 in_hit_cell_{1.0, 1.4, deg_to_rad(90.0)};
  ConditioningUnit unit_;
  RecordingListener listener_;
};

// An event raises V of its cell by beta (100 - V) and stores its type there.
TEST_F(ConditioningUnitTest, EventRaisesItsCell) {
  const TickReport report = tick(at(Weekday::kMonday, 12), below_, {EventType::kHitFront});
  EXPECT_EQ(report.increases, 1);
  EXPECT_DOUBLE_EQ(v(hit_cell_), 30.0);
  ASSERT_NE(memory().find(12, hit_cell_), nullptr);
  EXPECT_EQ(memory().find(12, hit_cell_)->count_of(EventType::kHitFront), 1);
}

// Every buffered event counts, but one type is stored at most twice in a cell and hour.
TEST_F(ConditioningUnitTest, StoresATypeAtMostTwice) {
  tick(at(Weekday::kMonday, 12), below_, {EventType::kHitFront, EventType::kHitFront, EventType::kHitFront});
  EXPECT_NEAR(v(hit_cell_), 65.7, 1e-9);
  EXPECT_EQ(memory().find(12, hit_cell_)->entries().size(), 2u);
}

// Fig 5.9: two hits (V 51, two entries), then one pass through the cell: V = 51 x 0.7 x 0.7 = 24.99.
TEST_F(ConditioningUnitTest, OnePassAfterTwoHitsLeaves2499) {
  // Both hits from a pose in cell (2, 3) whose right event lands in cell (3, 4).
  const Pose2 at_box(1.1, 1.5, deg_to_rad(90.0));
  const CellIndex box_cell{3, 4};
  tick(at(Weekday::kMonday, 12, 2), at_box, {EventType::kHitRight});
  tick(at(Weekday::kMonday, 12, 3), at_box, {EventType::kHitRight});
  EXPECT_NEAR(v(box_cell), 51.0, 1e-12);
  listener_.updates.clear();
  tick(at(Weekday::kMonday, 12, 4), Pose2(1.4, 1.8, 0.0), {});
  EXPECT_NEAR(v(box_cell), 24.99, 1e-12);
  ASSERT_EQ(listener_.updates.size(), 2u);
  EXPECT_EQ(listener_.updates[0].kind, UpdateKind::kDecrease);
  EXPECT_NEAR(listener_.updates[0].v_after, 35.7, 1e-12);
  EXPECT_NEAR(listener_.updates[1].v_after, 24.99, 1e-12);
}

// Staying in a cell within one hour lowers nothing after the first second.
TEST_F(ConditioningUnitTest, StayingDoesNotDecrease) {
  tick(at(Weekday::kMonday, 12, 0), below_, {EventType::kHitFront});
  tick(at(Weekday::kMonday, 12, 1), in_hit_cell_);
  const double after_entering = v(hit_cell_);
  for (int s = 2; s < 60; ++s) tick(at(Weekday::kMonday, 12, s), in_hit_cell_);
  EXPECT_DOUBLE_EQ(v(hit_cell_), after_entering);
}

// A change of the hour while the robot stays in its cell is a new trial there, in the new hour's layer.
TEST_F(ConditioningUnitTest, HourChangeTriggersDecrease) {
  tick(at(Weekday::kMonday, 12, 3599), below_, {EventType::kHitFront});
  tick(at(Weekday::kMonday, 13, 0), below_, {EventType::kHitFront});  // raises layer 13 too
  tick(at(Weekday::kMonday, 13, 1), in_hit_cell_);                    // entering: 30 -> 21
  EXPECT_DOUBLE_EQ(v(hit_cell_, 13), 21.0);
  tick(at(Weekday::kMonday, 13, 2), in_hit_cell_);  // staying: nothing
  EXPECT_DOUBLE_EQ(v(hit_cell_, 13), 21.0);
  tick(at(Weekday::kMonday, 14, 0), in_hit_cell_);  // the hour changes: layer 14 has nothing there
  EXPECT_DOUBLE_EQ(v(hit_cell_, 13), 21.0);
  EXPECT_DOUBLE_EQ(v(hit_cell_, 12), 30.0);
}

// The hour change lowers the current layer of the cell the robot sits in.
TEST_F(ConditioningUnitTest, HourChangeDecreasesTheNewHoursLayer) {
  tick(at(Weekday::kMonday, 12, 0), below_, {EventType::kHitFront});   // layer 12: 30
  tick(at(Weekday::kMonday, 12, 1), in_hit_cell_);                     // entering: 21
  tick(at(Weekday::kTuesday, 11, 0), below_, {EventType::kHitFront});  // layer 11: 30
  tick(at(Weekday::kTuesday, 11, 1), in_hit_cell_);                    // entering: 21
  tick(at(Weekday::kTuesday, 11, 2), in_hit_cell_);
  EXPECT_DOUBLE_EQ(v(hit_cell_, 12), 21.0);
  tick(at(Weekday::kTuesday, 12, 0), in_hit_cell_);  // same cell, new hour: layer 12 lowered
  EXPECT_DOUBLE_EQ(v(hit_cell_, 12), 14.7);
  EXPECT_DOUBLE_EQ(v(hit_cell_, 11), 21.0);
}

// Leaving and re-entering a cell is one decrease per stored entry each time.
TEST_F(ConditioningUnitTest, ReenteringDecreasesOncePerEntry) {
  tick(at(Weekday::kMonday, 12, 0), below_, {EventType::kHitFront, EventType::kHitFront});  // 51, 2 entries
  listener_.updates.clear();
  tick(at(Weekday::kMonday, 12, 1), in_hit_cell_);
  EXPECT_EQ(listener_.updates.size(), 2u);
  tick(at(Weekday::kMonday, 12, 2), below_);
  tick(at(Weekday::kMonday, 12, 3), in_hit_cell_);
  EXPECT_EQ(listener_.updates.size(), 4u);
  EXPECT_NEAR(v(hit_cell_), 51.0 * 0.7 * 0.7 * 0.7 * 0.7, 1e-9);
}

// A decrease that leaves V below 10 erases the cell's entries and sets V to 0.
TEST_F(ConditioningUnitTest, BelowTenIsErased) {
  tick(at(Weekday::kMonday, 12, 0), below_, {EventType::kHitFront});  // 30
  for (int pass = 0; pass < 3; ++pass) {
    tick(at(Weekday::kMonday, 12, 1 + 2 * pass), in_hit_cell_);  // 21, 14.7, 10.29
    tick(at(Weekday::kMonday, 12, 2 + 2 * pass), below_);
  }
  EXPECT_NEAR(v(hit_cell_), 10.29, 1e-9);
  listener_.updates.clear();
  const TickReport report = tick(at(Weekday::kMonday, 12, 10), in_hit_cell_);  // 7.203 -> erased
  EXPECT_EQ(report.erased_cells, 1);
  EXPECT_EQ(memory().find(12, hit_cell_), nullptr);
  EXPECT_EQ(v(hit_cell_), 0.0);
  ASSERT_EQ(listener_.updates.size(), 2u);
  EXPECT_EQ(listener_.updates[1].kind, UpdateKind::kErase);
  EXPECT_NEAR(listener_.updates[1].v_before, 7.203, 1e-9);
  EXPECT_EQ(listener_.updates[1].v_after, 0.0);
}

// A cell raised in a tick is not lowered in the same tick, even as the robot enters it.
TEST_F(ConditioningUnitTest, RaisedCellIsNotLoweredInTheSameTick) {
  tick(at(Weekday::kMonday, 12, 0), below_, {EventType::kHitFront});  // 30
  const Pose2 entering(1.0, 1.3, deg_to_rad(90.0));  // cell (2, 3); its front event is in (2, 3) too
  const TickReport report = tick(at(Weekday::kMonday, 12, 1), entering, {EventType::kHitFront});
  EXPECT_EQ(report.decreases, 0);
  EXPECT_DOUBLE_EQ(v(hit_cell_), 51.0);
}

// An event off the grid is counted, and nothing is written.
TEST_F(ConditioningUnitTest, OffGridEventIsCounted) {
  const Pose2 at_edge(0.1, 3.9, deg_to_rad(90.0));
  const TickReport report = tick(at(Weekday::kMonday, 12), at_edge, {EventType::kHitFront});
  EXPECT_EQ(report.off_grid_events, 1);
  EXPECT_EQ(unit_.off_grid_events(), 1);
  EXPECT_EQ(memory().cell_count(), 0u);
}

// Same place, same hour, another day: the association grows ("Groundhog Day").
TEST_F(ConditioningUnitTest, SameHourNextDayStrengthens) {
  tick(at(Weekday::kMonday, 12, 10), below_, {EventType::kHitFront});
  tick(at(Weekday::kTuesday, 12, 10), below_, {EventType::kHitFront});
  EXPECT_DOUBLE_EQ(v(hit_cell_), 51.0);
}

// Weekday keying keeps Monday noon and Tuesday noon apart.
TEST(ConditioningUnit, WeekdayKeyingSeparatesDays) {
  ConditioningConfig config;
  config.keying = LayerKeying::kWeekdayHour;
  ConditioningUnit unit(config, Memory(Grid({0.0, 0.0}, 0.4, 10, 10), config.keying));
  const Pose2 robot(1.0, 1.0, deg_to_rad(90.0));
  for (Weekday day : {Weekday::kMonday, Weekday::kTuesday}) {
    const WeekTime now = at(day, 12);
    const std::vector<Event> events = {{EventType::kHitFront, robot, now}};
    unit.tick({now, robot, events});
  }
  const Memory& memory = memory_of(unit.model());
  EXPECT_DOUBLE_EQ(memory.v(memory.layer_of(Weekday::kMonday, 12), {2, 3}), 30.0);
  EXPECT_DOUBLE_EQ(memory.v(memory.layer_of(Weekday::kTuesday, 12), {2, 3}), 30.0);
}

// Danger raises with beta 0.4.
TEST_F(ConditioningUnitTest, DangerUsesItsBeta) {
  tick(at(Weekday::kMonday, 12), below_, {EventType::kDanger});
  EXPECT_DOUBLE_EQ(v(hit_cell_), 40.0);
}

// Each update carries the tick's time, the robot's pose and, for increases, the event's position.
TEST_F(ConditioningUnitTest, UpdatesCarryTheirContext) {
  tick(at(Weekday::kMonday, 12, 7), below_, {EventType::kHitFront});
  ASSERT_EQ(listener_.updates.size(), 1u);
  const Update& u = listener_.updates[0];
  EXPECT_EQ(u.kind, UpdateKind::kIncrease);
  EXPECT_EQ(u.hour, 12);
  EXPECT_EQ(u.cell, hit_cell_);
  EXPECT_EQ(u.event, EventType::kHitFront);
  EXPECT_EQ(u.v_before, 0.0);
  EXPECT_EQ(u.v_after, 30.0);
  EXPECT_DOUBLE_EQ(u.time.second_of_day, 12 * kSecondsPerHour + 7);
  ASSERT_TRUE(u.event_position.has_value());
  EXPECT_NEAR(u.event_position->y(), 1.25, 1e-12);
  EXPECT_EQ(u.robot.p_W, below_.p_W);
  ASSERT_TRUE(u.sensed.has_value());
  EXPECT_DOUBLE_EQ(u.sensed->second_of_day, 12 * kSecondsPerHour + 7);
}

// By default (the thesis's rule) an event is placed from the robot's pose at the tick that reads it: a front
// hit sensed in cell (2, 2) facing north, read after the robot backed off into cell (2, 1), raises (2, 2).
TEST_F(ConditioningUnitTest, EventPlacedFromTheTicksPose) {
  const Event hit{EventType::kHitFront, below_, at(Weekday::kMonday, 12, 6.25)};
  const Pose2 backed_off(1.0, 0.75, deg_to_rad(90.0));
  unit_.tick({at(Weekday::kMonday, 12, 7), backed_off, std::span(&hit, 1)});
  EXPECT_DOUBLE_EQ(v({2, 2}), 30.0);
  EXPECT_EQ(v(hit_cell_), 0.0);
  ASSERT_EQ(listener_.updates.size(), 1u);
  EXPECT_EQ(listener_.updates[0].robot.p_W, backed_off.p_W);  // the pose eq. 4.2 was applied to
  EXPECT_NEAR(listener_.updates[0].event_position->y(), 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(listener_.updates[0].sensed->second_of_day, 12 * kSecondsPerHour + 6.25);
}

// With event_pose: sensed the same event is placed from the pose when it was sensed.
TEST(ConditioningUnit, EventPlacedFromTheSensedPoseWhenAsked) {
  ConditioningConfig config;
  config.event_pose = EventPose::kSensed;
  ConditioningUnit unit(config, Memory(Grid({0.0, 0.0}, 0.4, 10, 10), LayerKeying::kHourOfDay));
  RecordingListener listener;
  unit.set_listener(&listener);
  const Pose2 sensed(1.0, 1.0, deg_to_rad(90.0));
  const Event hit{EventType::kHitFront, sensed, at(Weekday::kMonday, 12, 6.25)};
  unit.tick({at(Weekday::kMonday, 12, 7), Pose2(1.0, 0.75, deg_to_rad(90.0)), std::span(&hit, 1)});
  EXPECT_DOUBLE_EQ(memory_of(unit.model()).v(12, {2, 3}), 30.0);
  ASSERT_EQ(listener.updates.size(), 1u);
  EXPECT_EQ(listener.updates[0].robot.p_W, sensed.p_W);
}

// A robot standing in a remembered cell across an hour's end gets one decrease, in the new hour's layer:
// the tick at 10:59:59 lowers nothing in layer 10, the tick at 11:00:00 lowers layer 11 once.
TEST_F(ConditioningUnitTest, StandingAcrossTheHourLowersOnlyTheNewLayer) {
  Memory memory(Grid({0.0, 0.0}, 0.4, 10, 10), LayerKeying::kHourOfDay);
  for (int layer : {10, 11}) memory.store(layer, hit_cell_, CellState(30.0, {EventType::kHitFront}));
  ConditioningUnit unit(ConditioningConfig{}, std::move(memory));
  RecordingListener listener;
  unit.set_listener(&listener);
  unit.tick({at(Weekday::kMonday, 10, 3598), in_hit_cell_, {}});  // entering: layer 10 30 -> 21
  listener.updates.clear();
  unit.tick({at(Weekday::kMonday, 10, 3599), in_hit_cell_, {}});
  EXPECT_TRUE(listener.updates.empty());
  unit.tick({at(Weekday::kMonday, 11, 0), in_hit_cell_, {}});
  ASSERT_EQ(listener.updates.size(), 1u);
  EXPECT_EQ(listener.updates[0].kind, UpdateKind::kDecrease);
  EXPECT_EQ(listener.updates[0].hour, 11);
  EXPECT_DOUBLE_EQ(memory_of(unit.model()).v(10, hit_cell_), 21.0);
  EXPECT_DOUBLE_EQ(memory_of(unit.model()).v(11, hit_cell_), 21.0);
}

// An event sensed at 10:59:59.6 is read by the tick of 11:00:00 and raises the 11 layer, the tick's hour
// (docs/conditioning.md).
TEST_F(ConditioningUnitTest, EventSensedBeforeTheHourLandsInTheTicksHour) {
  const Event hit{EventType::kHitFront, below_, at(Weekday::kMonday, 10, 3599.6)};
  unit_.tick({at(Weekday::kMonday, 11, 0), below_, std::span(&hit, 1)});
  EXPECT_DOUBLE_EQ(memory().v(11, hit_cell_), 30.0);
  EXPECT_EQ(memory().v(10, hit_cell_), 0.0);
}

// An erase is one update for the cell and layer, with no event: it forgets every stored entry at once.
TEST_F(ConditioningUnitTest, EraseIsOneUpdatePerCell) {
  tick(at(Weekday::kMonday, 12, 0), below_, {EventType::kHitFront, EventType::kHitFront});  // 51, 2 entries
  tick(at(Weekday::kMonday, 12, 1), in_hit_cell_);                                          // 24.99
  tick(at(Weekday::kMonday, 12, 2), below_);
  tick(at(Weekday::kMonday, 12, 3), in_hit_cell_);  // 12.2451
  tick(at(Weekday::kMonday, 12, 4), below_);
  listener_.updates.clear();
  tick(at(Weekday::kMonday, 12, 5), in_hit_cell_);  // 8.57, 6.00: erased
  ASSERT_EQ(listener_.updates.size(), 3u);
  EXPECT_EQ(listener_.updates[2].kind, UpdateKind::kErase);
  EXPECT_FALSE(listener_.updates[2].event.has_value());
  EXPECT_EQ(memory().find(12, hit_cell_), nullptr);
}

}  // namespace
}  // namespace groundhog::conditioning
