#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include <groundhog/sim/interpreter.h>

namespace groundhog::sim {
namespace {

using conditioning::EventType;

SensorFrame frame_at(double t) {
  SensorFrame frame;
  frame.t = t;
  frame.time = WorkCalendar().at(t);
  return frame;
}

DepthScan wall_scan(double t, double range) {
  DepthScan scan;
  scan.time = t;
  for (int i = -2; i <= 2; ++i) {
    scan.angle.push_back(deg_to_rad(5.0 * i));
    scan.range.push_back(range);
  }
  return scan;
}

// The nearest return the map does not explain: rays alike within the tolerance, both too near or both
// beyond reach, are the map's; a nearer unmapped return is what counts.
TEST(Interpreter, NearestUnmappedAheadSkipsWhatTheMapExplains) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  DepthScan scan = wall_scan(0.0, 2.0);
  DepthScan mapped = wall_scan(0.0, 2.0);
  scan.range = {2.0, 2.1, kInf, kNaN, 2.0};
  mapped.range = {2.05, 2.0, kInf, kNaN, 2.0};
  EXPECT_EQ(nearest_unmapped_ahead(scan, mapped, deg_to_rad(20.0), 0.15), kInf);
  scan.range[1] = 1.2;  // something in front of the wall
  EXPECT_EQ(nearest_unmapped_ahead(scan, mapped, deg_to_rad(20.0), 0.15), 1.2);
  EXPECT_EQ(nearest_unmapped_ahead(scan, mapped, deg_to_rad(2.0), 0.15), kInf);  // that ray is not ahead
  scan.range[2] = kNaN;  // too near where the map has nothing
  EXPECT_TRUE(std::isnan(nearest_unmapped_ahead(scan, mapped, deg_to_rad(20.0), 0.15)));
}

// A bumper raises its event once per press: on the rising edge, not while held.
TEST(Interpreter, BumperPressIsARisingEdge) {
  Interpreter interpreter;
  std::vector<conditioning::Event> events;
  SensorFrame frame = frame_at(100.0);
  frame.bumpers = {false, false, true};
  interpreter.interpret(frame, events);
  interpreter.interpret(frame, events);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].type, EventType::kHitRight);
  frame.bumpers = {false, false, false};
  interpreter.interpret(frame, events);
  frame.bumpers = {true, false, true};
  interpreter.interpret(frame, events);
  ASSERT_EQ(events.size(), 3u);
  EXPECT_EQ(events[1].type, EventType::kHitLeft);
  EXPECT_EQ(events[2].type, EventType::kHitRight);
}

// Presses of a bumper, or drops of a wheel, flickering every 0.1 s over a second.
std::vector<conditioning::Event> flickering(double bump_rearm_time) {
  InterpreterConfig config;
  config.bump_rearm_time = bump_rearm_time;
  Interpreter interpreter(config);
  std::vector<conditioning::Event> events;
  for (int k = 0; k < 10; ++k) {
    SensorFrame frame = frame_at(100.0 + 0.1 * k);
    const bool on = k % 2 == 0;
    frame.bumpers = {on, false, false};
    frame.wheels_dropped = {on, false};
    interpreter.interpret(frame, events);
  }
  return events;
}

// By the thesis's rule every press is an event; with a re-arm time a flickering contact is one press.
TEST(Interpreter, BumpRearmTimeMakesAFlickerOnePress) {
  EXPECT_EQ(flickering(0.0).size(), 10u);  // five presses of the left bumper, five drops
  const std::vector<conditioning::Event> debounced = flickering(0.5);
  ASSERT_EQ(debounced.size(), 2u);
  EXPECT_EQ(debounced[0].type, EventType::kHitLeft);
  EXPECT_EQ(debounced[1].type, EventType::kDanger);
  // Released for longer than the re-arm time, each press counts again.
  EXPECT_EQ(flickering(0.05).size(), 10u);
}

// A wheel entering a hazard raises "I am in danger", with the robot's pose and the time.
TEST(Interpreter, WheelDropRaisesDanger) {
  Interpreter interpreter;
  std::vector<conditioning::Event> events;
  SensorFrame frame = frame_at(3600.5);
  frame.pose = Pose2(1, 2, 0.5);
  frame.wheels_dropped = {false, true};
  interpreter.interpret(frame, events);
  frame.wheels_dropped = {true, true};
  interpreter.interpret(frame, events);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].type, EventType::kDanger);
  EXPECT_EQ(events[0].robot.p_W, Eigen::Vector2d(1, 2));
  EXPECT_DOUBLE_EQ(events[0].time.second_of_day, 3600.5);
}

// Driving at a wall closer than the threshold, at the speed the ranges shrink by, is "I approach something".
TEST(Interpreter, DrivingAtAnObstacleIsApproach) {
  Interpreter interpreter;
  std::vector<conditioning::Event> events;
  for (int i = 0; i < 14; ++i) {
    const double t = 0.1 * i;
    const DepthScan scan = wall_scan(t, 1.5 - 0.05 * i);  // closing at 0.5 m/s, under 1 m from i = 11
    SensorFrame frame = frame_at(t);
    frame.velocity = {0.5, 0.0};
    frame.depth = &scan;
    interpreter.interpret(frame, events);
  }
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].type, EventType::kApproach);
}

