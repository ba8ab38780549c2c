#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

#include <box2d/box2d.h>

#include <groundhog/sim/crowd.h>
#include <groundhog/sim/diff_drive.h>
#include <groundhog/sim/static_geometry.h>
#include <groundhog/sim/world.h>

namespace groundhog::sim {
namespace {

// What a fixture belongs to, kept in its user data for the sensors.
enum class FixtureKind : std::uintptr_t { kStatic = 1, kBox, kPerson, kRobot };

b2Vec2 to_b2(const Eigen::Vector2d& p) { return {static_cast<float>(p.x()), static_cast<float>(p.y())}; }
Eigen::Vector2d from_b2(const b2Vec2& p) { return {p.x, p.y}; }

FixtureKind kind_of(b2Fixture* fixture) { return static_cast<FixtureKind>(fixture->GetUserData().pointer); }

b2FixtureDef fixture_def(const b2Shape* shape, FixtureKind kind, float density = 0.0f) {
  b2FixtureDef def;
  def.shape = shape;
  def.density = density;
  def.friction = 0.3f;
  def.restitution = 0.0f;
  def.userData.pointer = static_cast<std::uintptr_t>(kind);
  return def;
}

// The closest hit of a ray that is not the robot itself.
class ClosestHit : public b2RayCastCallback {
 public:
  float ReportFixture(b2Fixture* fixture, const b2Vec2&, const b2Vec2&, float fraction) override {
    if (kind_of(fixture) == FixtureKind::kRobot) return -1.0f;  // ignore, continue
    closest = fraction;
    return fraction;  // clip the ray to this hit
  }
  float closest = 1.0f;
};

// The rays of one depth scan as Box2D segments from one origin.
struct FanRays {
  b2Vec2 origin{0.0f, 0.0f};
  std::vector<b2Vec2> ends;
  bool wedge = false;  // narrower than half a turn: nothing wholly outside the edge rays can be hit
};

// A ray's direction prepared for slab tests: the inverse of each component, infinite along an axis the ray
// does not move along.
struct RaySlab {
  float inverse[2];
  bool moves[2];
};

RaySlab ray_slab(const b2Vec2& p, const b2Vec2& q) {
  RaySlab slab{};
  const float d[2] = {q.x - p.x, q.y - p.y};
  for (int axis = 0; axis < 2; ++axis) {
    slab.moves[axis] = std::abs(d[axis]) >= 1e-12f;
    slab.inverse[axis] = slab.moves[axis] ? 1.0f / d[axis] : 0.0f;
  }
  return slab;
}

// Whether the segment p + u (q - p), u in [0, u_max], meets the box, with a slack so that rounding (here and
// in multiplying by the inverse direction) never drops a box the fixture's own ray cast would hit.
bool segment_meets(const b2Vec2& p, const RaySlab& slab, float u_max, const b2AABB& box) {
  constexpr float kSlack = 1e-4f;  // [m]
  float lo = 0.0f;
  float hi = u_max;
  const float o[2] = {p.x, p.y};
  const float l[2] = {box.lowerBound.x - kSlack, box.lowerBound.y - kSlack};
  const float u[2] = {box.upperBound.x + kSlack, box.upperBound.y + kSlack};
  for (int axis = 0; axis < 2; ++axis) {
    if (!slab.moves[axis]) {
      if (o[axis] < l[axis] || o[axis] > u[axis]) return false;
      continue;
    }
    float t0 = (l[axis] - o[axis]) * slab.inverse[axis];
    float t1 = (u[axis] - o[axis]) * slab.inverse[axis];
    if (t0 > t1) std::swap(t0, t1);
    lo = std::max(lo, t0);
    hi = std::min(hi, t1);
    if (lo > hi) return false;
  }
  return true;
}

// Casts a fan of rays without walking Box2D's tree once a ray (the walk dominated the step). The static
// fixtures near the fan come from one tree query over a box around it, kept while later fans stay inside
// that box (static fixtures never move); the boxes and people are few and are taken from their bodies. The
// fixtures whose boxes meet the fan's box and reach between its edge rays are sorted by how near they come
// to the origin, and each ray tries them nearest first until the next box lies beyond its hit. Every hit
// is the same b2Fixture::RayCast of the same segment that b2World::RayCast makes and the closest is their
// minimum, so the fractions equal b2World::RayCast's bit for bit (World::scan_depth_reference).
class FanCaster : public b2QueryCallback {
 public:
  // The closest fraction of each ray (1: no hit); `movable` are the bodies other than the static one and
  // the robot's.
  void cast(const b2World& world, std::span<const b2Body* const> movable, const FanRays& rays,
            std::vector<float>& closest) {
    closest.assign(rays.ends.size(), 1.0f);
    if (rays.ends.empty()) return;
    b2AABB fan_box;
    fan_box.lowerBound = fan_box.upperBound = rays.origin;
    for (const b2Vec2& end : rays.ends) {
      fan_box.lowerBound = b2Min(fan_box.lowerBound, end);
      fan_box.upperBound = b2Max(fan_box.upperBound, end);
    }
    if (!cached_ || !contains(cache_box_, fan_box)) {
      constexpr float kCacheMargin = 2.0f;  // [m] around the fan: a fan moved less stays inside
      cache_box_.lowerBound = fan_box.lowerBound - b2Vec2(kCacheMargin, kCacheMargin);
      cache_box_.upperBound = fan_box.upperBound + b2Vec2(kCacheMargin, kCacheMargin);
      static_.clear();
      world.QueryAABB(this, cache_box_);
      cached_ = true;
    }
    rays_ = &rays;
    fan_box_ = fan_box;
    candidates_.clear();
    for (const b2Fixture* fixture : static_) consider(fixture);
    for (const b2Body* body : movable) {
      for (const b2Fixture* f = body->GetFixtureList(); f != nullptr; f = f->GetNext()) consider(f);
    }
    std::sort(candidates_.begin(), candidates_.end(),
              [](const Candidate& a, const Candidate& b) { return a.distance < b.distance; });
    constexpr float kSlack = 1e-3f;  // [m]: a box this little beyond the hit is still tried
    const b2Vec2& p = rays.origin;
    for (std::size_t i = 0; i < rays.ends.size(); ++i) {
      const b2Vec2& q = rays.ends[i];
      const float length = (q - p).Length();
      const RaySlab slab = ray_slab(p, q);
      float nearest = 1.0f;
      for (const Candidate& c : candidates_) {
        if (c.distance > nearest * length + kSlack) break;  // this box and all later ones lie beyond
        if (!segment_meets(p, slab, nearest, c.box)) continue;
        b2RayCastInput input;
        input.p1 = p;
        input.p2 = q;
        input.maxFraction = nearest;
        b2RayCastOutput hit;
        if (c.fixture->RayCast(&hit, input, 0) && hit.fraction < nearest) nearest = hit.fraction;
      }
      closest[i] = nearest;
    }
  }

