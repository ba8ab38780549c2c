#include "people.h"

#include <algorithm>
#include <cassert>

#include "box2d_glue.h"

namespace groundhog::sim::detail {
namespace {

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

}  // namespace

People::People(b2World& world, const WorldConfig& config, const RobotConfig& robot, std::uint64_t seed,
               WorkCalendar calendar, double time_step)
    : world_(world),
      calendar_(calendar),
      time_step_(time_step),
      // Bodies are given before a step: add how much nearer robot and person can come in one.
      reach_(std::max(robot.depth.max_range + robot.depth.mount.norm(), robot.radius) +
             config.person_body_margin + (robot.drive.max_speed + kMaxPersonSpeed) * time_step) {
  for (std::size_t i = 0; i < config.crowd_flows.size(); ++i) {
    // Each flow gets its own stream, derived from the scenario's seed.
    flows_.emplace_back(config.crowd_flows[i], seed + 0x9E3779B97F4A7C15ull * (i + 1), calendar_);
  }
  for (const CrowdReplayConfig& replay : config.crowd_replays) replays_.emplace_back(replay);
}

void People::place(double t, bool smooth, b2Vec2 robot) {
  std::vector<PersonState>& targets = smooth ? next_ : present_;
  gather(t, targets);
  place_bodies(targets, smooth, robot, time_step_);
}

bool People::run_stays_apart(double t, b2Vec2 robot, double robot_radius, double robot_travel, double apart) {
  gather(t, next_);
  // Both in increasing id order: one merge pairs each body with where it will be.
  auto target = next_.begin();
  for (const PersonBody& entry : bodies_) {
    if (entry.body == nullptr) continue;
    while (target != next_.end() && target->id < entry.id) ++target;
    const b2Vec2 now = entry.body->GetPosition();
    // One who is gone at the run's end loses its body at its start, as a step would take it.
    const Eigen::Vector2d end = target != next_.end() && target->id == entry.id ? target->p_W : from_b2(now);
    const double travel = (end - from_b2(now)).norm();
    const double gap = (from_b2(now) - from_b2(robot)).norm() - robot_radius - entry.radius;
    if (gap <= robot_travel + travel + apart) return false;
  }
  return true;
}

void People::move_bodies(float h) {
  for (const PersonBody& entry : bodies_) {
    if (entry.body == nullptr || !entry.body->IsAwake()) continue;
    entry.body->SetTransform(kinematic_step(entry.body->GetPosition(), entry.body->GetLinearVelocity(), h),
                             entry.body->GetAngle());
  }
}

void People::refresh(b2Vec2 robot) {
  for (PersonBody& entry : bodies_) {
    if (entry.body != nullptr) entry.position = entry.body->GetPosition();
    give_or_take_body(entry, robot);
  }
  destroy_left();
}

void People::append_bodies(std::vector<const b2Body*>& out) const {
  for (const PersonBody& entry : bodies_) {
    if (entry.body != nullptr) out.push_back(entry.body);
  }
}

int People::body_count() const {
  int count = 0;
  for (const PersonBody& entry : bodies_) count += entry.body != nullptr ? 1 : 0;
  return count;
}

void People::gather(double t, std::vector<PersonState>& out) {
  out.clear();
  const auto append = [&](std::size_t source) {
    for (PersonState person : scratch_) {
      // Ids unique across crowds: the crowd's index in the top bits.
      person.id = (static_cast<std::uint64_t>(source) << 48) ^ person.id;
      out.push_back(person);
    }
  };
  const WeekTime week_time = calendar_.at(t);
  for (std::size_t i = 0; i < flows_.size(); ++i) {
    flows_[i].people_at(t, scratch_);
    append(i);
  }
  for (std::size_t i = 0; i < replays_.size(); ++i) {
    replays_[i].people_at(week_time, scratch_);
    append(flows_.size() + i);
  }
}

// Both `targets` and bodies_ are in increasing id order (each crowd gives its people so, and the crowd's
// index is in the top bits), so that one merge finds who stays, who came and who left.
void People::place_bodies(const std::vector<PersonState>& targets, bool smooth, b2Vec2 robot, double h) {
  next_bodies_.clear();
  auto old = bodies_.begin();
  for (const PersonState& person : targets) {
    assert(next_bodies_.empty() || next_bodies_.back().id < person.id);
    for (; old != bodies_.end() && old->id < person.id; ++old) {
      if (old->body != nullptr) left_.push_back(old->body);
    }
    PersonBody entry{person.id, person.radius, b2Vec2(0.0f, 0.0f), nullptr};
    if (old != bodies_.end() && old->id == person.id) {
      entry.body = old->body;
      entry.position = old->body != nullptr ? old->body->GetPosition() : old->position;
      ++old;
    } else {
      // A newcomer starts one step back along its way, so that its first step brings it where it is.
      entry.position = to_b2(smooth ? Eigen::Vector2d(person.p_W - person.v_W * h) : person.p_W);
    }
    if (!smooth) entry.position = to_b2(person.p_W);
    give_or_take_body(entry, robot);
    if (smooth) {
      const b2Vec2 velocity = to_b2((person.p_W - from_b2(entry.position)) / h);
      if (entry.body != nullptr) {
        entry.body->SetLinearVelocity(velocity);
      } else {
        entry.position = kinematic_step(entry.position, velocity, static_cast<float>(h));
      }
    } else if (entry.body != nullptr) {
      entry.body->SetTransform(entry.position, 0.0f);
      box2d_changed_ = true;
      entry.body->SetLinearVelocity(b2Vec2(0.0f, 0.0f));
    }
    next_bodies_.push_back(entry);
  }
  for (; old != bodies_.end(); ++old) {
    if (old->body != nullptr) left_.push_back(old->body);
  }
  destroy_left();
  std::swap(bodies_, next_bodies_);
}

// A body for a person within reach of the robot, none beyond reach and the hysteresis (so that one walking
// along the edge does not get and lose a body every step). Bodies to destroy go to left_.
void People::give_or_take_body(PersonBody& entry, b2Vec2 robot) {
  const double reach = reach_ + entry.radius + (entry.body != nullptr ? kPersonBodyHysteresis : 0.0);
  const Eigen::Vector2d offset = from_b2(entry.position) - from_b2(robot);
  const bool near = offset.squaredNorm() <= reach * reach;
  if (near && entry.body == nullptr) {
    entry.body = create_person(entry.position, entry.radius);
  } else if (!near && entry.body != nullptr) {
    left_.push_back(entry.body);
    entry.body = nullptr;
  }
}

// Those who left or went far go after the newcomers came, as they always did: Box2D's tree, and so the order
// in which it pairs fixtures, depends on the order of insertions and removals.
void People::destroy_left() {
  for (b2Body* body : left_) world_.DestroyBody(body);
  left_.clear();
}

b2Body* People::create_person(const b2Vec2& position, double radius) {
  box2d_changed_ = true;
  b2BodyDef def;
  def.type = b2_kinematicBody;  // people walk their way: the robot cannot push them
  def.position = position;
  b2Body* body = world_.CreateBody(&def);
  b2CircleShape shape;
  shape.m_radius = static_cast<float>(radius);
  const b2FixtureDef fixture = fixture_def(&shape, FixtureKind::kPerson);
  body->CreateFixture(&fixture);
  return body;
}

}  // namespace groundhog::sim::detail
