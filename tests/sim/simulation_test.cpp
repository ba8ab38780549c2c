#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include <groundhog/conditioning/rescorla_wagner.h>
#include <groundhog/sim/simulation.h>

namespace groundhog::sim {
namespace {

using conditioning::EventType;

constexpr double kNoon = 12 * kSecondsPerHour;

SimulationConfig with_box_at(double bearing_deg) {
  SimulationConfig config;
  config.robot.start = Pose2(0, 0, 0);
  // A narrow post 0.5 m away at the bearing, so that driving along the bearing's side touches it there.
  BoxConfig box;
  box.size = {0.1, 0.1};
  const double b = deg_to_rad(bearing_deg);
  box.placements = {Pose2(0.3 * std::cos(b), 0.3 * std::sin(b), 0.0)};
  config.world.boxes.push_back(box);
  return config;
}

// Steps with the command until the first event, or gives up after a simulated minute.
std::vector<conditioning::Event> run_until_event(Simulation& sim, const DriveCommand& command) {
  for (int i = 0; i < 3600; ++i) {
    sim.step(command);
    if (!sim.events().empty()) return {sim.events().begin(), sim.events().end()};
  }
  return {};
}

// A post at +45, 0 and -45 deg raises hit_left, hit_front and hit_right; the event position of eq. 4.2
// lands near the post, as the thesis intends.
TEST(Simulation, BumpersRaiseTheirEventsWhereTheObstacleIs) {
  const struct {
    double bearing;
    EventType type;
  } cases[] = {{45.0, EventType::kHitLeft}, {0.0, EventType::kHitFront}, {-45.0, EventType::kHitRight}};
  for (const auto& c : cases) {
    SCOPED_TRACE(c.bearing);
    const SimulationConfig config = with_box_at(c.bearing);
    Simulation sim(config, 1, WorkCalendar(), kNoon);
    // Creep along the bearing: straight for 0 deg, else forward so the post comes to the side.
    const std::vector<conditioning::Event> events = run_until_event(sim, {0.1, 0.0});
    ASSERT_FALSE(events.empty());
    EXPECT_EQ(events[0].type, c.type);
    const Eigen::Vector2d at = conditioning::event_position(events[0].robot, events[0].type, {});
    const Eigen::Vector2d post = config.world.boxes[0].placements[0]->p_W;
    EXPECT_LT((at - post).norm(), 0.15);
  }
}

// Driving a wheel over a hole raises "I am in danger" once, and the reflex backs the robot off.
TEST(Simulation, WheelOverAHoleRaisesDangerAndBacksOff) {
  SimulationConfig config;
  config.robot.start = Pose2(0, 0, 0);
  config.world.hazards.push_back({"hole", {{0.5, -1}, {1.5, -1}, {1.5, 1}, {0.5, 1}}, {}});
  Simulation sim(config, 1, WorkCalendar(), kNoon);
  const std::vector<conditioning::Event> events = run_until_event(sim, {0.3, 0.0});
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].type, EventType::kDanger);
  EXPECT_TRUE(sim.reflex_active());
  const double at_drop = sim.true_pose().x();
  for (int i = 0; i < 240 && sim.reflex_active(); ++i) sim.step({0.3, 0.0});
  EXPECT_FALSE(sim.reflex_active());
  EXPECT_LT(sim.true_pose().x(), at_drop - 0.2);
  EXPECT_TRUE(sim.take_reflex_finished());
}

// Driving at a wall raises "I approach something" before the bump.
TEST(Simulation, DrivingAtAWallIsAnApproach) {
  SimulationConfig config;
  config.robot.start = Pose2(0, 0, 0);
  config.world.walls.push_back({{3, -3}, {3, 3}});
  Simulation sim(config, 1, WorkCalendar(), kNoon);
  const std::vector<conditioning::Event> events = run_until_event(sim, {0.4, 0.0});
  ASSERT_FALSE(events.empty());
  EXPECT_EQ(events[0].type, EventType::kApproach);
  EXPECT_LT(sim.true_pose().x(), 3.0 - 0.18);
}

// Ignoring what the map explains, driving at a wall raises nothing until the bumper; a box the map does not
// show, in the same place, is still an approach.
TEST(Simulation, IgnoringTheMapAWallIsNoApproachButABoxIs) {
  SimulationConfig config;
  config.robot.start = Pose2(0, 0, 0);
  config.interpreter.ignore_mapped = true;
  config.world.walls.push_back({{3, -3}, {3, 3}});
  Simulation walled(config, 1, WorkCalendar(), kNoon);
  const std::vector<conditioning::Event> at_wall = run_until_event(walled, {0.4, 0.0});
  ASSERT_FALSE(at_wall.empty());
  EXPECT_EQ(at_wall[0].type, EventType::kHitFront);

  config.world.walls.clear();
  BoxConfig box;
  box.size = {0.2, 6.0};
  box.placements = {Pose2(3.1, 0.0, 0.0)};
  config.world.boxes.push_back(box);
  Simulation boxed(config, 1, WorkCalendar(), kNoon);
  const std::vector<conditioning::Event> at_box = run_until_event(boxed, {0.4, 0.0});
  ASSERT_FALSE(at_box.empty());
  EXPECT_EQ(at_box[0].type, EventType::kApproach);
}

