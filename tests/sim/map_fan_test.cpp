// The depth fan on the real SLAM maps of assets/: cast from the map's rectangles by walking buckets along
// each ray, it must give what b2World::RayCast gives over every fixture, bit for bit.

#include <cmath>
#include <cstring>
#include <filesystem>
#include <memory>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include <groundhog/io/map_server.h>
#include <groundhog/sim/world.h>

namespace groundhog::sim {
namespace {

constexpr double kNoon = 12 * kSecondsPerHour;

std::shared_ptr<const OccupancyGrid> asset_map(const std::string& name) {
  return std::make_shared<const OccupancyGrid>(io::load_map_server(
      std::filesystem::path(GROUNDHOG_SOURCE_DIR) / "assets" / "maps" / (name + ".yaml")));
}

bool same_ranges(const DepthScan& a, const DepthScan& b) {
  if (a.range.size() != b.range.size()) return false;
  for (std::size_t i = 0; i < a.range.size(); ++i) {
    if (std::memcmp(&a.range[i], &b.range[i], sizeof(double)) != 0) return false;
  }
  return true;
}

struct Differences {
  int scans = 0;   // scan_depth against the reference
  int mapped = 0;  // the mapped scan against scan_static_depth and scan_depth (nothing else is there)
  int hits = 0;    // rays that hit something, so that the comparison is not of empty scans
};

// Scans from `poses` uniform poses over the map (in walls and beyond its edge too) against the reference.
Differences compare_on_map(const std::string& name, UnknownSpace unknown, const DepthConfig& depth, int poses,
                           std::uint32_t seed) {
  WorldConfig config;
  config.map = asset_map(name);
  config.unknown_space = unknown;
  RobotConfig robot;
  robot.depth = depth;
  World world(config, robot, 1, WorkCalendar(), kNoon);
  const Eigen::Vector2d lo = config.map->origin() - Eigen::Vector2d(1.0, 1.0);
  const Eigen::Vector2d hi = config.map->origin() + config.map->size() + Eigen::Vector2d(1.0, 1.0);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> x(lo.x(), hi.x()), y(lo.y(), hi.y()), theta(-kPi, kPi);
  Differences d;
  DepthScan fast, mapped, reference, static_only;
  for (int i = 0; i < poses; ++i) {
    world.set_robot_pose(Pose2(x(rng), y(rng), theta(rng)));
    world.scan_depth(fast, &mapped);
    world.scan_depth_reference(reference);
    world.scan_static_depth(static_only);
    if (!same_ranges(fast, reference)) ++d.scans;
    if (!same_ranges(mapped, static_only) || !same_ranges(mapped, fast)) ++d.mapped;
    for (double r : reference.range) d.hits += std::isfinite(r) ? 1 : 0;
  }
  return d;
}

class MapFan : public ::testing::TestWithParam<std::string> {};

// Random poses over each map, its unknown space solid and free.
TEST_P(MapFan, EqualsTheReferenceCastFromRandomPoses) {
  for (const UnknownSpace unknown : {UnknownSpace::kSolid, UnknownSpace::kPlannerOnly}) {
    SCOPED_TRACE(static_cast<int>(unknown));
    const Differences d = compare_on_map(GetParam(), unknown, DepthConfig(), 3000, 7);
    EXPECT_EQ(d.scans, 0);
    EXPECT_EQ(d.mapped, 0);
    EXPECT_GT(d.hits, 3000);
  }
}

// A fan wider than half a turn, with many rays, takes the same walk: no ray is special.
TEST_P(MapFan, WideFanEqualsTheReferenceCast) {
  DepthConfig depth;
  depth.field_of_view = deg_to_rad(300.0);
  depth.rays = 121;
  depth.max_range = 8.0;
  const Differences d = compare_on_map(GetParam(), UnknownSpace::kSolid, depth, 300, 11);
  EXPECT_EQ(d.scans, 0);
  EXPECT_EQ(d.mapped, 0);
}

// A wedge of more rays than one word of the caster's open-ray bits holds, with rays a fraction of a degree
// apart: a box whose rays cross a multiple of 64 has them in two words.
TEST_P(MapFan, DenseWedgeEqualsTheReferenceCast) {
  DepthConfig depth;
  depth.rays = 301;
  const Differences d = compare_on_map(GetParam(), UnknownSpace::kSolid, depth, 300, 13);
  EXPECT_EQ(d.scans, 0);
  EXPECT_EQ(d.mapped, 0);
  EXPECT_GT(d.hits, 9000);  // a tenth of the rays hit something
}

// Rays from the corners of cells along the grid's lines and diagonals graze the edges and corners that
// adjacent rectangles share.
TEST_P(MapFan, RaysAlongCellEdgesEqualTheReferenceCast) {
  WorldConfig config;
  config.map = asset_map(GetParam());
  RobotConfig robot;
  robot.depth.mount = Eigen::Vector2d::Zero();  // the fan's origin is the robot's: on a corner
  robot.depth.field_of_view = 0.5 * kPi;
  robot.depth.rays = 9;  // every 11.25 degrees, the grid's lines and diagonals among them
  World world(config, robot, 1, WorkCalendar(), kNoon);
  const OccupancyGrid& map = *config.map;
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> column(0, map.width()), row(0, map.height()), eighth(0, 7);
  std::uniform_int_distribution<int> offset(-1, 1);
  DepthScan fast, reference;
  int differing = 0;
  int hits = 0;
  for (int i = 0; i < 4000; ++i) {
    // On a corner, on the middle of an edge, or one float step beside a corner.
    Eigen::Vector2d p = map.origin() + map.resolution() * Eigen::Vector2d(column(rng), row(rng));
    if (i % 3 == 1) p.x() += 0.5 * map.resolution();
    if (i % 3 == 2) {
      const float fx = std::nextafter(static_cast<float>(p.x()), offset(rng) > 0 ? 1e9f : -1e9f);
      const float fy = std::nextafter(static_cast<float>(p.y()), offset(rng) > 0 ? 1e9f : -1e9f);
      p = Eigen::Vector2d(fx, fy);
    }
    world.set_robot_pose(Pose2(p.x(), p.y(), eighth(rng) * 0.25 * kPi));
    world.scan_depth(fast);
    world.scan_depth_reference(reference);
    if (!same_ranges(fast, reference)) ++differing;
    for (double r : reference.range) hits += std::isfinite(r) ? 1 : 0;
  }
  EXPECT_EQ(differing, 0);
  EXPECT_GT(hits, 4000);
}

INSTANTIATE_TEST_SUITE_P(SlamMaps, MapFan, ::testing::Values("utexas_gdc_3", "ekumen_hq_room_309", "depot"));

}  // namespace
}  // namespace groundhog::sim
