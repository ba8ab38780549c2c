// world.lazy_map_fixtures: only the map's rectangles near the robot are Box2D fixtures. The robot must
// meet every wall it would meet with all of them present, and the fixtures must stay few.

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <memory>
#include <random>
#include <vector>

#include <box2d/box2d.h>
#include <gtest/gtest.h>

#include <groundhog/io/map_server.h>
#include <groundhog/sim/map_fixtures.h>
#include <groundhog/sim/static_geometry.h>
#include <groundhog/sim/world.h>

namespace groundhog::sim {
namespace {

constexpr double kNoon = 12 * kSecondsPerHour;

WorldConfig gdc_floor(bool lazy) {
  WorldConfig config;
  config.map = std::make_shared<const OccupancyGrid>(io::load_map_server(
      std::filesystem::path(GROUNDHOG_SOURCE_DIR) / "assets" / "maps" / "utexas_gdc_3.yaml"));
  config.unknown_space = UnknownSpace::kPlannerOnly;
  config.lazy_map_fixtures = lazy;
  return config;
}

RobotConfig at_the_dock() {
  RobotConfig robot;
  robot.start = Pose2(-7.4, -8.5, deg_to_rad(90.0));
  return robot;
}

// The rectangles of the SLAM floor within `reach` [m] of p (on each axis), as World makes them solid.
std::vector<Rect> rects_near(const std::vector<Rect>& rects, const Eigen::Vector2d& p, double reach) {
  std::vector<Rect> near;
  for (const Rect& r : rects) {
    if (r.min.x() - reach <= p.x() && p.x() <= r.max.x() + reach && r.min.y() - reach <= p.y() &&
        p.y() <= r.max.y() + reach)
      near.push_back(r);
  }
  return near;
}

double distance_to(const Rect& r, const Eigen::Vector2d& p) {
  const Eigen::Vector2d d = (r.min - p).cwiseMax(p - r.max).cwiseMax(0.0);
  return d.norm();
}

// A random drive at top speed on the SLAM floor, turning at random every half second and put down at a
// random free place every minute: with only the fixtures near it, the robot never sinks into a wall (a
// missing fixture would let it drive in), and it is against one often.
TEST(LazyMapFixtures, RandomDrivingNeverEntersAWall) {
  const WorldConfig config = gdc_floor(true);
  const RobotConfig robot = at_the_dock();
  World world(config, robot, 1, WorkCalendar(), kNoon);
  const std::vector<Rect> rects = merge_blocked_cells(*config.map, false);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> turn(-robot.drive.max_turn_rate, robot.drive.max_turn_rate);
  std::uniform_real_distribution<double> x(-60.0, 32.0), y(-23.0, 39.0), heading(-kPi, kPi);
  DriveCommand command{robot.drive.max_speed, 0.0};
  std::vector<Rect> near;
  int touching = 0;
  double deepest = 0.0;
  for (int i = 0; i < 60 * 60 * 10; ++i) {
    if (i % 3600 == 0) {
      Eigen::Vector2d p(x(rng), y(rng));
      while (!what_blocks(config, p, robot.radius + 0.05).empty()) p = Eigen::Vector2d(x(rng), y(rng));
      world.set_robot_pose(Pose2(p.x(), p.y(), heading(rng)));
    }
    if (i % 30 == 0) command.omega = turn(rng);
    if (i % 60 == 0) near = rects_near(rects, world.robot_pose().p_W, 2.0);
    world.step(command);
    const Eigen::Vector2d p = world.robot_pose().p_W;
    double nearest = 1e9;
    for (const Rect& r : near) nearest = std::min(nearest, distance_to(r, p));
    deepest = std::max(deepest, robot.radius - nearest);
    touching += nearest < robot.radius + 0.01 ? 1 : 0;
  }
  // Box2D lets a disc sink its linear slop (5 mm) and a little more into what it touches, never more.
  EXPECT_LT(deepest, 0.01);
  EXPECT_GT(touching, 3000);
}

// The store makes a fixture of every rectangle within 1 m of the robot, wherever it goes, and Box2D holds
// exactly the fixtures it counts.
TEST(LazyMapFixtures, EveryRectangleNearTheRobotHasAFixture) {
  const WorldConfig config = gdc_floor(true);
  b2World world(b2Vec2(0.0f, 0.0f));
  b2BodyDef def;
  def.type = b2_staticBody;
  b2Body* ground = world.CreateBody(&def);
  const Eigen::Vector2d start(-7.4, -8.5);
  MapFixtures fixtures(config, ground, start);
  const std::vector<Rect> rects = merge_blocked_cells(*config.map, false);
  ASSERT_EQ(fixtures.rect_count(), rects.size());
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> x(-60.0, 32.0), y(-23.0, 39.0), heading(-kPi, kPi);
  Eigen::Vector2d p = start;
  double theta = 0.0;
  const double step = 0.7 / 60.0;  // [m] top speed for one step
  for (int i = 0; i < 20000; ++i) {
    if (i % 2000 == 0) p = Eigen::Vector2d(x(rng), y(rng));  // a teleport
    if (i % 30 == 0) theta = heading(rng);
    p += step * Eigen::Vector2d(std::cos(theta), std::sin(theta));
    fixtures.follow(p);
    if (i % 10 != 0) continue;
    for (std::uint32_t k = 0; k < rects.size(); ++k) {
      const Rect& r = rects[k];
      const bool within = r.min.x() - 1.0 <= p.x() && p.x() <= r.max.x() + 1.0 && r.min.y() - 1.0 <= p.y() &&
                          p.y() <= r.max.y() + 1.0;
      if (within) {
        ASSERT_TRUE(fixtures.has_fixture(k)) << "step " << i << " rectangle " << k;
      }
    }
    int in_box2d = 0;
    for (const b2Fixture* f = ground->GetFixtureList(); f != nullptr; f = f->GetNext()) ++in_box2d;
    ASSERT_EQ(in_box2d, fixtures.fixture_count());
  }
}

// The fan reads the map's rectangles, not Box2D's fixtures: scans with lazy fixtures are those with all.
TEST(LazyMapFixtures, ScansAreThoseWithAllFixtures) {
  const RobotConfig robot = at_the_dock();
  World all(gdc_floor(false), robot, 1, WorkCalendar(), kNoon);
  World lazy(gdc_floor(true), robot, 1, WorkCalendar(), kNoon);
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> x(-60.0, 32.0), y(-23.0, 39.0), theta(-kPi, kPi);
  DepthScan a, b, a_mapped, b_mapped;
  for (int i = 0; i < 2000; ++i) {
    const Pose2 pose(x(rng), y(rng), theta(rng));
    all.set_robot_pose(pose);
    lazy.set_robot_pose(pose);
    all.scan_depth(a, &a_mapped);
    lazy.scan_depth(b, &b_mapped);
    ASSERT_EQ(std::memcmp(a.range.data(), b.range.data(), a.range.size() * sizeof(double)), 0) << i;
    ASSERT_EQ(std::memcmp(a_mapped.range.data(), b_mapped.range.data(), a.range.size() * sizeof(double)), 0)
        << i;
  }
}

// However far the robot goes (driving, and teleported across the floor), it holds only the fixtures near
// it: a few hundred of the map's thousands.
TEST(LazyMapFixtures, FixturesStayFew) {
  const RobotConfig robot = at_the_dock();
  World all(gdc_floor(false), robot, 1, WorkCalendar(), kNoon);
  World lazy(gdc_floor(true), robot, 1, WorkCalendar(), kNoon);
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> x(-60.0, 32.0), y(-23.0, 39.0), turn(-3.0, 3.0);
  int most = 0;
  for (int i = 0; i < 60 * 600; ++i) {
    if (i % 600 == 0) lazy.set_robot_pose(Pose2(x(rng), y(rng), 0.0));
    lazy.step({0.7, i % 60 < 30 ? turn(rng) : 0.0});
    most = std::max(most, lazy.static_fixture_count());
  }
  EXPECT_GT(most, 4);
  EXPECT_LT(most, 1500);
  EXPECT_LT(10 * most, all.static_fixture_count());
}

}  // namespace
}  // namespace groundhog::sim
