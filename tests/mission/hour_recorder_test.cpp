#include <optional>
#include <vector>

#include <gtest/gtest.h>

#include <groundhog/mission/hour_recorder.h>

namespace groundhog::mission {
namespace {

// Tuesday (day 1 of a calendar starting on Monday) at a time of day [h].
double tuesday_at(double hour) { return WorkCalendar::start_of_day(1) + hour * kSecondsPerHour; }

DayStats tuesday() {
  DayStats today;
  today.day = 1;
  today.weekday = Weekday::kTuesday;
  return today;
}

// An empty world but for a delivery box that stands on Tuesdays from 08:00 to 12:00, first at (2, 0), then,
// after the trigger "moved", at (3, 0).
sim::SimulationConfig with_delivery_box(std::optional<Pose2> first = Pose2(2.0, 0.0, 0.0)) {
  sim::SimulationConfig config;
  sim::BoxConfig box;
  box.size = {0.6, 0.8};
  box.placements = {first, Pose2(3.0, 0.0, 0.0)};
  box.advance_on = "moved";
  box.window.weekdays = {false, true, false, false, false};
  box.window.from = 8.0 * kSecondsPerHour;
  box.window.to = 12.0 * kSecondsPerHour;
  config.world.boxes.push_back(box);
  return config;
}

class HourRecorderTest : public ::testing::Test {
 protected:
  sim::Simulation sim{with_delivery_box(), 1, WorkCalendar(), tuesday_at(9.0)};
  HourRecorder hours;