// A person walking at the standing robot is "something approaches me".
TEST(Simulation, APersonWalkingAtTheRobotApproachesIt) {
  SimulationConfig config;
  config.robot.start = Pose2(0, 0, 0);
  CrowdFlowConfig flow;
  flow.route = {{4, 0}, {-4, 0}};
  flow.spawn_rate.fill(0.02);
  flow.lateral_spread = 0.0;
  flow.speed_spread = 0.0;
  config.world.crowd_flows.push_back(flow);
  Simulation sim(config, 5, WorkCalendar(), kNoon);
  std::vector<conditioning::Event> events;
  for (int i = 0; i < 60 * 300 && events.empty(); ++i) {
    sim.step({0.0, 0.0});
    events.assign(sim.events().begin(), sim.events().end());
  }
  ASSERT_FALSE(events.empty());
  EXPECT_EQ(events[0].type, EventType::kApproached);
}

// Runs end where a scan falls due: driving in runs, the robot scans at the clock's times as it does step
// by step, and takes runs of up to the scan period in between.
TEST(Simulation, RunsScanWhenStepsWould) {
  SimulationConfig config;
  config.robot.start = Pose2(0, 0, 0);
  config.world.free_run_steps = 6;
  const auto scan_times = [&](bool runs) {
    Simulation sim(config, 1, WorkCalendar(), kNoon);
    std::vector<double> times;
    int longest = 0;
    while (sim.time() < kNoon + 10.0) {
      const double before = sim.last_scan().time;
      longest = std::max(longest, runs ? sim.run({0.3, 0.2}, 60) : (sim.step({0.3, 0.2}), 1));
      if (sim.last_scan().time != before) times.push_back(sim.last_scan().time);
    }
    return std::pair(times, longest);
  };
  const auto [stepped, one] = scan_times(false);
  const auto [run, longest] = scan_times(true);
  EXPECT_EQ(one, 1);
  EXPECT_EQ(longest, 6);  // a scan every 6 steps at 10 Hz and 60 Hz
  ASSERT_EQ(stepped.size(), 100u);
  EXPECT_EQ(run, stepped);
}

// Exact odometry by default; seeded noise makes it drift, the same way for the same seed.
TEST(Simulation, OdometryIsExactUnlessNoisy) {
  SimulationConfig config;
  config.robot.start = Pose2(0, 0, 0);
  Simulation exact(config, 1, WorkCalendar(), kNoon);
  for (int i = 0; i < 600; ++i) exact.step({0.5, 0.3});
  EXPECT_EQ(exact.pose().p_W, exact.true_pose().p_W);

  config.robot.odometry = {0.02, 0.02};
  Simulation noisy(config, 1, WorkCalendar(), kNoon);
  Simulation again(config, 1, WorkCalendar(), kNoon);
  for (int i = 0; i < 600; ++i) {
    noisy.step({0.5, 0.3});
    again.step({0.5, 0.3});
  }
  EXPECT_GT((noisy.pose().p_W - noisy.true_pose().p_W).norm(), 1e-4);
  EXPECT_EQ(noisy.pose().p_W, again.pose().p_W);
}

// A hole whose window is shut is sound floor: driving over it raises nothing; open, it raises danger.
TEST(Simulation, AHoleRaisesDangerOnlyInItsWindow) {
  for (const bool open : {false, true}) {
    SimulationConfig config;
    config.robot.start = Pose2(0, 0, 0);
    HazardConfig hole{"hole", {{0.5, -1}, {1.5, -1}, {1.5, 1}, {0.5, 1}}, {}};
    hole.window.from = open ? 11 * kSecondsPerHour : 13 * kSecondsPerHour;
    hole.window.to = hole.window.from + 2 * kSecondsPerHour;  // 11:00 to 13:00 holds noon, 13:00 on does not
    config.world.hazards.push_back(hole);
    Simulation sim(config, 1, WorkCalendar(), kNoon);
    const std::vector<conditioning::Event> events = run_until_event(sim, {0.3, 0.0});
    if (open) {
      ASSERT_EQ(events.size(), 1u);
      EXPECT_EQ(events[0].type, EventType::kDanger);
    } else {
      EXPECT_TRUE(events.empty()) << "passed the hole at x = " << sim.true_pose().x();
    }
  }
}

}  // namespace
}  // namespace groundhog::sim