// The scans at which "I approach something" is raised, the robot driving at `speed` [m/s], a scan every
// 0.1 s, at an obstacle 0.9 m ahead that comes `step` [m] closer in each scan `closing(i)` says, and stays
// put otherwise.
std::vector<int> approach_scans(const InterpreterConfig& config, int scans, const auto& closing,
                                double speed = 0.5, double step = 0.01) {
  Interpreter interpreter(config);
  std::vector<conditioning::Event> events;
  std::vector<int> raised;
  double range = 0.9;
  for (int i = 0; i < scans; ++i) {
    if (i > 0 && closing(i)) range -= step;
    const double t = 0.1 * i;
    const DepthScan scan = wall_scan(t, range);
    SensorFrame frame = frame_at(t);
    frame.velocity = {speed, 0.0};
    frame.depth = &scan;
    const std::size_t before = events.size();
    interpreter.interpret(frame, events);
    if (events.size() > before) raised.push_back(i);
  }
  return raised;
}

// A depth rule fires once its condition has held in consecutive_scans scans in a row (2 by default), not on
// the first scan that meets it: closing from scan 1 on, the event comes at scan 2.
TEST(Interpreter, DepthRuleFiresAfterConsecutiveScans) {
  const auto always = [](int) { return true; };
  EXPECT_EQ(approach_scans({}, 5, always), std::vector<int>{2});
  InterpreterConfig one;
  one.consecutive_scans = 1;
  EXPECT_EQ(approach_scans(one, 5, always), std::vector<int>{1});
  InterpreterConfig three;
  three.consecutive_scans = 3;
  EXPECT_EQ(approach_scans(three, 5, always), std::vector<int>{3});
}

// A depth rule fires again only after its condition has been false for rearm_time (2 s): closing in scans
// 1 to 4 and again from scan `again` on, a second event comes only when the condition was false for 2 s.
TEST(Interpreter, DepthRuleRearmsAfterTwoQuietSeconds) {
  const auto closing_from = [](int again) { return [again](int i) { return i <= 4 || i >= again; }; };
  EXPECT_EQ(approach_scans({}, 40, closing_from(15)), std::vector<int>{2});        // false for 1.1 s
  EXPECT_EQ(approach_scans({}, 40, closing_from(30)), (std::vector<int>{2, 31}));  // false for 2.6 s
}

// "I approach something" needs the robot to drive forward at approach_min_speed (0.05 m/s) or faster.
TEST(Interpreter, ApproachNeedsTheMinimumSpeed) {
  const auto always = [](int) { return true; };
  EXPECT_TRUE(approach_scans({}, 5, always, 0.04, 0.004).empty());
  EXPECT_EQ(approach_scans({}, 5, always, 0.06, 0.006), std::vector<int>{2});
}

// A range that changes by more than max_jump (0.3 m) between scans is another obstacle, not a motion: at
// 4 m/s towards something 0.4 m closer each scan, nothing is raised; 0.2 m closer each scan at 2 m/s is an
// approach.
TEST(Interpreter, AJumpInRangeIsNoMotion) {
  const auto always = [](int) { return true; };
  EXPECT_TRUE(approach_scans({}, 3, always, 4.0, 0.4).empty());
  EXPECT_EQ(approach_scans({}, 3, always, 2.0, 0.2), std::vector<int>{2});
}

// Something closing in much faster than the robot drives is "something approaches me".
TEST(Interpreter, FastClosingIsApproached) {
  Interpreter interpreter;
  std::vector<conditioning::Event> events;
  for (int i = 0; i < 10; ++i) {
    const double t = 0.1 * i;
    const DepthScan scan = wall_scan(t, 3.0 - 0.15 * i);  // closing at 1.5 m/s while the robot stands
    SensorFrame frame = frame_at(t);
    frame.depth = &scan;
    interpreter.interpret(frame, events);
  }
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].type, EventType::kApproached);
}

// Standing still before a still wall raises nothing; nor does turning on the spot.
TEST(Interpreter, StillOrTurningRaisesNothing) {
  Interpreter interpreter;
  std::vector<conditioning::Event> events;
  for (int i = 0; i < 20; ++i) {
    const double t = 0.1 * i;
    const DepthScan scan = wall_scan(t, i < 10 ? 0.8 : 0.8 - 0.1 * (i - 10));
    SensorFrame frame = frame_at(t);
    frame.velocity = {0.0, i < 10 ? 0.0 : 1.5};
    frame.depth = &scan;
    interpreter.interpret(frame, events);
  }
  EXPECT_TRUE(events.empty());
}

// The nearest range ahead ignores rays outside the half angle; NaN (too near) wins over any range.
TEST(Interpreter, NearestRangeAhead) {
  DepthScan scan;
  scan.angle = {deg_to_rad(-25), deg_to_rad(0), deg_to_rad(25)};
  scan.range = {0.6, 2.0, 0.7};
  EXPECT_DOUBLE_EQ(nearest_range_ahead(scan, deg_to_rad(20)), 2.0);
  EXPECT_DOUBLE_EQ(nearest_range_ahead(scan, deg_to_rad(30)), 0.6);
  scan.range[1] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(std::isnan(nearest_range_ahead(scan, deg_to_rad(20))));
}

}  // namespace
}  // namespace groundhog::sim