  // The static fixtures in the cache's box.
  bool ReportFixture(b2Fixture* fixture) override {
    if (kind_of(fixture) == FixtureKind::kStatic) static_.push_back(fixture);
    return true;
  }

 private:
  struct Candidate {
    const b2Fixture* fixture;
    b2AABB box;      // the fixture's own, not the tree's fattened one [m]
    float distance;  // from the origin to the box [m]
  };

  static bool contains(const b2AABB& outer, const b2AABB& inner) {
    return outer.lowerBound.x <= inner.lowerBound.x && outer.lowerBound.y <= inner.lowerBound.y &&
           inner.upperBound.x <= outer.upperBound.x && inner.upperBound.y <= outer.upperBound.y;
  }

  // A candidate if its box meets the fan's box (every ray lies in it) and reaches between the edge rays.
  void consider(const b2Fixture* fixture) {
    constexpr float kSlack = 1e-4f;  // [m], against rounding
    const b2AABB& box = fixture->GetAABB(0);
    if (box.lowerBound.x > fan_box_.upperBound.x + kSlack ||
        box.lowerBound.y > fan_box_.upperBound.y + kSlack ||
        box.upperBound.x < fan_box_.lowerBound.x - kSlack ||
        box.upperBound.y < fan_box_.lowerBound.y - kSlack)
      return;
    if (rays_->wedge && outside_wedge(box)) return;
    const b2Vec2& p = rays_->origin;
    const float dx = std::max({box.lowerBound.x - p.x, 0.0f, p.x - box.upperBound.x});
    const float dy = std::max({box.lowerBound.y - p.y, 0.0f, p.y - box.upperBound.y});
    candidates_.push_back({fixture, box, std::sqrt(dx * dx + dy * dy)});
  }

