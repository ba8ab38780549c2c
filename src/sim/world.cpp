#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

#include <box2d/box2d.h>

#include <groundhog/sim/diff_drive.h>
#include <groundhog/sim/map_fixtures.h>
#include <groundhog/sim/static_geometry.h>
#include <groundhog/sim/world.h>

#include "box2d_glue.h"
#include "depth_fan.h"
#include "people.h"

namespace groundhog::sim {
namespace {

using detail::fixture_def;
using detail::FixtureKind;
using detail::from_b2;
using detail::to_b2;

// Solver iterations: Box2D's recommended values.
constexpr int kVelocityIterations = 8;
constexpr int kPositionIterations = 3;

// How far apart [m] beyond both bodies' travel a contact's shapes must be for Box2D's step to leave it
// untouched: well above the float error of the distances below, and above the slop by which Box2D's time of
// impact stops short of touching.
constexpr double kApartMargin = b2_linearSlop;

// A lower bound of the distance [m] from the point p to the shape of `fixture`, its skin included: the
// largest separation from a polygon's sides, which is what b2CollidePolygonAndCircle tests first.
double distance_to(const b2Fixture& fixture, b2Vec2 p) {
  const b2Vec2 q = b2MulT(fixture.GetBody()->GetTransform(), p);
  const b2Shape& shape = *fixture.GetShape();
  switch (shape.GetType()) {
    case b2Shape::e_circle: {
      const b2Vec2 d = q - static_cast<const b2CircleShape&>(shape).m_p;
      return std::hypot(static_cast<double>(d.x), static_cast<double>(d.y)) - shape.m_radius;
    }
    case b2Shape::e_polygon: {
      const auto& polygon = static_cast<const b2PolygonShape&>(shape);
      double separation = -std::numeric_limits<double>::infinity();
      for (int i = 0; i < polygon.m_count; ++i) {
        const b2Vec2 n = polygon.m_normals[i];
        const b2Vec2 d = q - polygon.m_vertices[i];
        separation = std::max(separation, static_cast<double>(n.x) * d.x + static_cast<double>(n.y) * d.y);
      }
      return separation - shape.m_radius;
    }
    case b2Shape::e_edge: {
      const auto& edge = static_cast<const b2EdgeShape&>(shape);
      return distance_to_segment(from_b2(q), from_b2(edge.m_vertex1), from_b2(edge.m_vertex2)) -
             shape.m_radius;
    }
    default:
      return -std::numeric_limits<double>::infinity();  // not a shape the world makes: never apart
  }
}

// One step of h [s] of a dynamic body's centre c [m] and angle a [rad] at velocity (v, omega), with no force,
// no damping and no touching contact: the float operations of b2Island::Solve, its translation and rotation
// limits included, which leave v and omega limited.
void integrate_free(b2Vec2& c, float& a, b2Vec2& v, float& omega, float h) {
  const b2Vec2 translation = h * v;
  if (b2Dot(translation, translation) > b2_maxTranslationSquared)
    v *= b2_maxTranslation / translation.Length();
  const float rotation = h * omega;
  if (rotation * rotation > b2_maxRotationSquared) omega *= b2_maxRotation / b2Abs(rotation);
  c += h * v;
  a += h * omega;
}

}  // namespace

std::optional<Bumper> bumper_for_angle(double angle, const BumperConfig& config) {
  const double a = wrap_angle(angle);
  if (std::abs(a) <= config.front_half_width) return Bumper::kFront;
  if (a > 0.0 && a <= config.side_limit) return Bumper::kLeft;
  if (a < 0.0 && a >= -config.side_limit) return Bumper::kRight;
  return std::nullopt;
}

struct World::Impl {
  Impl(const WorldConfig& world, const RobotConfig& robot, std::uint64_t seed, WorkCalendar cal, double start,
       double dt)
      : config(world),
        robot_config(robot),
        drive(robot.drive),
        calendar(cal),
        start_time(start),
        time_step(dt),
        b2(b2Vec2(0.0f, 0.0f)),
        people(b2, world, robot, seed, cal, dt),
        depth_fan(robot.depth) {
    build_static();
    build_robot();
    body_moved();
    build_boxes();
    sync_calendar_objects(false);
  }

  double now_time() const { return start_time + static_cast<double>(steps) * time_step; }

