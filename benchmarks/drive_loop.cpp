#include "drive_loop.h"

#include <algorithm>
#include <cmath>
#include <span>

#include <box2d/box2d.h>

#include <groundhog/conditioning/rescorla_wagner_model.h>
#include <groundhog/sim/map_fixtures.h>

namespace groundhog::bench {
namespace {

// As World builds its bodies (src/sim/world.cpp): Box2D's recommended iterations, friction 0.3, no bounce.
constexpr int kVelocityIterations = 8;
constexpr int kPositionIterations = 3;
constexpr float kFriction = 0.3f;

b2Vec2 to_b2(const Eigen::Vector2d& p) { return {static_cast<float>(p.x()), static_cast<float>(p.y())}; }
Eigen::Vector2d from_b2(const b2Vec2& p) { return {p.x, p.y}; }

b2Fixture* add_fixture(b2Body* body, const b2Shape& shape, float density = 0.0f) {
  b2FixtureDef def;
  def.shape = &shape;
  def.density = density;
  def.friction = kFriction;
  def.restitution = 0.0f;
  return body->CreateFixture(&def);
}

}  // namespace

double Recording::mean_people() const {
  if (steps() == 0) return 0.0;
  return static_cast<double>(people.size()) / static_cast<double>(steps());
}

double Recording::mean_bodies() const {
  if (steps() == 0) return 0.0;
  const auto n = std::count_if(people.begin(), people.end(), [](const Person& p) { return p.embodied; });
  return static_cast<double>(n) / static_cast<double>(steps());
}

namespace {

// The task's run, starting when the task does.
mission::RunConfig starting_at(const DriveTask& task) {
  mission::RunConfig config = task.config;
  config.start_at(task.start_time);
  return config;
}

}  // namespace

DriveLoop::DriveLoop(const DriveTask& task, std::optional<conditioning::Memory> memory)
    : goals_(task.goals),
      leg_timeout_(task.config.missions.errand_timeout),
      leg_start_(task.start_time),
      nav_(starting_at(task), memory ? std::make_unique<conditioning::RescorlaWagnerModel>(
                                           task.config.conditioning, std::move(*memory))
                                     : nullptr) {
  nav_.plan_to(Pose2(goals_[goal_].x(), goals_[goal_].y(), 0.0));
}

DriveLoop::~DriveLoop() = default;

std::int64_t DriveLoop::events() const {
  const mission::DayStats& t = nav_.today();
  return t.bumps + t.dangers + t.approaches + t.approached;
}

void DriveLoop::next_goal() {
  goal_ = (goal_ + 1) % goals_.size();
  leg_start_ = nav_.time();
  nav_.plan_to(Pose2(goals_[goal_].x(), goals_[goal_].y(), 0.0));
}

void DriveLoop::step(Recording* recording) {
  const bool arrived = nav_.arrived();
  if (arrived || nav_.time() - leg_start_ >= leg_timeout_) {
    arrivals_ += arrived ? 1 : 0;
    next_goal();
  }
  nav_.drive_step();
  if (recording != nullptr) {
    recording->wanted.push_back(nav_.last_command());
    recording->executed.push_back(nav_.simulation().world().robot_command());
    record(*recording);
  }
}

void DriveLoop::start_recording(Recording& recording) {
  recording = Recording{};
  slot_of_.clear();
  present_.clear();
  last_seen_.clear();
  record_step_ = 0;
  for (const sim::PersonState& person : nav_.simulation().world().people()) {
    const auto slot = static_cast<std::uint32_t>(slot_of_.size());
    slot_of_.emplace(person.id, slot);
    last_seen_.push_back(0);
    present_.push_back(slot);
    recording.initial.push_back({slot, person.p_W, person.p_W, person.radius,
                                 nav_.simulation().world().person_has_body(recording.initial.size())});
  }
  recording.people_begin.push_back(0);
  recording.gone_begin.push_back(0);
}

void DriveLoop::record(Recording& recording) {
  ++record_step_;
  const double dt = nav_.simulation().config().time_step;
  std::vector<std::uint32_t> now;
  const sim::World& world = nav_.simulation().world();
  const std::span<const sim::PersonState> people = world.people();
  for (std::size_t i = 0; i < people.size(); ++i) {
    const sim::PersonState& person = people[i];
    const auto [it, arrives] = slot_of_.try_emplace(person.id, static_cast<std::uint32_t>(slot_of_.size()));
    if (arrives) last_seen_.push_back(0);
    last_seen_[it->second] = record_step_;
    now.push_back(it->second);
    recording.people.push_back({it->second, person.p_W, Eigen::Vector2d(person.p_W - person.v_W * dt),
                                person.radius, world.person_has_body(i)});
  }
  for (const std::uint32_t slot : present_) {
    if (last_seen_[slot] != record_step_) recording.gone.push_back(slot);
  }
  present_ = std::move(now);
  recording.people_begin.push_back(static_cast<std::uint32_t>(recording.people.size()));
  recording.gone_begin.push_back(static_cast<std::uint32_t>(recording.gone.size()));
}

void DriveLoop::finish_recording(Recording& recording) const {
  recording.end_pose = nav_.simulation().true_pose();
  recording.slots = static_cast<std::uint32_t>(slot_of_.size());
}

SimulationReplay::SimulationReplay(const DriveTask& task, const Recording& recording)
    : recording_(recording),
      sim_(task.config.sim, task.config.seed, task.config.calendar(), task.start_time) {}

WorldReplay::WorldReplay(const DriveTask& task, const Recording& recording)
    : recording_(recording),
      world_(task.config.sim.world, task.config.sim.robot, task.config.seed, task.config.calendar(),
             task.start_time, task.config.sim.time_step) {
  world_.skip_to(task.start_time);  // as Simulation's constructor does
}

BareBox2D::BareBox2D(const DriveTask& task, const Recording& recording, PersonBodies bodies)
    : recording_(recording),
      time_step_(task.config.sim.time_step),
      everyone_(bodies == PersonBodies::kEveryone),
      world_(std::make_unique<b2World>(b2Vec2(0.0f, 0.0f))),
      people_(recording.slots, nullptr) {
  const sim::WorldConfig& w = task.config.sim.world;
  const sim::RobotConfig& robot = task.config.sim.robot;
  b2BodyDef static_def;
  static_def.type = b2_staticBody;
  b2Body* ground = world_->CreateBody(&static_def);
  const auto add_edge = [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    b2EdgeShape edge;
    edge.SetTwoSided(to_b2(a), to_b2(b));
    add_fixture(ground, edge);
    ++static_fixtures_;
  };
  map_ = std::make_unique<sim::MapFixtures>(w, ground, robot.start.p_W);
  if (w.map) {
    const Eigen::Vector2d lo = w.map->origin();
    const Eigen::Vector2d hi = lo + w.map->size();
    const Eigen::Vector2d corners[4] = {lo, {hi.x(), lo.y()}, hi, {lo.x(), hi.y()}};
    for (int i = 0; i < 4; ++i) add_edge(corners[i], corners[(i + 1) % 4]);
  }
  for (const sim::WallSegment& wall : w.walls) add_edge(wall.a, wall.b);
  for (const sim::ConvexObstacle& obstacle : w.obstacles) {
    std::vector<b2Vec2> points;
    for (const Eigen::Vector2d& v : obstacle.vertices) points.push_back(to_b2(v));
    b2PolygonShape shape;
    shape.Set(points.data(), static_cast<int32>(points.size()));
    add_fixture(ground, shape);
    ++static_fixtures_;
  }

  b2BodyDef robot_def;
  robot_def.type = b2_dynamicBody;
  robot_def.position = to_b2(robot.start.p_W);
  robot_def.angle = static_cast<float>(robot.start.theta);
  robot_def.bullet = true;
  robot_def.allowSleep = false;
  robot_ = world_->CreateBody(&robot_def);
  b2CircleShape disc;
  disc.m_radius = static_cast<float>(robot.radius);
  add_fixture(robot_, disc, static_cast<float>(robot.mass / (kPi * robot.radius * robot.radius)));

  const WeekTime now = task.config.calendar().at(task.start_time);
  for (const sim::BoxConfig& box : w.boxes) {
    const std::optional<Pose2>& placement = box.placements.front();
    b2BodyDef def;
    def.type = b2_staticBody;
    def.enabled = box.window.active(now) && placement.has_value();
    if (placement) {
      def.position = to_b2(placement->p_W);
      def.angle = static_cast<float>(placement->theta);
    }
    b2Body* body = world_->CreateBody(&def);
    b2PolygonShape shape;
    shape.SetAsBox(static_cast<float>(0.5 * box.size.x()), static_cast<float>(0.5 * box.size.y()));
    add_fixture(body, shape);
  }

  for (const Recording::Person& person : recording.initial) {
    if (everyone_ || person.embodied) create_person(person, person.p_W);
  }
}

BareBox2D::~BareBox2D() = default;

int BareBox2D::static_fixtures() const { return static_fixtures_ + map_->fixture_count(); }

void BareBox2D::create_person(const Recording::Person& person, const Eigen::Vector2d& at) {
  b2BodyDef def;
  def.type = b2_kinematicBody;
  def.position = to_b2(at);
  b2Body* body = world_->CreateBody(&def);
  b2CircleShape shape;
  shape.m_radius = static_cast<float>(person.radius);
  add_fixture(body, shape);
  people_[person.slot] = body;
}

void BareBox2D::step(std::size_t k) {
  const Recording& r = recording_;
  map_->follow(from_b2(robot_->GetPosition()));  // as World::step begins
  for (std::uint32_t i = r.people_begin[k]; i < r.people_begin[k + 1]; ++i) {
    const Recording::Person& person = r.people[i];
    b2Body*& body = people_[person.slot];
    if (!everyone_ && !person.embodied) {
      // Gone out of World's reach: its body goes, as World's does.
      if (body != nullptr) world_->DestroyBody(body);
      body = nullptr;
      continue;
    }
    // A newcomer, or one who came within reach, starts one step back along its way.
    if (body == nullptr) create_person(person, person.from_W);
    body->SetLinearVelocity(to_b2((person.p_W - from_b2(body->GetPosition())) / time_step_));
  }
  for (std::uint32_t i = r.gone_begin[k]; i < r.gone_begin[k + 1]; ++i) {
    if (people_[r.gone[i]] != nullptr) world_->DestroyBody(people_[r.gone[i]]);
    people_[r.gone[i]] = nullptr;
  }
  const float heading = robot_->GetAngle();
  const double v = r.executed[k].v;
  robot_->SetLinearVelocity(
      b2Vec2(static_cast<float>(v * std::cos(heading)), static_cast<float>(v * std::sin(heading))));
  robot_->SetAngularVelocity(static_cast<float>(r.executed[k].omega));
  world_->Step(static_cast<float>(time_step_), kVelocityIterations, kPositionIterations);
}

Pose2 BareBox2D::pose() const {
  const b2Vec2 p = robot_->GetPosition();
  return Pose2(p.x, p.y, wrap_angle(robot_->GetAngle()));
}

}  // namespace groundhog::bench
