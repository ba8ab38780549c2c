// The simulator's full step as the mission runner drives it, a recording of what it did, and the same
// motion replayed at three depths: the Simulation alone, the World alone, and bare Box2D with the same
// bodies.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <unordered_map>
#include <vector>

#include <Eigen/Core>

#include <groundhog/conditioning/rescorla_wagner_model.h>
#include <groundhog/mission/navigator.h>
#include <groundhog/sim/map_fixtures.h>
#include <groundhog/sim/simulation.h>

#include "bench_scenes.h"

class b2World;
class b2Body;

namespace groundhog::bench {

/// What a drive did, step by step, for replaying it: the commands, and the people as the crowds placed
/// them after each step (each person by a dense slot number, with the steps at which people came and went).
struct Recording {
  struct Person {
    std::uint32_t slot = 0;
    Eigen::Vector2d p_W = Eigen::Vector2d::Zero();     ///< where the step brings them [m]
    Eigen::Vector2d from_W = Eigen::Vector2d::Zero();  ///< where a newcomer's body is created [m]
    double radius = 0.25;                              ///< [m]
    bool embodied = false;                             ///< World gave them a Box2D body for this step
  };
  std::vector<Person> initial;              ///< present at the start, at rest
  std::vector<sim::DriveCommand> wanted;    ///< per step: what the follower asked for
  std::vector<sim::DriveCommand> executed;  ///< per step: what the base did (after reflexes and limits)
  std::vector<std::uint32_t> people_begin;  ///< per step, into `people`; one more entry than steps
  std::vector<Person> people;
  std::vector<std::uint32_t> gone_begin;  ///< per step, into `gone`; one more entry than steps
  std::vector<std::uint32_t> gone;        ///< slots whose person left in that step
  std::uint32_t slots = 0;
  Pose2 end_pose;  ///< the robot's true pose after the last step

  std::size_t steps() const { return wanted.size(); }
  /// The mean number of people present over the steps, and of those World gave a body.
  double mean_people() const;
  double mean_bodies() const;
};

/// Per step, what WeekdayRunner does while the robot drives an errand: mission::Navigator::drive_step (the
/// follower's command, Simulation::step with physics, crowds, boxes, bumpers, wheel drop, depth at 10 Hz, the
/// interpreter and the reflexes, the events buffered for the once-a-second conditioning tick, the tick, and
/// planning again after a reflex, when V changes on the path ahead, when the hour changes, and once a second
/// while there is no path). Arriving at a goal, or giving it up after the errand time-out, starts the next.
class DriveLoop {
 public:
  /// `memory`, when given, is where the conditioning unit starts (an empty one otherwise).
  explicit DriveLoop(const DriveTask& task, std::optional<conditioning::Memory> memory = std::nullopt);
  ~DriveLoop();

  /// One physics step; with a recording, appends what it did.
  void step(Recording* recording = nullptr);
  /// Starts a recording where the drive is now.
  void start_recording(Recording& recording);
  void finish_recording(Recording& recording) const;

  const sim::Simulation& simulation() const { return nav_.simulation(); }
  std::int64_t plans() const { return nav_.plans(); }
  std::int64_t arrivals() const { return arrivals_; }
  std::int64_t events() const;
  std::int64_t updates() const { return nav_.today().updates; }
  double distance() const { return nav_.today().distance; }
  const conditioning::Memory& memory() const { return conditioning::memory_of(nav_.model()); }

 private:
  void next_goal();
  void record(Recording& recording);

  std::vector<Eigen::Vector2d> goals_;
  double leg_timeout_;  // [s] a goal not reached in this long is given up, as an errand is
  double leg_start_;    // [s]
  mission::Navigator nav_;
  std::size_t goal_ = 0;
  std::int64_t arrivals_ = 0;
  // For recordings: each person's slot, and the slots present after the last step.
  std::unordered_map<std::uint64_t, std::uint32_t> slot_of_;
  std::vector<std::uint32_t> present_;
  std::vector<std::uint32_t> last_seen_;
  std::uint32_t record_step_ = 0;
};

/// Simulation::step fed the recorded follower commands: the simulator without the mission's work.
class SimulationReplay {
 public:
  SimulationReplay(const DriveTask& task, const Recording& recording);
  void step(std::size_t k) { sim_.step(recording_.wanted[k]); }
  Pose2 pose() const { return sim_.true_pose(); }
  const sim::Simulation& simulation() const { return sim_; }

 private:
  const Recording& recording_;
  sim::Simulation sim_;
};

/// World::step fed the recorded executed commands: physics with the calendar's boxes and crowds, no sensors.
class WorldReplay {
 public:
  WorldReplay(const DriveTask& task, const Recording& recording);
  void step(std::size_t k) { world_.step(recording_.executed[k]); }
  Pose2 pose() const { return world_.robot_pose(); }

 private:
  const Recording& recording_;
  sim::World world_;
};

/// Which people bare Box2D gives a body: exactly those World held a body for in each step (the same reach
/// rule and hysteresis), or everyone present, as plain Box2D would without World's rule.
enum class PersonBodies { kSameAsWorld, kEveryone };

/// Bare Box2D: one b2World with the scenario's bodies as World builds them (the map merged into rectangles
/// by sim::MapFixtures, World's own code, so that it holds the same map fixtures in every step: all of them,
/// or with world.lazy_map_fixtures those near the robot; the map closed by four edges, walls, obstacles, the
/// boxes whose window is open, the robot as a dynamic bullet circle) and a kinematic circle for the people
/// (`PersonBodies`), stepped with the recorded commands and the recorded people moved as World moves them.
/// Nothing else: no crowd computation, no sensors.
class BareBox2D {
 public:
  BareBox2D(const DriveTask& task, const Recording& recording,
            PersonBodies bodies = PersonBodies::kSameAsWorld);
  ~BareBox2D();
  BareBox2D(const BareBox2D&) = delete;
  BareBox2D& operator=(const BareBox2D&) = delete;

  void step(std::size_t k);
  Pose2 pose() const;
  /// The static fixtures it holds now.
  int static_fixtures() const;

 private:
  void create_person(const Recording::Person& person, const Eigen::Vector2d& at);

  const Recording& recording_;
  double time_step_;
  bool everyone_;
  std::unique_ptr<b2World> world_;
  b2Body* robot_ = nullptr;
  std::vector<b2Body*> people_;  // by slot
  std::unique_ptr<sim::MapFixtures> map_;
  int static_fixtures_ = 0;  // but the map's
};

}  // namespace groundhog::bench