  void build_static() {
    b2BodyDef def;
    def.type = b2_staticBody;
    static_body = b2.CreateBody(&def);
    map_fixtures = std::make_unique<MapFixtures>(config, static_body, robot_config.start.p_W);
    depth_fan.use_map(&map_fixtures->rects());
    depth_fan.use_statics(&static_fixtures);
    bounds = map_fixtures->bounds();
    if (config.map) {
      const OccupancyGrid& map = *config.map;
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
    static_fixtures.push_back(fixture);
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
    pairs_pending = true;
  }

  // Boxes on or off by their windows; people toward where their crowds put them one step later with
  // `smooth`, where they are now otherwise (People::place).
  void sync_calendar_objects(bool smooth) {
    sync_boxes();
    // The next step's time exactly as now_time() will give it, so that stepping and skipping agree.
    const double t = smooth ? start_time + static_cast<double>(steps + 1) * time_step : now_time();
    people.place(t, smooth, robot_body->GetPosition());
  }

  void sync_boxes() {
    const WeekTime week_time = calendar.at(now_time());
    for (std::size_t i = 0; i < box_bodies.size(); ++i) {
      const BoxConfig& box = config.boxes[i];
      const bool on = box.window.active(week_time) && box.placements[box_placement[i]].has_value();
      if (box_bodies[i]->IsEnabled() != on) {
        box_bodies[i]->SetEnabled(on);
        pairs_pending = true;
      }
    }
  }

  // Whether none of the robot's contacts touches now and none can within the next `robot_travel` [m] of the
  // robot and h [s] of the other body's motion (the shapes farther apart than both travel), so that no
  // manifold gets a point and no time of impact falls in that time; with `skip_moving`, the contacts with
  // moving bodies are left to the caller. The contacts whose fattened boxes have ceased to overlap, which
  // Box2D's next step would destroy first, are gathered in `ceased`.
  bool contacts_apart(double robot_travel, double h, bool skip_moving) {
    const b2Fixture& robot = *robot_body->GetFixtureList();
    const b2Vec2 centre = robot_body->GetPosition();
    const double reach = robot.GetShape()->m_radius + robot_travel + kApartMargin;
    ceased.clear();
    for (b2ContactEdge* edge = robot_body->GetContactList(); edge != nullptr; edge = edge->next) {
      b2Contact* contact = edge->contact;
      if (contact->IsTouching()) return false;
      const b2Fixture* a = contact->GetFixtureA();
      const b2Fixture* b = contact->GetFixtureB();
      if (!b2.GetContactManager().m_broadPhase.TestOverlap(proxy_id(*a, contact->GetChildIndexA()),
                                                           proxy_id(*b, contact->GetChildIndexB()))) {
        ceased.push_back(contact);
        continue;
      }
      const b2Fixture& other = *(a == &robot ? b : a);
      const bool moving = other.GetBody()->GetType() != b2_staticBody;
      if (moving && skip_moving) continue;
      const double other_travel = moving ? h * other.GetBody()->GetLinearVelocity().Length() : 0.0;
      if (distance_to(other, centre) <= reach + other_travel) return false;
    }
    return true;
  }

  // b2World hands out its contact manager only as const, though the world itself is not.
  b2ContactManager& contact_manager() { return const_cast<b2ContactManager&>(b2.GetContactManager()); }

  // Destroys the contacts contacts_apart() found ceased, as the start of Box2D's step would.
  void destroy_ceased() {
    for (b2Contact* contact : ceased) contact_manager().Destroy(contact);
  }

  // Whether Box2D's next step of h [s] would leave the robot's contacts as they are (contacts_apart over the
  // step); if so, the ceased ones are destroyed as it would.
  bool contacts_stay_apart(float h) {
    if (!contacts_apart(h * robot_body->GetLinearVelocity().Length(), h, false)) return false;
    destroy_ceased();
    return true;
  }

  // World::run_free: see there.
  int run_free(const DriveCommand& wanted, int max_steps) {
    if (map_fixtures->follow(from_b2(robot_body->GetPosition()))) pairs_pending = true;
    if (!config.skip_free_steps || pairs_pending) return 0;
    const double h = time_step;
    // Whatever has no contact with the robot is at least Box2D's margin from it (its box is fattened by
    // that much, a static one never moves): the robot may come no nearer than that in a run.
    const double top_speed = robot_config.drive.max_speed;  // [m/s]
    const int within_margin = static_cast<int>((b2_aabbExtension - kApartMargin) / (h * top_speed));
    const int run_steps = std::min(max_steps, within_margin);
    if (run_steps < 2) return 0;
    const double travel = run_steps * h * top_speed;   // [m] the most the robot can move in the run
    if (!contacts_apart(travel, 0.0, true)) return 0;  // the people: asked below
    const double radius = robot_body->GetFixtureList()->GetShape()->m_radius;
    const b2Vec2 centre = robot_body->GetPosition();
    // The wheels stay within half the wheel separation of the centre.
    const double wheel_reach = 0.5 * robot_config.drive.wheel_separation + travel + kApartMargin;
    // Every hazard, open or not: one whose window opens within the run would otherwise be missed.
    for (const HazardConfig& hazard : config.hazards) {
      if (distance_to_polygon(from_b2(centre), hazard.polygon) <= wheel_reach) return 0;
    }
    const double end = start_time + static_cast<double>(steps + run_steps) * h;
    if (!people.run_stays_apart(end, centre, radius, travel, kApartMargin)) return 0;

    destroy_ceased();
    // The robot as that many free steps move it: the same float operations, without Box2D between them.
    const auto hf = static_cast<float>(h);
    b2Vec2 c = robot_body->GetWorldCenter();
    float angle = robot_body->GetAngle();
    b2Vec2 v;
    float omega = 0.0f;
    for (int i = 0; i < run_steps; ++i) {
      command = drive.shape(wanted, command, h);
      v = b2Vec2(static_cast<float>(command.v * std::cos(angle)),
                 static_cast<float>(command.v * std::sin(angle)));
      omega = static_cast<float>(command.omega);
      integrate_free(c, angle, v, omega, hf);
    }
    robot_body->SetTransform(c, angle);
    robot_body->SetLinearVelocity(v);
    robot_body->SetAngularVelocity(omega);
    const double run = run_steps * h;
    people.place_run(c, run);
    people.move_bodies(static_cast<float>(run));
    people.advance();
    if (people.take_box2d_changed()) pairs_pending = true;
    contact_manager().FindNewContacts();
    steps += run_steps;
    free_steps += run_steps;
    body_moved();
    sync_boxes();
    return run_steps;
  }

  // A fixture's proxy in Box2D's broad phase. The fixture keeps it private, but hands out a reference to
  // its first member, the box, and a standard-layout struct shares its address with its first member.
  static int32 proxy_id(const b2Fixture& fixture, int32 child) {
    return reinterpret_cast<const b2FixtureProxy*>(&fixture.GetAABB(child))->proxyId;
  }

  // One step of h [s] for a robot whose contacts stay apart, as b2Island::Solve integrates a dynamic body
  // with no force, no damping and no contact (the translation and rotation limits included), then the
  // people's bodies as it moves kinematic ones; Box2D then pairs the moved fixtures as b2World::Step would.
  void step_free(float h) {
    assert(robot_body->GetLinearDamping() == 0.0f && robot_body->GetAngularDamping() == 0.0f);
    b2Vec2 v = robot_body->GetLinearVelocity();
    float omega = robot_body->GetAngularVelocity();
    b2Vec2 c = robot_body->GetWorldCenter();
    float a = robot_body->GetAngle();
    integrate_free(c, a, v, omega, h);
    robot_body->SetTransform(c, a);
    robot_body->SetLinearVelocity(v);
    robot_body->SetAngularVelocity(omega);
    people.move_bodies(h);
    // b2World::Step ends by pairing what moved; the pairs decide whether the next step may be free too.
    contact_manager().FindNewContacts();
  }

  // The robot's pose, worked out once each time its body moves: the sensors and the mission ask for it
  // several times a step.
  const Pose2& pose() const { return robot_pose; }
  void body_moved() {
    const b2Vec2 p = robot_body->GetPosition();
    robot_pose = Pose2(p.x, p.y, wrap_angle(robot_body->GetAngle()));
  }

  WorldConfig config;
  RobotConfig robot_config;
  DiffDrive drive;
  WorkCalendar calendar;
  double start_time;
  double time_step;
  std::int64_t steps = 0;
  std::int64_t free_steps = 0;  // taken without b2World::Step
  // Fixtures were created, enabled or moved by hand since the last b2World::Step, which pairs them at its
  // start: the next step must be Box2D's, as it would find a contact there before solving.
  bool pairs_pending = true;
  Pose2 robot_pose;
  DriveCommand command;

  b2World b2;
  b2Body* static_body = nullptr;
  b2Body* robot_body = nullptr;
  std::vector<b2Body*> box_bodies;
  std::vector<std::size_t> box_placement;
  detail::People people;
  Eigen::AlignedBox2d bounds;
  std::vector<const b2Fixture*> static_fixtures;  // but the map's
  // The map's rectangles and their fixtures; the fan casts against the rectangles directly.
  std::unique_ptr<MapFixtures> map_fixtures;
  detail::DepthFan depth_fan;
  // scan_depth's scratch: the enabled boxes and the people's bodies.
  std::vector<const b2Body*> movable_bodies;
  // contacts_stay_apart's scratch.
  std::vector<b2Contact*> ceased;
};

World::World(const WorldConfig& world, const RobotConfig& robot, std::uint64_t seed, WorkCalendar calendar,
             double start_time, double time_step)
    : impl_(std::make_unique<Impl>(world, robot, seed, calendar, start_time, time_step)) {}

World::~World() = default;

void World::step(const DriveCommand& wanted) {
  Impl& w = *impl_;
  if (w.map_fixtures->follow(from_b2(w.robot_body->GetPosition()))) w.pairs_pending = true;
  w.sync_calendar_objects(true);
  w.command = w.drive.shape(wanted, w.command, w.time_step);
  const float heading = w.robot_body->GetAngle();
  const double v = w.command.v;
  w.robot_body->SetLinearVelocity(
      b2Vec2(static_cast<float>(v * std::cos(heading)), static_cast<float>(v * std::sin(heading))));
  w.robot_body->SetAngularVelocity(static_cast<float>(w.command.omega));
  if (w.people.take_box2d_changed()) w.pairs_pending = true;
  const auto h = static_cast<float>(w.time_step);
  if (w.config.skip_free_steps && !w.pairs_pending && w.contacts_stay_apart(h)) {
    w.step_free(h);
    ++w.free_steps;
  } else {
    w.b2.Step(h, kVelocityIterations, kPositionIterations);
    w.pairs_pending = false;
  }
  w.body_moved();
  ++w.steps;
  w.people.advance();
}

int World::run_free(const DriveCommand& wanted, int max_steps) { return impl_->run_free(wanted, max_steps); }

double World::time_after(std::int64_t ahead) const {
  const Impl& w = *impl_;
  return w.start_time + static_cast<double>(w.steps + ahead) * w.time_step;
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
  w.pairs_pending = true;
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
  const WeekTime now = impl_->calendar.at(impl_->now_time());
  for (const HazardConfig& hazard : impl_->config.hazards) {
    if (!hazard.window.active(now)) continue;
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

void World::scan_depth(DepthScan& out, DepthScan* mapped) const {
  Impl& w = *impl_;
  w.movable_bodies.clear();
  for (const b2Body* body : w.box_bodies) {
    if (body->IsEnabled()) w.movable_bodies.push_back(body);
  }
  w.people.append_bodies(w.movable_bodies);
  w.depth_fan.scan(w.movable_bodies, w.pose(), w.now_time(), out, mapped);
}

void World::scan_static_depth(DepthScan& out) const {
  Impl& w = *impl_;
  w.depth_fan.scan({}, w.pose(), w.now_time(), out);
}

void World::scan_depth_reference(DepthScan& out) const {
  Impl& w = *impl_;
  w.depth_fan.scan_reference(w.b2, w.pose(), w.now_time(), out);
}

std::span<const PersonState> World::people() const { return impl_->people.present(); }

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
int World::static_fixture_count() const {
  return static_cast<int>(impl_->static_fixtures.size()) + impl_->map_fixtures->fixture_count();
}

void World::set_robot_pose(const Pose2& pose) {
  impl_->robot_body->SetTransform(to_b2(pose.p_W), static_cast<float>(pose.theta));
  impl_->map_fixtures->follow(from_b2(impl_->robot_body->GetPosition()));
  impl_->pairs_pending = true;
  impl_->robot_body->SetLinearVelocity(b2Vec2(0.0f, 0.0f));
  impl_->robot_body->SetAngularVelocity(0.0f);
  impl_->command = {};
  impl_->body_moved();
  impl_->people.refresh(impl_->robot_body->GetPosition());
}

int World::person_body_count() const { return impl_->people.body_count(); }
std::int64_t World::free_step_count() const { return impl_->free_steps; }

bool World::person_has_body(std::size_t index) const {
  assert(index < impl_->people.present().size());
  return impl_->people.has_body(index);
}

}  // namespace groundhog::sim