  // The robot put at (x, y) and seen at a time of Tuesday [h].
  void see_at(double x, double y, double hour) {
    sim.teleport(Pose2(x, y, 0.0));
    hours.on_progress(tuesday_at(hour), tuesday(), sim);
  }
};

// Box2D keeps the robot's pose in floats.
constexpr double kFloat = 1e-6;  // [m]

PlacedEvent bump_ticked_at(double hour) {
  PlacedEvent e;
  e.event.type = conditioning::EventType::kHitFront;
  e.tick = WorkCalendar().at(tuesday_at(hour));
  e.placed.position = {1.0, 2.0};
  return e;
}

// Each hour keeps the positions the robot was seen at in it.
TEST_F(HourRecorderTest, TrailKeepsEachHoursPositions) {
  see_at(0.0, 0.0, 9.5);
  see_at(1.0, 0.0, 10.5);
  ASSERT_EQ(hours.trail(9).size(), 1u);
  EXPECT_LT((hours.trail(9)[0] - Eigen::Vector2d(0.0, 0.0)).norm(), kFloat);
  ASSERT_EQ(hours.trail(10).size(), 1u);
  EXPECT_LT((hours.trail(10)[0] - Eigen::Vector2d(1.0, 0.0)).norm(), kFloat);
}

// A move of kTrailStep or less adds no point to the trail.
TEST_F(HourRecorderTest, TrailSkipsSmallMoves) {
  see_at(0.0, 0.0, 9.1);
  see_at(0.01, 0.0, 9.2);
  see_at(0.03, 0.0, 9.3);
  ASSERT_EQ(hours.trail(9).size(), 2u);
  EXPECT_LT((hours.trail(9)[1] - Eigen::Vector2d(0.03, 0.0)).norm(), kFloat);
}

// The last pose of an hour is where the robot was last seen in it; an hour it was not seen in has none.
TEST_F(HourRecorderTest, LastPoseIsTheLatestOfTheHour) {
  see_at(0.0, 0.0, 9.1);
  see_at(0.01, 0.0, 9.2);
  ASSERT_TRUE(hours.last_pose(9));
  EXPECT_LT((hours.last_pose(9)->p_W - Eigen::Vector2d(0.01, 0.0)).norm(), kFloat);
  EXPECT_FALSE(hours.last_pose(10));
}

// An event belongs to the hour of the tick that placed it, the layer it raised.
TEST_F(HourRecorderTest, EventsAreKeptInTheirTicksHour) {
  hours.on_event(bump_ticked_at(10.0));
  EXPECT_TRUE(hours.events(9).empty());
  ASSERT_EQ(hours.events(10).size(), 1u);
  EXPECT_EQ(hours.events(10)[0].placed.position, Eigen::Vector2d(1.0, 2.0));
}

// Once the day is over its hours are empty again.
TEST_F(HourRecorderTest, DayEndForgetsTheDay) {
  see_at(0.0, 0.0, 9.5);
  hours.on_event(bump_ticked_at(9.5));
  hours.on_day_end();
  EXPECT_TRUE(hours.trail(9).empty());
  EXPECT_TRUE(hours.events(9).empty());
  EXPECT_FALSE(hours.last_pose(9));
}

// A box is there in the hours its window is open, at its placement, and not outside them.
TEST_F(HourRecorderTest, BoxIsThereWhileItsWindowIsOpen) {
  see_at(0.0, 0.0, 9.5);
  for (int hour : {8, 11}) {
    const std::vector<sim::BoxState> boxes = hours.boxes(hour);
    ASSERT_EQ(boxes.size(), 1u) << hour;
    EXPECT_EQ(boxes[0].index, 0);
    EXPECT_EQ(boxes[0].pose.p_W, Eigen::Vector2d(2.0, 0.0));
    EXPECT_EQ(boxes[0].size, Eigen::Vector2d(0.6, 0.8));
  }
  EXPECT_TRUE(hours.boxes(7).empty());
  EXPECT_TRUE(hours.boxes(12).empty());
}

// A box is there only on the weekdays of its window.
TEST_F(HourRecorderTest, BoxIsThereOnlyOnItsWeekdays) {
  DayStats monday;
  monday.weekday = Weekday::kMonday;
  hours.on_progress(9.5 * kSecondsPerHour, monday, sim);
  EXPECT_TRUE(hours.boxes(9).empty());
}

// A box is there only in the weeks of its window: the delivery box of weeks [2] is not there on the first
// Tuesday (day 1), and is on the second (day 6).
TEST(HourRecorder, BoxIsThereOnlyInItsWeeks) {
  sim::SimulationConfig config = with_delivery_box();
  config.world.boxes[0].window.weeks = {2};
  const sim::Simulation sim(config, 1, WorkCalendar(), tuesday_at(9.0));
  HourRecorder hours;
  hours.on_progress(tuesday_at(9.5), tuesday(), sim);
  EXPECT_TRUE(hours.boxes(9).empty());
  DayStats next_tuesday = tuesday();
  next_tuesday.day = 6;
  hours.on_progress(WorkCalendar::start_of_day(6) + 9.5 * kSecondsPerHour, next_tuesday, sim);
  EXPECT_EQ(hours.boxes(9).size(), 1u);
}

// A box that a trigger moved stands at its next placement.
TEST_F(HourRecorderTest, BoxStandsWhereItsTurnPutsIt) {
  sim.world().fire_trigger("moved");
  see_at(0.0, 0.0, 9.5);
  ASSERT_EQ(hours.boxes(9).size(), 1u);
  EXPECT_EQ(hours.boxes(9)[0].pose.p_W, Eigen::Vector2d(3.0, 0.0));
}

// A box away in its current turn is in no hour.
TEST(HourRecorder, BoxAwayThisTurnIsNotThere) {
  const sim::Simulation sim(with_delivery_box(std::nullopt), 1, WorkCalendar(), tuesday_at(9.0));
  HourRecorder hours;
  hours.on_progress(tuesday_at(9.5), tuesday(), sim);
  EXPECT_TRUE(hours.boxes(9).empty());
}

// The day's last tick, at the next midnight, still belongs to today: its hour 0, and today's boxes.
TEST_F(HourRecorderTest, LastTickAtMidnightBelongsToToday) {
  see_at(0.0, 0.0, 24.0);
  EXPECT_EQ(hours.trail(0).size(), 1u);
  EXPECT_EQ(hours.boxes(9).size(), 1u);
}

// An hour keeps the people in the world when the robot was last seen in it, until the day ends.
TEST(HourRecorder, KeepsThePeopleOfTheRobotsLastMomentInAnHour) {
  sim::SimulationConfig config;
  sim::CrowdFlowConfig flow;
  flow.route = {{-5.0, 1.0}, {5.0, 1.0}};
  flow.spawn_rate.fill(2.0);
  config.world.crowd_flows.push_back(flow);
  sim::Simulation sim{config, 3, WorkCalendar(), tuesday_at(12.0)};
  for (int i = 0; i < 600; ++i) sim.step({0.0, 0.0});
  HourRecorder hours;
  hours.on_progress(sim.time(), tuesday(), sim);
  const std::span<const sim::PersonState> now = sim.world().people();
  ASSERT_FALSE(now.empty());
  ASSERT_EQ(hours.people(12).size(), now.size());
  for (std::size_t i = 0; i < now.size(); ++i) EXPECT_EQ(hours.people(12)[i].p_W, now[i].p_W);
  EXPECT_TRUE(hours.people(11).empty());
  hours.on_day_end();
  EXPECT_TRUE(hours.people(12).empty());
}

}  // namespace
}  // namespace groundhog::mission