  // Whether the box lies wholly beyond the first (rightmost) or wholly beyond the last (leftmost) ray.
  bool outside_wedge(const b2AABB& box) const {
    constexpr float kSlack = 1e-4f;  // [m^2] of cross product, against rounding
    const b2Vec2& p = rays_->origin;
    const b2Vec2 right = rays_->ends.front() - p;
    const b2Vec2 left = rays_->ends.back() - p;
    const b2Vec2 corners[4] = {box.lowerBound,
                               {box.upperBound.x, box.lowerBound.y},
                               box.upperBound,
                               {box.lowerBound.x, box.upperBound.y}};
    bool beyond_right = true;
    bool beyond_left = true;
    for (const b2Vec2& corner : corners) {
      const b2Vec2 v = corner - p;
      beyond_right = beyond_right && b2Cross(right, v) < -kSlack;
      beyond_left = beyond_left && b2Cross(left, v) > kSlack;
    }
    return beyond_right || beyond_left;
  }

  const FanRays* rays_ = nullptr;
  b2AABB fan_box_{};
  std::vector<Candidate> candidates_;
  bool cached_ = false;
  b2AABB cache_box_{};
  std::vector<const b2Fixture*> static_;  // the static fixtures whose tree boxes meet cache_box_
};

// Where one step of Box2D moves a kinematic body of velocity v [m/s] from c [m] over h [s]: the float
// operations of b2Island::Solve, translation limit included, so that a person without a body stays bit for
// bit where its body would be and gets a body there.
b2Vec2 kinematic_step(b2Vec2 c, b2Vec2 v, float h) {
  const b2Vec2 translation = h * v;
  if (b2Dot(translation, translation) > b2_maxTranslationSquared)
    v *= b2_maxTranslation / translation.Length();
  c += h * v;
  return c;
}

// A person who has a body keeps it up to this much [m] beyond the reach at which it gets one.
constexpr double kPersonBodyHysteresis = 1.0;

// Solver iterations: Box2D's recommended values.
constexpr int kVelocityIterations = 8;
constexpr int kPositionIterations = 3;

}  // namespace

std::optional<Bumper> bumper_for_angle(double angle, const BumperConfig& config) {
  const double a = wrap_angle(angle);
  if (std::abs(a) <= config.front_half_width) return Bumper::kFront;
  if (a > 0.0 && a <= config.side_limit) return Bumper::kLeft;
  if (a < 0.0 && a >= -config.side_limit) return Bumper::kRight;
  return std::nullopt;
}

bool point_in_polygon(const Eigen::Vector2d& p, std::span<const Eigen::Vector2d> polygon) {
  bool inside = false;
  const std::size_t n = polygon.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Eigen::Vector2d& a = polygon[i];
    const Eigen::Vector2d& b = polygon[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) &&
        p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x()) {
      inside = !inside;
    }
  }
  return inside;
}

