#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <groundhog/conditioning/event.h>
#include <groundhog/core/config_problem.h>
#include <groundhog/sim/interpreter.h>
#include <groundhog/sim/odometry.h>
#include <groundhog/sim/reflexes.h>
#include <groundhog/sim/world.h>

namespace groundhog::sim {

/// Everything the simulated robot is made of, with the physics' time step.
struct SimulationConfig {
  WorldConfig world;
  RobotConfig robot;
  InterpreterConfig interpreter;
  ReflexConfig reflexes;
  double time_step = 1.0 / 60.0;  ///< [s]
};

/// The robot in its world: each step runs the physics, reads the sensors (the depth at its own rate),
/// interprets them into events and lets the reflexes take over the drive when they must.
class Simulation {
 public:
  Simulation(const SimulationConfig& config, std::uint64_t seed, WorkCalendar calendar, double start_time);

  /// One physics step towards the wanted command (the path follower's); reflexes may override it.
  void step(const DriveCommand& wanted);
  /// Up to `max_steps` steps towards the wanted command, held through them, taken at once where nothing can
  /// touch the robot in them (World::run_free) and no scan falls due before the last; one step() where
  /// that is not so, or while a reflex drives. Returns the steps taken.
  int run(const DriveCommand& wanted, int max_steps);
  /// Moves the clock ahead without physics (the robot waits).
  void skip_to(double t);
  /// Carries the robot to a pose (a stuck robot brought back to its dock); its odometry is reset there.
  void teleport(const Pose2& pose);

  /// Events raised in the last step.
  std::span<const conditioning::Event> events() const { return events_; }
  /// The pose the robot believes (odometry) and the one it has.
  const Pose2& pose() const { return odometry_.pose(); }
  Pose2 true_pose() const { return world_.robot_pose(); }
  double time() const { return world_.time(); }
  WeekTime now() const { return world_.now(); }
  const DepthScan& last_scan() const { return scan_; }
  bool reflex_active() const { return reflexes_.active(); }
  /// True once after a reflex has ended.
  bool take_reflex_finished() { return reflexes_.take_finished(); }

  World& world() { return world_; }
  const World& world() const { return world_; }
  const SimulationConfig& config() const { return config_; }

 private:
  bool left_is_freer() const;
  // How many scan periods the clock has begun by t (the next scan falls due when it reaches next_scan_).
  double scans_due_by(double t) const;
  bool scan_due(double t) const;
  void after_motion();
  void interpret(SensorFrame& frame);
  SensorFrame sense() const;

  SimulationConfig config_;
  World world_;
  std::uint64_t odometry_seed_;
  Odometry odometry_;
  Interpreter interpreter_;
  Reflexes reflexes_;
  DepthScan scan_;
  DepthScan mapped_;  // the scan's rays on the static world alone, when the interpreter asks for them
  std::int64_t next_scan_ =
      0;  // scans happen at whole multiples of 1/rate on the clock: the next one's index
  std::vector<conditioning::Event> events_;
};

/// The smallest time step [s]: below it the clock, start + steps * time_step, would stop advancing.
inline constexpr double kMinTimeStep = 1e-4;

/// The first thing wrong with a simulation: its world, robot, interpreter, reflexes or time step.
ConfigProblem find_problem(const SimulationConfig& config);

}  // namespace groundhog::sim
