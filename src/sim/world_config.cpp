#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <groundhog/sim/robot_config.h>
#include <groundhog/sim/world_config.h>

namespace groundhog::sim {
namespace {

const std::string kBeyondTheWorld =
    "reaches beyond " + std::to_string(static_cast<int>(kMaxCoordinate)) + " m of the world's origin";

double polygon_area(const std::vector<Eigen::Vector2d>& p) {
  double twice = 0.0;
  for (std::size_t i = 0, j = p.size() - 1; i < p.size(); j = i++)
    twice += p[j].x() * p[i].y() - p[i].x() * p[j].y();
  return 0.5 * twice;
}

std::string item(std::string_view list, std::size_t i) {
  return std::string(list) + "[" + std::to_string(i) + "]";
}

void check_points(ConfigCheck& check, const std::vector<Eigen::Vector2d>& points, const std::string& key) {
  for (std::size_t i = 0; i < points.size(); ++i) check_within_world(check, points[i], item(key, i));
}

// Box2D takes it as a polygon: counter-clockwise, convex, its corners farther apart than the slop.
void check_convex(ConfigCheck& check, const ConvexObstacle& obstacle, const std::string& key) {
  const std::vector<Eigen::Vector2d>& v = obstacle.vertices;
  check.that(v.size() >= 3 && v.size() <= kMaxPolygonVertices, &obstacle.vertices, key,
             "must have 3 to 8 corners");
  check_points(check, v, key);
  if (check.failed()) return;
  check.that(polygon_area(v) >= 1e-6, &obstacle.vertices, key, "the polygon has no area");
  for (std::size_t i = 0; i < v.size() && !check.failed(); ++i) {
    const Eigen::Vector2d e1 = v[(i + 1) % v.size()] - v[i];
    const Eigen::Vector2d e2 = v[(i + 2) % v.size()] - v[(i + 1) % v.size()];
    check
        .that(e1.norm() >= kMinCornerDistance, &obstacle.vertices, key,
              "the polygon's corners must be at least 5 mm apart")
        .that(e1.x() * e2.y() - e1.y() * e2.x() > 1e-9, &obstacle.vertices, key,
              "the polygon must be convex, with no three points in a line");
  }
}

void check_box(ConfigCheck& check, const BoxConfig& box, const std::string& key) {
  check.that(box.size.x() > 0.0 && box.size.y() > 0.0, &box.size, key + ".size", "both sides must be > 0")
      .that(box.size.maxCoeff() <= kMaxCoordinate, &box.size, key + ".size",
            "a side longer than " + std::to_string(static_cast<int>(kMaxCoordinate)) + " m leaves the world")
      .that(!box.placements.empty(), &box.placements, key + ".placements", "needs at least one placement");
  for (const std::optional<Pose2>& placement : box.placements) {
    check.that(
        !placement || ((placement->p_W.cwiseAbs().array() + 0.5 * box.size.norm()) <= kMaxCoordinate).all(),
        &box.placements, key + ".placements", "the box " + kBeyondTheWorld);
  }
  check.part(find_problem(box.window), key + ".window")
      .that(box.advance_on.empty() || box.advance_on == kBackAtStart, &box.advance_on, key + ".advance_on",
            "unknown trigger '" + box.advance_on + "' (known: back_at_start)");
}

}  // namespace

std::string what_blocks(const WorldConfig& w, const Eigen::Vector2d& p, double radius) {
  if (w.map) {
    const std::optional<Eigen::Vector2i> cell = w.map->cell_of(p);
    if (!cell) return "lies off the map, beyond whose edge everything is solid";
    const Occupancy occupancy = w.map->at(cell->x(), cell->y());
    if (occupancy == Occupancy::kOccupied) return "lies on an occupied cell of the map";
    if (occupancy == Occupancy::kUnknown && w.unknown_space != UnknownSpace::kFree)
      return "lies on an unknown cell of the map, which world.unknown_space does not make free";
  }
  for (std::size_t i = 0; i < w.obstacles.size(); ++i) {
    if (distance_to_polygon(p, w.obstacles[i].vertices) < radius)
      return "puts the robot's disc across " + item("world.obstacles", i);
  }
  for (std::size_t i = 0; i < w.walls.size(); ++i) {
    if (distance_to_segment(p, w.walls[i].a, w.walls[i].b) < radius)
      return "puts the robot's disc across " + item("world.walls", i);
  }
  for (std::size_t i = 0; i < w.hazards.size(); ++i) {
    if (w.hazards[i].window.always() && point_in_polygon(p, w.hazards[i].polygon))
      return "lies in " + item("world.hazards", i) +
             ", there at every hour: the robot would drop a wheel here";
  }
  return {};
}

void check_within_world(ConfigCheck& check, const Eigen::Vector2d& p, const std::string& key) {
  check.in(p.x(), item(key, 0), -kMaxCoordinate, kMaxCoordinate)
      .in(p.y(), item(key, 1), -kMaxCoordinate, kMaxCoordinate);
}

ConfigProblem find_problem(const WorldConfig& w) {
  ConfigCheck check;
  if (w.map) {
    const Eigen::Vector2d lo = w.map->origin();
    const Eigen::Vector2d hi = lo + w.map->size();
    check.that(lo.cwiseAbs().maxCoeff() <= kMaxCoordinate && hi.cwiseAbs().maxCoeff() <= kMaxCoordinate,
               &w.map, "map", "the map " + kBeyondTheWorld + " (its origin and size)");
  }
  for (std::size_t i = 0; i < w.walls.size(); ++i) {
    const WallSegment& wall = w.walls[i];
    check_within_world(check, wall.a, item("walls", i) + ".a");
    check_within_world(check, wall.b, item("walls", i) + ".b");
    check.that((wall.a - wall.b).norm() >= 1e-6, &wall, item("walls", i), "a wall's two ends must differ");
  }
  for (std::size_t i = 0; i < w.obstacles.size(); ++i)
    check_convex(check, w.obstacles[i], item("obstacles", i));
  for (std::size_t i = 0; i < w.boxes.size(); ++i) check_box(check, w.boxes[i], item("boxes", i));
  for (std::size_t i = 0; i < w.hazards.size(); ++i) {
    const HazardConfig& hazard = w.hazards[i];
    const std::string key = item("hazards", i) + ".polygon";
    check.that(hazard.polygon.size() >= 3, &hazard.polygon, key, "must have at least 3 points");
    check_points(check, hazard.polygon, key);
    check
        .that(check.failed() || std::abs(polygon_area(hazard.polygon)) >= 1e-9, &hazard.polygon, key,
              "the polygon has no area")
        .part(find_problem(hazard.window), item("hazards", i) + ".window");
  }
  for (std::size_t i = 0; i < w.crowd_flows.size(); ++i)
    check.part(find_problem(w.crowd_flows[i]), item("crowd_flows", i));
  for (std::size_t i = 0; i < w.crowd_replays.size(); ++i)
    check.part(find_problem(w.crowd_replays[i]), item("crowd_replays", i));
  check.that(w.person_body_margin >= 0.0, &w.person_body_margin, "person_body_margin", "must be >= 0");
  check.in(w.free_run_steps, "free_run_steps", 1, kMaxFreeRunSteps);
  check.that(w.free_run_steps == 1 || w.skip_free_steps, &w.free_run_steps, "free_run_steps",
             "runs of steps need skip_free_steps: true");
  return std::move(check).problem();
}

ConfigProblem find_problem(const RobotConfig& r) {
  ConfigCheck check;
  check_within_world(check, r.start.p_W, "start");
  const DriveLimits& d = r.drive;
  const BumperConfig& b = r.bumpers;
  const DepthConfig& depth = r.depth;
  check.in(r.radius, "radius", 0.05, 2.0)
      .in(r.mass, "mass", 0.1, 1000.0)
      .in(d.max_speed, "max_speed", 0.01, 10.0)
      .degrees_in(d.max_turn_rate, "max_turn_rate_deg", 1.0, 3600.0)
      .positive(d.max_accel, "max_accel", 100.0)
      .degrees_in(d.max_turn_accel, "max_turn_accel_deg", 0.0, 36000.0, true)
      .in(d.wheel_separation, "wheel_separation", 0.01, 2.0 * r.radius)
      .degrees_in(b.front_half_width, "bumpers.front_half_width_deg", 1.0, 89.0)
      .degrees_in(b.side_limit, "bumpers.side_limit_deg", 1.0, 180.0)
      .that(b.side_limit > b.front_half_width, &b.side_limit, "bumpers.side_limit_deg",
            "side_limit_deg must exceed front_half_width_deg")
      .in(r.odometry.translation, "odometry_noise.translation", 0.0, 1.0)
      .in(r.odometry.rotation, "odometry_noise.rotation", 0.0, 1.0)
      .degrees_in(depth.field_of_view, "depth.fov_deg", 1.0, 360.0)
      .in(depth.rays, "depth.rays", 1, kMaxDepthRays)
      .in(depth.min_range, "depth.min_range", 0.0, 100.0)
      .in(depth.max_range, "depth.max_range", 0.01, 100.0)
      .that(depth.min_range < depth.max_range, &depth.min_range, "depth.min_range",
            "min_range must be below max_range")
      .in(depth.rate, "depth.rate", 0.01, 1000.0)
      .in(depth.mount.x(), "depth.mount[0]", -1.0, 1.0)
      .in(depth.mount.y(), "depth.mount[1]", -1.0, 1.0);
  return std::move(check).problem();
}

}  // namespace groundhog::sim