struct World::Impl {
  // A person of the crowds, with or without a Box2D body.
  struct PersonBody {
    std::uint64_t id;
    double radius;    // [m]
    b2Vec2 position;  // [m] where its body is, or would be while it has none
    b2Body* body;     // only while near the robot
  };
  Impl(const WorldConfig& world, const RobotConfig& robot, std::uint64_t seed, WorkCalendar cal, double start,
       double dt)
      : config(world),
        robot_config(robot),
        drive(robot.drive),
        calendar(cal),
        start_time(start),
        time_step(dt),
        b2(b2Vec2(0.0f, 0.0f)) {
    build_static();
    build_robot();
    build_boxes();
    // Bodies are given before a step: add how much nearer robot and person can come in one.
    person_reach = std::max(robot.depth.max_range + robot.depth.mount.norm(), robot.radius) +
                   world.person_body_margin + (robot.drive.max_speed + kMaxPersonSpeed) * time_step;
    for (std::size_t i = 0; i < world.crowd_flows.size(); ++i) {
      // Each flow gets its own stream, derived from the scenario's seed.
      flows.emplace_back(world.crowd_flows[i], seed + 0x9E3779B97F4A7C15ull * (i + 1), calendar);
    }
    for (const CrowdReplayConfig& replay : world.crowd_replays) replays.emplace_back(replay);
    sync_calendar_objects(false);
  }

  double now_time() const { return start_time + static_cast<double>(steps) * time_step; }

  void build_static() {
    b2BodyDef def;
    def.type = b2_staticBody;
    static_body = b2.CreateBody(&def);
    bounds.setEmpty();
    if (config.map) {
      const OccupancyGrid& map = *config.map;
      for (const Rect& rect : merge_blocked_cells(map)) {
        b2PolygonShape shape;
        const Eigen::Vector2d half = 0.5 * (rect.max - rect.min);
        shape.SetAsBox(static_cast<float>(half.x()), static_cast<float>(half.y()),
                       to_b2(0.5 * (rect.min + rect.max)), 0.0f);
        add_static(shape);
      }
      // Beyond the map's edge is unknown, and so solid: close the map with a border.
      const Eigen::Vector2d lo = map.origin();
      const Eigen::Vector2d hi = map.origin() + map.size();
      const std::array<Eigen::Vector2d, 4> corners = {lo, Eigen::Vector2d(hi.x(), lo.y()), hi,
                                                      Eigen::Vector2d(lo.x(), hi.y())};
      for (int i = 0; i < 4; ++i) add_wall(corners[i], corners[(i + 1) % 4]);
    }
    for (const WallSegment& wall : config.walls) add_wall(wall.a, wall.b);
    for (const ConvexObstacle& obstacle : config.obstacles) {
      std::vector<b2Vec2> points;
      for (const Eigen::Vector2d& v : obstacle.vertices) {
        points.push_back(to_b2(v));
        bounds.extend(v);
      }
      b2PolygonShape shape;
      shape.Set(points.data(), static_cast<int32>(points.size()));
      add_static(shape);
    }
  }

  void add_static(const b2Shape& shape) {
    const b2FixtureDef def = fixture_def(&shape, FixtureKind::kStatic);
    b2Fixture* fixture = static_body->CreateFixture(&def);
    const b2AABB box = fixture->GetAABB(0);
    bounds.extend(from_b2(box.lowerBound));
    bounds.extend(from_b2(box.upperBound));
    ++static_fixtures;
  }

  void add_wall(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    b2EdgeShape shape;
    shape.SetTwoSided(to_b2(a), to_b2(b));
    add_static(shape);
  }

  void build_robot() {
    b2BodyDef def;
    def.type = b2_dynamicBody;
    def.position = to_b2(robot_config.start.p_W);
    def.angle = static_cast<float>(robot_config.start.theta);
    def.bullet = true;  // continuous collision against everything: no tunnelling at any speed
    def.allowSleep = false;
    robot_body = b2.CreateBody(&def);
    b2CircleShape shape;
    shape.m_radius = static_cast<float>(robot_config.radius);
    const double area = kPi * robot_config.radius * robot_config.radius;
    const b2FixtureDef fixture =
        fixture_def(&shape, FixtureKind::kRobot, static_cast<float>(robot_config.mass / area));
    robot_body->CreateFixture(&fixture);
  }

