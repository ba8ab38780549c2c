#pragma once

// The crowds' people in the world: where their flows and replays put them, and Box2D bodies for only those
// near the robot; private to the sim module. A file of its own since that rule (who gets a body, where one
// without a body stands) must leave the physics as it would be with a body for everyone.

#include <cassert>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include <box2d/box2d.h>

#include <groundhog/core/week_time.h>
#include <groundhog/sim/crowd.h>
#include <groundhog/sim/person_state.h>
#include <groundhog/sim/robot_config.h>
#include <groundhog/sim/world_config.h>

namespace groundhog::sim::detail {

class People {
 public:
  // `world` holds the bodies; steps are `time_step` [s] long.
  People(b2World& world, const WorldConfig& config, const RobotConfig& robot, std::uint64_t seed,
         WorkCalendar calendar, double time_step);

  // With `smooth`, each gets the velocity that brings it to where its crowd puts it at t, one step later
  // (advance() makes those states the present ones); otherwise all are placed where they are at t. The
  // robot is at `robot` [m].
  void place(double t, bool smooth, b2Vec2 robot);
  // For a run of h [s] ending at t (World::run_free): where everyone will be then. Whether each person with
  // a body, going straight there, stays farther than `apart` [m] plus both radii from the robot's centre at
  // `robot` moving up to `robot_travel` [m]; then place_run() puts them on their way.
  bool run_stays_apart(double t, b2Vec2 robot, double robot_radius, double robot_travel, double apart);
  // Gives everyone gathered by run_stays_apart() the velocity that brings them there over h [s].
  void place_run(b2Vec2 robot, double h) { place_bodies(next_, true, robot, h); }
  // After a step: the states of one step later become the present ones.
  void advance() { std::swap(present_, next_); }
  // After the robot was moved by hand to `robot`: bodies for the people now near it, none for those now far.
  void refresh(b2Vec2 robot);
  // Moves the bodies as one step of Box2D of h [s] would move kinematic bodies, without stepping Box2D.
  void move_bodies(float h);

  // Where the crowds put everyone now.
  std::span<const PersonState> present() const { return present_; }
  // The people's bodies, appended to `out`.
  void append_bodies(std::vector<const b2Body*>& out) const;
  int body_count() const;
  // Whether bodies were created or moved by hand since the last call: changes Box2D pairs at the start of
  // its next step.
  bool take_box2d_changed() { return std::exchange(box2d_changed_, false); }
  // Whether present()[i] has a body.
  bool has_body(std::size_t i) const {
    assert(bodies_.size() == present_.size());
    return bodies_[i].body != nullptr;
  }

 private:
  // A person of the crowds, with or without a Box2D body.
  struct PersonBody {
    std::uint64_t id;
    double radius;    // [m]
    b2Vec2 position;  // [m] where its body is, or would be while it has none
    b2Body* body;     // only while near the robot
  };

  void gather(double t, std::vector<PersonState>& out);
  // Each step (or run) is h [s] long.
  void place_bodies(const std::vector<PersonState>& targets, bool smooth, b2Vec2 robot, double h);
  // Inline (people.cpp is its only user): it is asked of everyone present, every step.
  inline void give_or_take_body(PersonBody& entry, b2Vec2 robot);
  void destroy_left();
  b2Body* create_person(const b2Vec2& position, double radius);

  b2World& world_;
  WorkCalendar calendar_;
  double time_step_;
  // [m] from the robot's centre within which a person's body can touch the robot or meet a depth ray,
  // without the person's radius, plus the configured margin.
  double reach_;
  std::vector<CrowdFlow> flows_;
  std::vector<CrowdReplay> replays_;
  std::vector<PersonState> present_;  // where the crowds put everyone now
  std::vector<PersonState> next_;     // and one step later
  std::vector<PersonState> scratch_;
  std::vector<PersonBody> bodies_;  // everyone present, in increasing id order
  std::vector<PersonBody> next_bodies_;
  std::vector<b2Body*> left_;  // scratch: the bodies of those who left
  bool box2d_changed_ = false;
};

}  // namespace groundhog::sim::detail
