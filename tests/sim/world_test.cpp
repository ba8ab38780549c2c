#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <random>

#include <gtest/gtest.h>

#include <groundhog/sim/world.h>

namespace groundhog::sim {
namespace {

// A robot at the origin facing +x, alone unless a test adds something.
RobotConfig robot_at(const Pose2& start) {
  RobotConfig robot;
  robot.start = start;
  return robot;
}

WorldConfig box_world(const Eigen::Vector2d& centre, const Eigen::Vector2d& size = {0.3, 0.3}) {
  WorldConfig world;
  BoxConfig box;
  box.size = size;
  box.placements = {Pose2(centre.x(), centre.y(), 0.0)};
  world.boxes.push_back(box);
  return world;
}

constexpr double kNoon = 12 * kSecondsPerHour;

// Drives straight ahead until a bumper is pressed or time runs out; returns the bumpers at that moment.
std::array<bool, kBumperCount> drive_until_bump(World& world, double speed, int max_steps = 600) {
  for (int i = 0; i < max_steps; ++i) {
    world.step({speed, 0.0});
    const auto b = world.bumpers();
    if (b[0] || b[1] || b[2]) return b;
  }
  return {false, false, false};
}

// A cluttered room for the depth fan: a random map of blocked cells, closed by its border, rotated
// obstacles, walls, two boxes and a crowd walking through, so that rays end on every kind of fixture; its
// lower-left corner at `at` [m].
WorldConfig cluttered_world(const Eigen::Vector2d& at = Eigen::Vector2d::Zero()) {
  WorldConfig config;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const int width = 120;
  const int height = 80;
  std::vector<Occupancy> cells(static_cast<std::size_t>(width * height), Occupancy::kFree);
  for (Occupancy& cell : cells) {
    if (unit(rng) < 0.04) cell = Occupancy::kOccupied;
  }
  config.map = std::make_shared<const OccupancyGrid>(width, height, 0.1, at, cells);
  for (int i = 0; i < 12; ++i) {
    const Eigen::Vector2d centre = at + Eigen::Vector2d(1.0 + 10.0 * unit(rng), 1.0 + 6.0 * unit(rng));
    const Eigen::Rotation2Dd turn(kPi * unit(rng));
    ConvexObstacle obstacle;
    for (const Eigen::Vector2d& corner : {Eigen::Vector2d(-0.2, -0.1), Eigen::Vector2d(0.2, -0.1),
                                          Eigen::Vector2d(0.2, 0.1), Eigen::Vector2d(-0.2, 0.1)})
      obstacle.vertices.push_back(centre + turn * corner);
    config.obstacles.push_back(obstacle);
  }
  config.walls.push_back({at + Eigen::Vector2d(2.0, 2.0), at + Eigen::Vector2d(4.0, 3.5)});
  config.walls.push_back({at + Eigen::Vector2d(9.0, 1.0), at + Eigen::Vector2d(9.0, 6.0)});
  for (const Eigen::Vector2d& offset : {Eigen::Vector2d(5.0, 4.0), Eigen::Vector2d(7.5, 2.5)}) {
    const Eigen::Vector2d centre = at + offset;
    BoxConfig box;
    box.size = {0.6, 0.4};
    box.placements = {Pose2(centre.x(), centre.y(), 0.4)};
    config.boxes.push_back(box);
  }
  CrowdFlowConfig flow;
  flow.route = {at + Eigen::Vector2d(0.5, 4.0), at + Eigen::Vector2d(11.5, 4.0),
                at + Eigen::Vector2d(11.5, 0.5)};
  flow.spawn_rate.fill(1.0);
  flow.lateral_spread = 2.0;
  config.crowd_flows.push_back(flow);
  return config;
}

// Whether two scans hold the same ranges, bit for bit (NaN equal to NaN).
bool same_ranges(const DepthScan& a, const DepthScan& b) {
  if (a.range.size() != b.range.size() || a.angle != b.angle) return false;
  for (std::size_t i = 0; i < a.range.size(); ++i) {
    if (std::memcmp(&a.range[i], &b.range[i], sizeof(double)) != 0) return false;
  }
  return true;
}

// Scans from many poses in the cluttered room (its corner at `at`) as the crowd walks; how many differ from
// the reference.
int scans_differing_from_reference(const DepthConfig& depth, int poses,
                                   const Eigen::Vector2d& at = Eigen::Vector2d::Zero()) {
  RobotConfig robot = robot_at(Pose2(at.x() + 6.0, at.y() + 4.0, 0.0));
  robot.depth = depth;
  World world(cluttered_world(at), robot, 5, WorkCalendar(), kNoon);
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> x(at.x() + 0.2, at.x() + 11.8), y(at.y() + 0.2, at.y() + 7.8),
      theta(-kPi, kPi);
  DepthScan fast;
  DepthScan reference;
  int differing = 0;
  for (int i = 0; i < poses; ++i) {
    world.set_robot_pose(Pose2(x(rng), y(rng), theta(rng)));
    world.step({0.0, 0.0});
    world.scan_depth(fast);
    world.scan_depth_reference(reference);
    if (!same_ranges(fast, reference)) ++differing;
  }
  return differing;
}

// The scan with the static world's scan beside it, cast in one pass, gives both bit for bit as the two
// separate scans do, from many poses among the boxes and the walking crowd.
TEST(World, ScanWithTheMappedScanEqualsBothScansApart) {
  World world(cluttered_world(), robot_at(Pose2(6.0, 4.0, 0.0)), 5, WorkCalendar(), kNoon);
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> x(0.2, 11.8), y(0.2, 7.8), theta(-kPi, kPi);
  DepthScan both;
  DepthScan mapped;
  DepthScan alone;
  DepthScan static_alone;
  int differing_from_static = 0;
  for (int i = 0; i < 300; ++i) {
    world.set_robot_pose(Pose2(x(rng), y(rng), theta(rng)));
    world.step({0.0, 0.0});
    world.scan_depth(both, &mapped);
    world.scan_depth(alone);
    world.scan_static_depth(static_alone);
    ASSERT_TRUE(same_ranges(both, alone)) << "pose " << i;
    ASSERT_TRUE(same_ranges(mapped, static_alone)) << "pose " << i;
    EXPECT_EQ(mapped.time, both.time);
    if (!same_ranges(both, mapped)) ++differing_from_static;
  }
  // The boxes and people are in the way of many scans: the two scans are not trivially one.
  EXPECT_GT(differing_from_static, 30);
}

// A box straight ahead presses the front bumper only.
// A band of unknown space across a map, 1 m ahead: solid, the robot bumps into it; free or planner-only, it
// drives through to the map's edge (the planner's keeping out is the planner's own test).
TEST(World, UnknownSpaceIsSolidOnlyWhenTheWorldSaysSo) {
  const int width = 40;
  const int height = 20;
  std::vector<Occupancy> cells(static_cast<std::size_t>(width * height), Occupancy::kFree);
  for (int j = 0; j < height; ++j) {
    for (int i = 20; i < 24; ++i) cells[static_cast<std::size_t>(j * width + i)] = Occupancy::kUnknown;
  }
  WorldConfig config;
  config.map = std::make_shared<const OccupancyGrid>(width, height, 0.1, Eigen::Vector2d(0.0, 0.0), cells);
  for (const UnknownSpace space : {UnknownSpace::kSolid, UnknownSpace::kFree, UnknownSpace::kPlannerOnly}) {
    SCOPED_TRACE(static_cast<int>(space));
    config.unknown_space = space;
    World world(config, robot_at(Pose2(1.0, 1.0, 0.0)), 1, WorkCalendar(), kNoon);
    const auto b = drive_until_bump(world, 0.3, 1200);
    ASSERT_TRUE(b[static_cast<int>(Bumper::kFront)]);
    const double x = world.robot_pose().p_W.x();
    if (space == UnknownSpace::kSolid) {
      EXPECT_LT(x, 2.0);  // against the band
    } else {
      EXPECT_GT(x, 3.5);  // against the map's edge
    }
  }
}

TEST(World, BoxAheadPressesFrontBumper) {
  World world(box_world({1.0, 0.0}), robot_at(Pose2(0, 0, 0)), 1, WorkCalendar(), kNoon);
  const auto b = drive_until_bump(world, 0.3);
  EXPECT_FALSE(b[static_cast<int>(Bumper::kLeft)]);
  EXPECT_TRUE(b[static_cast<int>(Bumper::kFront)]);
  EXPECT_FALSE(b[static_cast<int>(Bumper::kRight)]);
}

// A box at +45 deg from the heading presses the left bumper, at -45 deg the right one.
TEST(World, BoxAtPlusMinus45PressesSideBumpers) {
  for (const double side : {1.0, -1.0}) {
    // The robot faces +y; a small box's corner touches it at 45 deg to the side.
    const Eigen::Vector2d at(0.0 - side * 0.175 * std::sin(kPi / 4), 0.175 * std::cos(kPi / 4));
    World world(box_world(at + Eigen::Vector2d(-side * 0.05, 0.05), {0.1, 0.1}),
                robot_at(Pose2(0, 0, kPi / 2)), 1, WorkCalendar(), kNoon);
    world.step({0.0, 0.0});
    const auto b = world.bumpers();
    SCOPED_TRACE(side > 0 ? "left" : "right");
    EXPECT_EQ(b[static_cast<int>(Bumper::kLeft)], side > 0);
    EXPECT_FALSE(b[static_cast<int>(Bumper::kFront)]);
    EXPECT_EQ(b[static_cast<int>(Bumper::kRight)], side < 0);
  }
}

// Sectors: front within +-30 deg, sides to +-90 deg, nothing behind.
TEST(World, BumperSectors) {
  const BumperConfig config;
  EXPECT_EQ(bumper_for_angle(deg_to_rad(0), config), Bumper::kFront);
  EXPECT_EQ(bumper_for_angle(deg_to_rad(29), config), Bumper::kFront);
  EXPECT_EQ(bumper_for_angle(deg_to_rad(45), config), Bumper::kLeft);
  EXPECT_EQ(bumper_for_angle(deg_to_rad(-45), config), Bumper::kRight);
  EXPECT_EQ(bumper_for_angle(deg_to_rad(-89), config), Bumper::kRight);
  EXPECT_FALSE(bumper_for_angle(deg_to_rad(135), config).has_value());
  EXPECT_FALSE(bumper_for_angle(deg_to_rad(180), config).has_value());
}

// The robot stops against a box: its centre stays a radius away from the face.
TEST(World, ContactStopsTheRobot) {
  World world(box_world({1.0, 0.0}, {0.2, 1.0}), robot_at(Pose2(0, 0, 0)), 1, WorkCalendar(), kNoon);
  for (int i = 0; i < 600; ++i) world.step({0.7, 0.0});
  EXPECT_NEAR(world.robot_pose().x(), 0.9 - 0.18, 0.02);
  EXPECT_NEAR(world.robot_velocity().v, 0.0, 0.02);
}

// A wheel over a hazard polygon is reported, and only that wheel.
TEST(World, WheelOverHazard) {
  WorldConfig config;
  config.hazards.push_back(
      {"hole", {{-1, 0.05}, {1, 0.05}, {1, 1}, {-1, 1}}, {}});  // left of the robot facing +x
  World world(config, robot_at(Pose2(0, 0, 0)), 1, WorkCalendar(), kNoon);
  const auto over = world.wheels_over_hazard();
  EXPECT_TRUE(over[0]);
  EXPECT_FALSE(over[1]);
  const auto wheels = world.wheel_positions();
  EXPECT_NEAR(wheels[0].y(), 0.115, 1e-6);
  EXPECT_NEAR(wheels[1].y(), -0.115, 1e-6);
}

// The depth fan's ranges match the geometry of a wall ahead: d / cos(angle), clipped to the range limits.
TEST(World, DepthRangesMatchAWall) {
  WorldConfig config;
  config.walls.push_back({{2.0, -5.0}, {2.0, 5.0}});
  RobotConfig robot = robot_at(Pose2(0, 0, 0));
  robot.depth.mount = Eigen::Vector2d::Zero();
  World world(config, robot, 1, WorkCalendar(), kNoon);
  DepthScan scan;
  world.scan_depth(scan);
  ASSERT_EQ(scan.range.size(), 31u);
  EXPECT_NEAR(scan.angle.front(), -deg_to_rad(28.5), 1e-9);
  EXPECT_NEAR(scan.angle.back(), deg_to_rad(28.5), 1e-9);
  for (std::size_t i = 0; i < scan.range.size(); ++i) {
    EXPECT_NEAR(scan.range[i], 2.0 / std::cos(scan.angle[i]), 1e-4) << "ray " << i;
  }
}

// Nothing within range is +inf; something nearer than the minimum range is NaN.
TEST(World, DepthOutOfRange) {
  WorldConfig config;
  config.walls.push_back({{0.4, -5.0}, {0.4, 5.0}});
  World near_world(config, robot_at(Pose2(0, 0, 0)), 1, WorkCalendar(), kNoon);
  DepthScan scan;
  near_world.scan_depth(scan);
  EXPECT_TRUE(std::isnan(scan.range[15]));
  World empty_world(WorldConfig{}, robot_at(Pose2(0, 0, 0)), 1, WorkCalendar(), kNoon);
  empty_world.scan_depth(scan);
  EXPECT_TRUE(std::isinf(scan.range[15]));
}

// The batched fan gives exactly the ranges of casting each ray through b2World::RayCast.
TEST(World, DepthFanEqualsRayByRayCasts) {
  EXPECT_EQ(scans_differing_from_reference(DepthConfig(), 3000), 0);
}

// So does a fan wider than half a turn, where no fixture may be left out for lying beside the fan.
TEST(World, WideDepthFanEqualsRayByRayCasts) {
  DepthConfig depth;
  depth.field_of_view = deg_to_rad(240.0);
  depth.rays = 61;
  EXPECT_EQ(scans_differing_from_reference(depth, 1000), 0);
}

// So does a wedge of more rays than one word of the caster's bits holds, among the boxes and the crowd.
TEST(World, DenseDepthFanEqualsRayByRayCasts) {
  DepthConfig depth;
  depth.rays = 301;
  EXPECT_EQ(scans_differing_from_reference(depth, 300), 0);
}

// And a fan whose rays all lie along one line.
TEST(World, ZeroWidthDepthFanEqualsRayByRayCasts) {
  DepthConfig depth;
  depth.field_of_view = 0.0;
  depth.rays = 5;
  EXPECT_EQ(scans_differing_from_reference(depth, 1000), 0);
}

// And short, dense rays 3 km from the world's origin, where the floats' rounding of the rays' ends is about
// a ray's spacing.
TEST(World, FarFromTheOriginDenseShortFanEqualsRayByRayCasts) {
  DepthConfig depth;
  depth.field_of_view = deg_to_rad(10.0);
  depth.rays = 500;
  depth.min_range = 0.02;
  depth.max_range = 0.3;
  EXPECT_EQ(scans_differing_from_reference(depth, 1000, Eigen::Vector2d(3000.0, 2000.0)), 0);
}

// Far from the origin the float rays turn by rounding as much as their spacing: a dense short fan turned to
// random headings over small squares' corners, so that rays graze them on either side, still gives the
// reference's ranges (the edge rays of a box's angular extent are the ones at stake).
TEST(World, FarFromTheOriginRaysGrazingCornersEqualRayByRayCasts) {
  const Eigen::Vector2d at(3000.0, 2000.0);
  WorldConfig config;
  const std::vector<Eigen::Vector2d> corners = {{0.15, 0.0}, {0.25, 0.03}, {0.27, -0.02}};
  double turn = 0.0;
  for (const Eigen::Vector2d& corner : corners) {
    ConvexObstacle square;
    const Eigen::Rotation2Dd rotation(turn);
    for (const Eigen::Vector2d& offset : {Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(0.01, 0.0),
                                          Eigen::Vector2d(0.01, 0.01), Eigen::Vector2d(0.0, 0.01)})
      square.vertices.push_back(at + corner + rotation * offset);
    config.obstacles.push_back(square);
    turn += 0.7;
  }
  RobotConfig robot = robot_at(Pose2(at.x() - 0.05, at.y(), 0.0));  // the sensor at `at`, heading 0
  robot.depth.field_of_view = deg_to_rad(10.0);
  robot.depth.rays = 500;
  robot.depth.min_range = 0.02;
  robot.depth.max_range = 0.3;
  World world(config, robot, 5, WorkCalendar(), kNoon);
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> theta(deg_to_rad(-8.0), deg_to_rad(8.0));
  DepthScan fast;
  DepthScan reference;
  int differing = 0;
  int hits = 0;
  for (int i = 0; i < 3000; ++i) {
    world.set_robot_pose(Pose2(at.x() - 0.05, at.y(), theta(rng)));
    world.scan_depth(fast);
    world.scan_depth_reference(reference);
    if (!same_ranges(fast, reference)) ++differing;
    for (double range : reference.range) hits += std::isfinite(range) ? 1 : 0;
  }
  EXPECT_EQ(differing, 0);
  EXPECT_GT(hits, 100000);
}

// The cluttered room's scans hit things, so that the comparisons above are not of empty scans.
TEST(World, ClutteredRoomScansHitThings) {
  World world(cluttered_world(), robot_at(Pose2(6.0, 4.0, 0.0)), 5, WorkCalendar(), kNoon);
  DepthScan scan;
  world.scan_depth_reference(scan);
  int hits = 0;
  for (double range : scan.range) hits += std::isfinite(range) ? 1 : 0;
  EXPECT_GT(hits, 10);
}

// A box is present only while its window is open: on its weekdays, from its start to its end.
TEST(World, BoxFollowsItsWindow) {
  WorldConfig config = box_world({3.0, 3.0});
  config.boxes[0].window.weekdays = {false, true, false, true, false};  // Tue, Thu
  config.boxes[0].window.from = 8 * kSecondsPerHour;
  config.boxes[0].window.to = 12 * kSecondsPerHour;
  World world(config, robot_at(Pose2(0, 0, 0)), 1, WorkCalendar(Weekday::kMonday), 9 * kSecondsPerHour);
  EXPECT_TRUE(world.boxes().empty());  // Monday
  world.skip_to(kSecondsPerDay + 7 * kSecondsPerHour + 59 * 60);
  EXPECT_TRUE(world.boxes().empty());  // Tuesday 07:59
  world.skip_to(kSecondsPerDay + 8 * kSecondsPerHour);
  EXPECT_EQ(world.boxes().size(), 1u);  // Tuesday 08:00
  world.skip_to(kSecondsPerDay + 12 * kSecondsPerHour);
  EXPECT_TRUE(world.boxes().empty());  // Tuesday 12:00
  world.skip_to(3 * kSecondsPerDay + 11 * kSecondsPerHour);
  EXPECT_EQ(world.boxes().size(), 1u);  // Thursday 11:00
}

// A box that advances on a trigger moves through its placements and stays on the last.
TEST(World, BoxAdvancesOnItsTrigger) {
  WorldConfig config = box_world({1.45, 2.29});
  config.boxes[0].placements.push_back(Pose2(2.47, 2.29, 0));
  config.boxes[0].advance_on = "back_at_start";
  World world(config, robot_at(Pose2(0, 0, 0)), 1, WorkCalendar(), kNoon);
  world.fire_trigger("something_else");
  EXPECT_NEAR(world.boxes()[0].pose.x(), 1.45, 1e-6);
  world.fire_trigger("back_at_start");
  EXPECT_NEAR(world.boxes()[0].pose.x(), 2.47, 1e-6);
  world.fire_trigger("back_at_start");
  EXPECT_NEAR(world.boxes()[0].pose.x(), 2.47, 1e-6);
}

constexpr int kRoomDriveSteps = 2 * 3600 * 60;

// A 6 m x 4 m room of walls with a 1 m block in it.
WorldConfig furnished_room(bool skip_free_steps = true) {
  WorldConfig config;
  const std::vector<Eigen::Vector2d> corners = {{0, 0}, {6, 0}, {6, 4}, {0, 4}};
  for (int i = 0; i < 4; ++i) config.walls.push_back({corners[i], corners[(i + 1) % 4]});
  config.obstacles.push_back({{{2.5, 1.5}, {3.5, 1.5}, {3.5, 2.5}, {2.5, 2.5}}});
  config.skip_free_steps = skip_free_steps;
  return config;
}

// A room of walls, driven at random for two simulated hours at up to top speed, with free steps or Box2D
// stepping every step: the robot never leaves it, never ends up inside the furniture, and comes no nearer
// a wall than Box2D's slop lets it. Returns the free steps taken.
std::int64_t drive_the_furnished_room(bool skip_free_steps) {
  World world(furnished_room(skip_free_steps), robot_at(Pose2(1, 1, 0)), 7, WorkCalendar(), kNoon);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> v(-0.7, 0.7), w(-3.1, 3.1);
  DriveCommand command;
  for (int i = 0; i < kRoomDriveSteps; ++i) {
    if (i % 90 == 0) command = {v(rng), w(rng)};
    world.step(command);
    const Pose2 p = world.robot_pose();
    const double to_wall = std::min({p.x(), 6 - p.x(), p.y(), 4 - p.y()});
    const bool in_block = p.x() > 2.5 && p.x() < 3.5 && p.y() > 1.5 && p.y() < 2.5;
    EXPECT_GT(to_wall, 0.18 - 0.02) << "through a wall at step " << i;  // at most Box2D's slop inside
    EXPECT_FALSE(in_block) << "inside the obstacle at step " << i;
    if (::testing::Test::HasFailure()) break;
  }
  return world.free_step_count();
}

TEST(World, LongRandomDriveNeverTunnels) { EXPECT_EQ(drive_the_furnished_room(false), 0); }

// With free steps, Box2D still steps whenever a wall or the block is near.
TEST(World, FreeStepsNeverTunnel) {
  const std::int64_t free_steps = drive_the_furnished_room(true);
  EXPECT_GT(free_steps, 0);
  EXPECT_LT(free_steps, kRoomDriveSteps);
}

// The same scenario and seed give the same trajectory, bit for bit.
TEST(World, SameSeedSameTrajectory) {
  const auto run = [] {
    WorldConfig config = box_world({2.0, 0.3});
    CrowdFlowConfig flow;
    flow.route = {{-3, -1}, {3, 1}};
    flow.spawn_rate.fill(0.5);
    config.crowd_flows.push_back(flow);
    World world(config, robot_at(Pose2(0, 0, 0.3)), 42, WorkCalendar(), kNoon);
    std::uint64_t hash = 1469598103934665603ull;
    for (int i = 0; i < 3000; ++i) {
      world.step({0.5, i % 200 < 100 ? 0.4 : -0.4});
      const Pose2 p = world.robot_pose();
      for (double value : {p.x(), p.y(), p.theta}) {
        std::uint64_t bits;
        std::memcpy(&bits, &value, sizeof bits);
        hash = (hash ^ bits) * 1099511628211ull;
      }
    }
    return hash;
  };
  EXPECT_EQ(run(), run());
}

// The crowd is where its flow puts it, whether the world stepped to a time or skipped there.
TEST(World, CrowdStepsAndSkipsAlike) {
  WorldConfig config;
  CrowdFlowConfig flow;
  flow.route = {{0, 5}, {10, 5}, {10, 0}};
  flow.spawn_rate.fill(0.5);
  config.crowd_flows.push_back(flow);
  const double start = kNoon;
  World stepped(config, robot_at(Pose2(0, 0, 0)), 9, WorkCalendar(), start);
  for (int i = 0; i < 1800; ++i) stepped.step({0.0, 0.0});
  World skipped(config, robot_at(Pose2(0, 0, 0)), 9, WorkCalendar(), start);
  skipped.skip_to(stepped.time());
  ASSERT_GT(stepped.people().size(), 3u);
  ASSERT_EQ(stepped.people().size(), skipped.people().size());
  for (std::size_t i = 0; i < stepped.people().size(); ++i) {
    EXPECT_EQ(stepped.people()[i].id, skipped.people()[i].id);
    EXPECT_EQ(stepped.people()[i].p_W, skipped.people()[i].p_W);
  }
}

// A long corridor with a flow walking its length past a robot standing at one end.
WorldConfig long_crowded_corridor(double person_body_margin) {
  WorldConfig config;
  config.walls = {{{-2.0, -2.0}, {60.0, -2.0}}, {{-2.0, 2.0}, {60.0, 2.0}}};
  CrowdFlowConfig flow;
  flow.route = {{58.0, 0.0}, {-1.5, 0.0}};
  flow.spawn_rate.fill(0.3);
  flow.lateral_spread = 1.2;
  config.crowd_flows.push_back(flow);
  config.person_body_margin = person_body_margin;
  return config;
}

// People far from the robot have no Box2D body; those within the depth's reach have one.
TEST(World, OnlyPeopleNearTheRobotHaveBodies) {
  World world(long_crowded_corridor(1.0), robot_at(Pose2(0, 0, 0)), 4, WorkCalendar(), kNoon);
  world.skip_to(kNoon + 600.0);
  int near = 0;
  for (const PersonState& person : world.people()) near += person.p_W.norm() < 4.3 ? 1 : 0;
  ASSERT_GT(world.people().size(), 10u);
  EXPECT_GE(world.person_body_count(), near);
  EXPECT_LT(world.person_body_count(), static_cast<int>(world.people().size()) / 2);
}

// What a drive through the crowded corridor did: the poses after each step and every sixth step's scan,
// and how many steps some people had no body, the robot was bumped, or were free steps.
struct CorridorDrive {
  std::vector<double> trace;
  int some_without_body = 0;
  int bumped = 0;
  std::int64_t free_steps = 0;
};

// The robot driving at random through the crowd walking at it, four minutes, kept to the corridor.
CorridorDrive drive_the_corridor(const WorldConfig& config) {
  World world(config, robot_at(Pose2(0, 0, 0)), 4, WorkCalendar(), kNoon);
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> v(0.0, 0.5), w(-1.0, 1.0);
  CorridorDrive drive;
  DepthScan scan;
  DriveCommand command;
  for (int i = 0; i < 60 * 240; ++i) {
    if (i % 120 == 0) command = {v(rng), w(rng)};
    const Pose2 pose = world.robot_pose();
    if (pose.x() > 50.0 || std::abs(pose.y()) > 1.2) command = {-0.2, 0.0};  // keep to the corridor
    world.step(command);
    const Pose2 after = world.robot_pose();
    drive.trace.insert(drive.trace.end(), {after.x(), after.y(), after.theta});
    drive.some_without_body += world.person_body_count() < static_cast<int>(world.people().size()) ? 1 : 0;
    const auto pressed = world.bumpers();
    drive.bumped += pressed[0] || pressed[1] || pressed[2] ? 1 : 0;
    if (i % 6 == 5) {
      world.scan_depth(scan);
      drive.trace.insert(drive.trace.end(), scan.range.begin(), scan.range.end());
    }
  }
  drive.free_steps = world.free_step_count();
  return drive;
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

// The robot drives through the crowd walking at it: with bodies only near it, it moves and senses exactly
// as with a body for everyone, bit for bit.
TEST(World, BodiesOnlyNearTheRobotChangeNothing) {
  const CorridorDrive near_only = drive_the_corridor(long_crowded_corridor(1.0));
  EXPECT_GT(near_only.some_without_body, 60 * 120) << "most of the time, some people should have no body";
  const CorridorDrive everyone =
      drive_the_corridor(long_crowded_corridor(std::numeric_limits<double>::infinity()));
  EXPECT_EQ(everyone.some_without_body, 0);
  EXPECT_TRUE(same_bits(near_only.trace, everyone.trace));
}

// With free steps, the robot driving at random through the crowded corridor (people pushing it, walls
// beside it) moves and senses as with Box2D stepping every step, bit for bit here, while one step in nine
// or so is a free one (the people are near it most of the time).
TEST(World, FreeStepsMoveTheRobotAsBox2DSteps) {
  WorldConfig config = long_crowded_corridor(1.0);
  config.skip_free_steps = false;
  const CorridorDrive exact = drive_the_corridor(config);
  EXPECT_GT(exact.bumped, 0) << "the drive should meet people";
  EXPECT_EQ(exact.free_steps, 0);
  config.skip_free_steps = true;
  const CorridorDrive free = drive_the_corridor(config);
  EXPECT_GT(free.free_steps, 60 * 240 / 20);
  EXPECT_TRUE(same_bits(exact.trace, free.trace));
}

// Driving along a wall 5 cm from it, the robot has a contact with the wall all the way (their boxes overlap)
// that never touches: its steps are free, and it moves as with Box2D stepping every step, bit for bit.
TEST(World, StepsBesideAWallAreFree) {
  const auto drive = [](bool skip_free_steps) {
    WorldConfig config;
    config.walls.push_back({{-1.0, 0.0}, {20.0, 0.0}});
    config.skip_free_steps = skip_free_steps;
    World world(config, robot_at(Pose2(0.0, 0.18 + 0.05, 0.0)), 1, WorkCalendar(), kNoon);
    std::vector<double> trace;
    for (int i = 0; i < 60 * 20; ++i) {
      world.step({0.5, 0.0});
      const Pose2 p = world.robot_pose();
      trace.insert(trace.end(), {p.x(), p.y(), p.theta});
      EXPECT_FALSE(world.bumpers()[0] || world.bumpers()[1] || world.bumpers()[2]);
    }
    return std::pair(trace, world.free_step_count());
  };
  const auto [exact, none] = drive(false);
  const auto [free, free_steps] = drive(true);
  EXPECT_EQ(none, 0);
  EXPECT_GE(free_steps, 60 * 20 - 2);  // the first step pairs the fixtures made at the start
  EXPECT_TRUE(same_bits(exact, free));
}

// Driving at random in the furnished room, near its walls and its block much of the time, the robot moves
// as with Box2D stepping every step, bit for bit.
TEST(World, FreeStepsInTheFurnishedRoomAreBox2DSteps) {
  const auto drive = [](bool skip_free_steps) {
    World world(furnished_room(skip_free_steps), robot_at(Pose2(1, 1, 0)), 7, WorkCalendar(), kNoon);
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> v(-0.7, 0.7), w(-3.1, 3.1);
    DriveCommand command;
    std::vector<double> trace;
    int pressed = 0;
    for (int i = 0; i < 60 * 900; ++i) {
      if (i % 90 == 0) command = {v(rng), w(rng)};
      world.step(command);
      const Pose2 p = world.robot_pose();
      trace.insert(trace.end(), {p.x(), p.y(), p.theta});
      const auto bumpers = world.bumpers();
      pressed += bumpers[0] || bumpers[1] || bumpers[2] ? 1 : 0;
    }
    EXPECT_GT(pressed, 0) << "the drive should hit the walls";
    return trace;
  };
  EXPECT_TRUE(same_bits(drive(false), drive(true)));
}

// In open space, a run of six steps moves the robot as six free steps with the same command do, bit for bit,
// and its clock as far.
TEST(World, RunMovesTheRobotAsItsSteps) {
  WorldConfig config;
  World stepped(config, robot_at(Pose2(0, 0, 0.2)), 1, WorkCalendar(), kNoon);
  World run(config, robot_at(Pose2(0, 0, 0.2)), 1, WorkCalendar(), kNoon);
  stepped.step({0.3, 0.1});  // both past the first step, which pairs the fixtures made at the start
  run.step({0.3, 0.1});
  for (int i = 0; i < 6; ++i) stepped.step({0.5, 0.8});  // the command ramps up within the run
  ASSERT_EQ(run.run_free({0.5, 0.8}, 6), 6);
  EXPECT_EQ(run.time(), stepped.time());
  const Pose2 a = stepped.robot_pose();
  const Pose2 b = run.robot_pose();
  EXPECT_TRUE(same_bits({a.x(), a.y(), a.theta}, {b.x(), b.y(), b.theta}));
  EXPECT_EQ(run.robot_command().v, stepped.robot_command().v);
}

// Runs are refused where something could touch the robot in them: a wall within its travel, a hazard
// within the wheels' reach; and they are never longer than Box2D's margin lets the robot drive.
TEST(World, NoRunWhereSomethingIsWithinReach) {
  const auto longest_run = [](WorldConfig config) {
    World world(config, robot_at(Pose2(0, 0, 0)), 1, WorkCalendar(), kNoon);
    world.step({});
    return world.run_free({0.7, 0.0}, kMaxFreeRunSteps);
  };
  WorldConfig open;
  EXPECT_EQ(longest_run(open), 8);  // 8 steps at 0.7 m/s come within 0.005 m of the 0.1 m margin
  WorldConfig wall;
  wall.walls.push_back({{-1.0, -0.2}, {5.0, -0.2}});  // 2 cm from the robot's side
  EXPECT_EQ(longest_run(wall), 0);
  WorldConfig hazard;
  hazard.hazards.push_back(
      {"hole", {{-1.0, 0.2}, {1.0, 0.2}, {1.0, 1.0}, {-1.0, 1.0}}, {}});  // beside a wheel
  EXPECT_EQ(longest_run(hazard), 0);
  WorldConfig config = open;
  config.skip_free_steps = false;
  EXPECT_EQ(longest_run(config), 0);
}

// Driving at random in the furnished room in runs wherever they are allowed, the robot never goes through
// a wall or into the block, and most of its steps are taken in runs.
TEST(World, RunsNeverTunnel) {
  World world(furnished_room(), robot_at(Pose2(1, 1, 0)), 7, WorkCalendar(), kNoon);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> v(-0.7, 0.7), w(-3.1, 3.1);
  DriveCommand command;
  std::int64_t steps = 0;
  std::int64_t in_runs = 0;
  int pressed = 0;
  for (std::int64_t next_command = 0; steps < kRoomDriveSteps;) {
    if (steps >= next_command) {
      command = {v(rng), w(rng)};
      next_command += 90;
    }
    const int run = world.run_free(command, 6);
    if (run == 0) world.step(command);
    steps += std::max(run, 1);
    in_runs += run;
    const Pose2 p = world.robot_pose();
    const double to_wall = std::min({p.x(), 6 - p.x(), p.y(), 4 - p.y()});
    const bool in_block = p.x() > 2.5 && p.x() < 3.5 && p.y() > 1.5 && p.y() < 2.5;
    EXPECT_GT(to_wall, 0.18 - 0.02) << "through a wall at step " << steps;
    EXPECT_FALSE(in_block) << "inside the obstacle at step " << steps;
    const auto bumpers = world.bumpers();
    pressed += bumpers[0] || bumpers[1] || bumpers[2] ? 1 : 0;
    if (::testing::Test::HasFailure()) break;
  }
  EXPECT_GT(pressed, 0) << "the drive should hit the walls";
  EXPECT_GT(in_runs, steps / 2);
  EXPECT_LT(in_runs, steps);
}

// People are bodies: one walking into the standing robot pushes it and presses a bumper.
TEST(World, PeopleBumpIntoTheRobot) {
  WorldConfig config;
  CrowdFlowConfig flow;
  flow.route = {{3, 0}, {-3, 0}};  // walks straight at the robot's front
  flow.spawn_rate.fill(0.01);
  flow.lateral_spread = 0.0;
  flow.speed_spread = 0.0;
  config.crowd_flows.push_back(flow);
  World world(config, robot_at(Pose2(0, 0, 0)), 3, WorkCalendar(), kNoon);
  bool front = false;
  for (int i = 0; i < 60 * 600 && !front; ++i) {
    world.step({0.0, 0.0});
    front = world.bumpers()[static_cast<int>(Bumper::kFront)];
  }
  EXPECT_TRUE(front);
}

// A box whose window has weeks [1, 2] stands through the first two weeks of a calendar that starts on a
// Wednesday (days 0..7) and is gone from the third week's Monday (day 8).
TEST(World, BoxStandsOnlyInItsWeeks) {
  WorldConfig config = box_world({3.0, 3.0});
  config.boxes[0].window.weeks = {1, 2};
  World world(config, robot_at(Pose2(0, 0, 0)), 1, WorkCalendar(Weekday::kWednesday), kNoon);
  EXPECT_EQ(world.boxes().size(), 1u);  // day 0, a Wednesday of week 1
  world.skip_to(WorkCalendar::start_of_day(7) + kNoon);
  EXPECT_EQ(world.boxes().size(), 1u);  // Friday of week 2
  world.skip_to(WorkCalendar::start_of_day(8) + kNoon);
  EXPECT_TRUE(world.boxes().empty());  // Monday of week 3
}

// A box whose window runs from calendar day 2 to day 3 stands on days 1 and 2 (0-based) only.
TEST(World, BoxStandsFromItsFirstToItsLastDay) {
  WorldConfig config = box_world({3.0, 3.0});
  config.boxes[0].window.first_day = 2;
  config.boxes[0].window.last_day = 3;
  World world(config, robot_at(Pose2(0, 0, 0)), 1, WorkCalendar(), kNoon);
  EXPECT_TRUE(world.boxes().empty());
  world.skip_to(WorkCalendar::start_of_day(1) + kNoon);
  EXPECT_EQ(world.boxes().size(), 1u);
  world.skip_to(WorkCalendar::start_of_day(2) + kNoon);
  EXPECT_EQ(world.boxes().size(), 1u);
  world.skip_to(WorkCalendar::start_of_day(3) + kNoon);
  EXPECT_TRUE(world.boxes().empty());
}

// A hazard is under a wheel only while its window is open: a spill on calendar day 2, 09:00 to 10:00.
TEST(World, HazardIsThereOnlyInItsWindow) {
  WorldConfig config;
  HazardConfig spill{"spill", {{-1, 0.05}, {1, 0.05}, {1, 1}, {-1, 1}}, {}};  // under the left wheel
  spill.window.first_day = 2;
  spill.window.last_day = 2;
  spill.window.from = 9 * kSecondsPerHour;
  spill.window.to = 10 * kSecondsPerHour;
  config.hazards.push_back(spill);
  World world(config, robot_at(Pose2(0, 0, 0)), 1, WorkCalendar(), 9.5 * kSecondsPerHour);
  EXPECT_FALSE(world.wheels_over_hazard()[0]);  // day 0
  world.skip_to(WorkCalendar::start_of_day(1) + 8.99 * kSecondsPerHour);
  EXPECT_FALSE(world.wheels_over_hazard()[0]);
  world.skip_to(WorkCalendar::start_of_day(1) + 9.5 * kSecondsPerHour);
  EXPECT_TRUE(world.wheels_over_hazard()[0]);
  world.skip_to(WorkCalendar::start_of_day(1) + 10 * kSecondsPerHour);
  EXPECT_FALSE(world.wheels_over_hazard()[0]);
  world.skip_to(WorkCalendar::start_of_day(2) + 9.5 * kSecondsPerHour);
  EXPECT_FALSE(world.wheels_over_hazard()[0]);
}

// A hazard outside its window still keeps runs from starting within the wheels' reach: it may open in the
// run, and a run is never taken where a step could drop a wheel.
TEST(World, NoRunBesideAHazardOutsideItsWindow) {
  WorldConfig config;
  HazardConfig later{"later", {{-1.0, 0.2}, {1.0, 0.2}, {1.0, 1.0}, {-1.0, 1.0}}, {}};  // beside a wheel
  later.window.first_day = 5;
  config.hazards.push_back(later);
  World world(config, robot_at(Pose2(0, 0, 0)), 1, WorkCalendar(), kNoon);
  world.step({});
  EXPECT_EQ(world.run_free({0.7, 0.0}, kMaxFreeRunSteps), 0);
}

}  // namespace
}  // namespace groundhog::sim