  void build_boxes() {
    for (const BoxConfig& box : config.boxes) {
      b2BodyDef def;
      def.type = b2_staticBody;  // a box stands where it is put: the robot cannot push it away
      def.enabled = false;
      b2Body* body = b2.CreateBody(&def);
      b2PolygonShape shape;
      shape.SetAsBox(static_cast<float>(0.5 * box.size.x()), static_cast<float>(0.5 * box.size.y()));
      const b2FixtureDef fixture = fixture_def(&shape, FixtureKind::kBox);
      body->CreateFixture(&fixture);
      box_bodies.push_back(body);
      box_placement.push_back(0);
      place_box(box_bodies.size() - 1);
    }
  }

  void place_box(std::size_t i) {
    const std::optional<Pose2>& placement = config.boxes[i].placements[box_placement[i]];
    if (placement) box_bodies[i]->SetTransform(to_b2(placement->p_W), static_cast<float>(placement->theta));
  }

  // Boxes on or off by their windows. People: with `smooth`, each gets the velocity that brings it to where
  // its crowd puts it one step later (gathered into `next_people`); otherwise all are placed where they are
  // now.
  void sync_calendar_objects(bool smooth) {
    sync_boxes();
    if (smooth) {
      // The next step's time exactly as now_time() will give it, so that stepping and skipping agree.
      gather_people(start_time + static_cast<double>(steps + 1) * time_step, next_people);
      place_people(next_people, true);
    } else {
      gather_people(now_time(), people);
      place_people(people, false);
    }
  }

  void sync_boxes() {
    const WeekTime week_time = calendar.at(now_time());
    for (std::size_t i = 0; i < box_bodies.size(); ++i) {
      const BoxConfig& box = config.boxes[i];
      const bool on = box.window.active(week_time) && box.placements[box_placement[i]].has_value();
      if (box_bodies[i]->IsEnabled() != on) box_bodies[i]->SetEnabled(on);
    }
  }

  void gather_people(double t, std::vector<PersonState>& out) {
    out.clear();
    const WeekTime week_time = calendar.at(t);
    for (std::size_t i = 0; i < flows.size(); ++i) {
      flows[i].people_at(t, scratch);
      append_people(i, scratch, out);
    }
    for (std::size_t i = 0; i < replays.size(); ++i) {
      replays[i].people_at(week_time, scratch);
      append_people(flows.size() + i, scratch, out);
    }
  }

  static void append_people(std::size_t source, const std::vector<PersonState>& from,
                            std::vector<PersonState>& out) {
    for (PersonState person : from) {
      // Ids unique across crowds: the crowd's index in the top bits.
      person.id = (static_cast<std::uint64_t>(source) << 48) ^ person.id;
      out.push_back(person);
    }
  }

  // Both `targets` and person_bodies are in increasing id order (each crowd gives its people so, and the
  // crowd's index is in the top bits), so that one merge finds who stays, who came and who left.
  void place_people(const std::vector<PersonState>& targets, bool smooth) {
    next_person_bodies.clear();
    auto old = person_bodies.begin();
    for (const PersonState& person : targets) {
      assert(next_person_bodies.empty() || next_person_bodies.back().id < person.id);
      for (; old != person_bodies.end() && old->id < person.id; ++old) {
        if (old->body != nullptr) left.push_back(old->body);
      }
      PersonBody entry{person.id, person.radius, b2Vec2(0.0f, 0.0f), nullptr};
      if (old != person_bodies.end() && old->id == person.id) {
        entry.body = old->body;
        entry.position = old->body != nullptr ? old->body->GetPosition() : old->position;
        ++old;
      } else {
        // A newcomer starts one step back along its way, so that its first step brings it where it is.
        entry.position = to_b2(smooth ? Eigen::Vector2d(person.p_W - person.v_W * time_step) : person.p_W);
      }
      if (!smooth) entry.position = to_b2(person.p_W);
      give_or_take_body(entry);
      if (smooth) {
        const b2Vec2 velocity = to_b2((person.p_W - from_b2(entry.position)) / time_step);
        if (entry.body != nullptr) {
          entry.body->SetLinearVelocity(velocity);
        } else {
          entry.position = kinematic_step(entry.position, velocity, static_cast<float>(time_step));
        }
      } else if (entry.body != nullptr) {
        entry.body->SetTransform(entry.position, 0.0f);
        entry.body->SetLinearVelocity(b2Vec2(0.0f, 0.0f));
      }
      next_person_bodies.push_back(entry);
    }
    for (; old != person_bodies.end(); ++old) {
      if (old->body != nullptr) left.push_back(old->body);
    }
    destroy_left();
    std::swap(person_bodies, next_person_bodies);
  }

  // After the robot was moved by hand: bodies for the people now near it, none for those now far.
  void refresh_person_bodies() {
    for (PersonBody& entry : person_bodies) {
      if (entry.body != nullptr) entry.position = entry.body->GetPosition();
      give_or_take_body(entry);
    }
    destroy_left();
  }

  // A body for a person within reach of the robot, none beyond reach and the hysteresis (so that one
  // walking along the edge does not get and lose a body every step). Bodies to destroy go to `left`.
  void give_or_take_body(PersonBody& entry) {
    const double reach = person_reach + entry.radius + (entry.body != nullptr ? kPersonBodyHysteresis : 0.0);
    const Eigen::Vector2d offset = from_b2(entry.position) - from_b2(robot_body->GetPosition());
    const bool near = offset.squaredNorm() <= reach * reach;
    if (near && entry.body == nullptr) {
      entry.body = create_person(entry.position, entry.radius);
    } else if (!near && entry.body != nullptr) {
      left.push_back(entry.body);
      entry.body = nullptr;
    }
  }

  // Those who left or went far go after the newcomers came, as they always did: Box2D's tree, and so the
  // order in which it pairs fixtures, depends on the order of insertions and removals.
  void destroy_left() {
    for (b2Body* body : left) b2.DestroyBody(body);
    left.clear();
  }

  b2Body* create_person(const b2Vec2& position, double radius) {
    b2BodyDef def;
    def.type = b2_kinematicBody;  // people walk their way: the robot cannot push them
    def.position = position;
    b2Body* body = b2.CreateBody(&def);
    b2CircleShape shape;
    shape.m_radius = static_cast<float>(radius);
    const b2FixtureDef fixture = fixture_def(&shape, FixtureKind::kPerson);
    body->CreateFixture(&fixture);
    return body;
  }

  // The rays of a scan from the robot's current pose, their angles and the time written into `out`.
  const FanRays& fan_rays(DepthScan& out) {
    const DepthConfig& depth = robot_config.depth;
    const Pose2 p = pose();
    const Eigen::Vector2d origin = p.p_W + Eigen::Rotation2Dd(p.theta) * depth.mount;
    const auto rays = static_cast<std::size_t>(std::max(depth.rays, 0));
    out.time = now_time();
    out.angle.resize(rays);
    out.range.resize(rays);
    scan_rays.origin = to_b2(origin);
    scan_rays.ends.resize(rays);
    scan_rays.wedge = depth.field_of_view < kPi;
    for (int i = 0; i < depth.rays; ++i) {
      const double angle =
          depth.rays == 1 ? 0.0 : -0.5 * depth.field_of_view + depth.field_of_view * i / (depth.rays - 1);
      const Eigen::Vector2d end =
          origin + depth.max_range * Eigen::Vector2d(std::cos(p.theta + angle), std::sin(p.theta + angle));
      out.angle[static_cast<std::size_t>(i)] = angle;
      scan_rays.ends[static_cast<std::size_t>(i)] = to_b2(end);
    }
    return scan_rays;
  }

  // The ranges of `out` from the closest fractions in fan_closest.
  void fan_ranges(DepthScan& out) const {
    const DepthConfig& depth = robot_config.depth;
    for (std::size_t i = 0; i < fan_closest.size(); ++i) {
      double range = std::numeric_limits<double>::infinity();
      if (fan_closest[i] < 1.0f) {
        range = fan_closest[i] * depth.max_range;
        if (range < depth.min_range) range = std::numeric_limits<double>::quiet_NaN();
      }
      out.range[i] = range;
    }
  }

  Pose2 pose() const {
    const b2Vec2 p = robot_body->GetPosition();
    return Pose2(p.x, p.y, wrap_angle(robot_body->GetAngle()));
  }

  WorldConfig config;
  RobotConfig robot_config;
  DiffDrive drive;
  WorkCalendar calendar;
  double start_time;
  double time_step;
  std::int64_t steps = 0;
  DriveCommand command;

  b2World b2;
  b2Body* static_body = nullptr;
  b2Body* robot_body = nullptr;
  std::vector<b2Body*> box_bodies;
  std::vector<std::size_t> box_placement;
  std::vector<CrowdFlow> flows;
  std::vector<CrowdReplay> replays;
  std::vector<PersonBody> person_bodies;  // everyone present, in increasing id order
  std::vector<PersonBody> next_person_bodies;
  std::vector<b2Body*> left;             // scratch: the bodies of those who left
  std::vector<PersonState> people;       // where the crowds put everyone now
  std::vector<PersonState> next_people;  // and one step later
  std::vector<PersonState> scratch;
  Eigen::AlignedBox2d bounds;
  int static_fixtures = 0;
  // [m] from the robot's centre within which a person's body can touch the robot or meet a depth ray,
  // without the person's radius, plus the configured margin.
  double person_reach = 0.0;
  // The depth scan's scratch, kept to spare allocations.
  FanRays scan_rays;
  FanCaster fan_caster;
  std::vector<const b2Body*> movable_bodies;  // the enabled boxes and the people's bodies
  std::vector<float> fan_closest;
};

World::World(const WorldConfig& world, const RobotConfig& robot, std::uint64_t seed, WorkCalendar calendar,
             double start_time, double time_step)
    : impl_(std::make_unique<Impl>(world, robot, seed, calendar, start_time, time_step)) {}

World::~World() = default;

void World::step(const DriveCommand& wanted) {
  Impl& w = *impl_;
  w.sync_calendar_objects(true);
  w.command = w.drive.shape(wanted, w.command, w.time_step);
  const float heading = w.robot_body->GetAngle();
  const double v = w.command.v;
  w.robot_body->SetLinearVelocity(
      b2Vec2(static_cast<float>(v * std::cos(heading)), static_cast<float>(v * std::sin(heading))));
  w.robot_body->SetAngularVelocity(static_cast<float>(w.command.omega));
  w.b2.Step(static_cast<float>(w.time_step), kVelocityIterations, kPositionIterations);
  ++w.steps;
  std::swap(w.people, w.next_people);
}

void World::skip_to(double t) {
  Impl& w = *impl_;
  assert(t >= w.now_time());
  w.start_time = t;
  w.steps = 0;
  w.command = {};
  w.robot_body->SetLinearVelocity(b2Vec2(0.0f, 0.0f));
  w.robot_body->SetAngularVelocity(0.0f);
  w.sync_calendar_objects(false);
}

void World::fire_trigger(std::string_view name) {
  Impl& w = *impl_;
  for (std::size_t i = 0; i < w.box_bodies.size(); ++i) {
    const BoxConfig& box = w.config.boxes[i];
    if (box.advance_on.empty() || box.advance_on != name) continue;
    if (w.box_placement[i] + 1 >= box.placements.size()) continue;
    ++w.box_placement[i];
    w.place_box(i);
  }
  w.sync_boxes();
}

double World::time() const { return impl_->now_time(); }
double World::time_step() const { return impl_->time_step; }
WeekTime World::now() const { return impl_->calendar.at(impl_->now_time()); }
const WorkCalendar& World::calendar() const { return impl_->calendar; }
Pose2 World::robot_pose() const { return impl_->pose(); }
DriveCommand World::robot_command() const { return impl_->command; }

DriveCommand World::robot_velocity() const {
  const b2Body* body = impl_->robot_body;
  const float heading = body->GetAngle();
  const b2Vec2 v = body->GetLinearVelocity();
  return {v.x * std::cos(heading) + v.y * std::sin(heading), body->GetAngularVelocity()};
}

std::array<Eigen::Vector2d, 2> World::wheel_positions() const {
  const Pose2 pose = impl_->pose();
  const Eigen::Vector2d left(-std::sin(pose.theta), std::cos(pose.theta));
  const double offset = 0.5 * impl_->robot_config.drive.wheel_separation;
  return {pose.p_W + offset * left, pose.p_W - offset * left};
}

std::array<bool, 2> World::wheels_over_hazard() const {
  const auto wheels = wheel_positions();
  std::array<bool, 2> over = {false, false};
  for (const HazardConfig& hazard : impl_->config.hazards) {
    for (int i = 0; i < 2; ++i) over[i] = over[i] || point_in_polygon(wheels[i], hazard.polygon);
  }
  return over;
}

std::array<bool, kBumperCount> World::bumpers() const {
  std::array<bool, kBumperCount> pressed = {false, false, false};
  const Pose2 pose = impl_->pose();
  for (const b2ContactEdge* edge = impl_->robot_body->GetContactList(); edge != nullptr; edge = edge->next) {
    b2Contact* contact = edge->contact;
    if (!contact->IsTouching() || !contact->IsEnabled()) continue;
    b2WorldManifold manifold;
    contact->GetWorldManifold(&manifold);
    for (int i = 0; i < contact->GetManifold()->pointCount; ++i) {
      const Eigen::Vector2d toward = from_b2(manifold.points[i]) - pose.p_W;
      const double angle = std::atan2(toward.y(), toward.x()) - pose.theta;
      if (const auto bumper = bumper_for_angle(angle, impl_->robot_config.bumpers)) {
        pressed[static_cast<int>(*bumper)] = true;
      }
    }
  }
  return pressed;
}

void World::scan_depth(DepthScan& out) const {
  Impl& w = *impl_;
  w.movable_bodies.clear();
  for (const b2Body* body : w.box_bodies) {
    if (body->IsEnabled()) w.movable_bodies.push_back(body);
  }
  for (const Impl::PersonBody& person : w.person_bodies) {
    if (person.body != nullptr) w.movable_bodies.push_back(person.body);
  }
  w.fan_caster.cast(w.b2, w.movable_bodies, w.fan_rays(out), w.fan_closest);
  w.fan_ranges(out);
}

void World::scan_depth_reference(DepthScan& out) const {
  Impl& w = *impl_;
  const FanRays& rays = w.fan_rays(out);
  w.fan_closest.resize(rays.ends.size());
  for (std::size_t i = 0; i < rays.ends.size(); ++i) {
    ClosestHit hit;
    w.b2.RayCast(&hit, rays.origin, rays.ends[i]);
    w.fan_closest[i] = hit.closest;
  }
  w.fan_ranges(out);
}

std::span<const PersonState> World::people() const { return impl_->people; }

std::vector<BoxState> World::boxes() const {
  std::vector<BoxState> out;
  for (std::size_t i = 0; i < impl_->box_bodies.size(); ++i) {
    const b2Body* body = impl_->box_bodies[i];
    if (!body->IsEnabled()) continue;
    out.push_back({static_cast<int>(i), Pose2(body->GetPosition().x, body->GetPosition().y, body->GetAngle()),
                   impl_->config.boxes[i].size});
  }
  return out;
}

std::optional<Pose2> World::box_placement(int index) const {
  return impl_->config.boxes[index].placements[impl_->box_placement[index]];
}

const Eigen::AlignedBox2d& World::static_bounds() const { return impl_->bounds; }
int World::static_fixture_count() const { return impl_->static_fixtures; }

void World::set_robot_pose(const Pose2& pose) {
  impl_->robot_body->SetTransform(to_b2(pose.p_W), static_cast<float>(pose.theta));
  impl_->robot_body->SetLinearVelocity(b2Vec2(0.0f, 0.0f));
  impl_->robot_body->SetAngularVelocity(0.0f);
  impl_->command = {};
  impl_->refresh_person_bodies();
}

int World::person_body_count() const {
  int count = 0;
  for (const Impl::PersonBody& entry : impl_->person_bodies) count += entry.body != nullptr ? 1 : 0;
  return count;
}

}  // namespace groundhog::sim
