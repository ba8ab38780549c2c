#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <groundhog/core/pose2.h>
#include <groundhog/core/week_time.h>
#include <groundhog/sim/box_state.h>
#include <groundhog/sim/depth_scan.h>
#include <groundhog/sim/drive_command.h>
#include <groundhog/sim/person_state.h>
#include <groundhog/sim/robot_config.h>
#include <groundhog/sim/world_config.h>

namespace groundhog::sim {

enum class Bumper { kLeft, kFront, kRight };
inline constexpr int kBumperCount = 3;

/// The physical world in Box2D: the static map, walls and furniture, the calendar's boxes and crowds, and
/// the TurtleBot, stepped at a fixed time step. Deterministic for a given configuration and seed.
/// Box2D stays behind this interface: poses and vectors are Eigen, in SI units.
class World {
 public:
  /// Time t [s] counts from midnight of day 0 of the calendar; the run starts at start_time.
  World(const WorldConfig& world, const RobotConfig& robot, std::uint64_t seed, WorkCalendar calendar,
        double start_time, double time_step = 1.0 / 60.0);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  /// One fixed time step with the wanted command, shaped by the drive's limits.
  void step(const DriveCommand& wanted);
  /// Up to `max_steps` steps at once, the wanted command held through them (each step shaped by the
  /// drive's limits as step() shapes it), where nothing can touch the robot or come under a wheel in them:
  /// none of its contacts touching or within reach of its travel, no other fixture nearer than Box2D's
  /// margin allows, every person with a body farther than both can walk, every hazard beyond the wheels'
  /// reach. The robot moves as that many free steps would move it; the people go straight to where their
  /// crowds put them at the end, and boxes change at the end. Returns the steps taken, or 0 when such a run
  /// is not possible now (take step()). WorldConfig::free_run_steps says when a run may be taken.
  int run_free(const DriveCommand& wanted, int max_steps);
  /// The clock after `ahead` more steps [s], as time() will give it then.
  double time_after(std::int64_t ahead) const;
  /// Moves the clock to t >= time() without stepping physics: the robot stands still, the calendar's
  /// objects are placed where they are at t.
  void skip_to(double t);
  /// Fires a named trigger ("back_at_start"): every box that advances on it moves to its next placement.
  void fire_trigger(std::string_view name);

  double time() const;
  double time_step() const;
  WeekTime now() const;
  const WorkCalendar& calendar() const;

  /// The robot's true pose, and the command it is executing (after shaping).
  Pose2 robot_pose() const;
  DriveCommand robot_command() const;
  /// Forward speed [m/s] and turn rate [rad/s] the body actually has after the last step (zero against a
  /// wall).
  DriveCommand robot_velocity() const;
  /// The wheels' positions in the world [m]: left, right.
  std::array<Eigen::Vector2d, 2> wheel_positions() const;
  /// Whether each wheel (left, right) is over a hazard polygon whose window is open now.
  std::array<bool, 2> wheels_over_hazard() const;
  /// Whether each bumper is pressed: a touching contact lies in its sector.
  std::array<bool, kBumperCount> bumpers() const;
  /// Casts the depth fan from the robot's current pose. Not safe to call from two threads at once on one
  /// World (it keeps scratch buffers and a cache of the static fixtures near the fan). With `mapped`, also
  /// what scan_static_depth gives, in the same pass (cheaper than both calls).
  void scan_depth(DepthScan& out, DepthScan* mapped = nullptr) const;
  /// The same rays cast on the static world alone (the map, its border, walls and furniture): what the map
  /// explains of a scan.
  void scan_static_depth(DepthScan& out) const;
  /// The same fan cast ray by ray through b2World::RayCast: slower, the reference scan_depth must equal bit
  /// for bit (its tests and benchmarks compare the two). It sees only the map's fixtures present: all of
  /// them unless WorldConfig::lazy_map_fixtures.
  void scan_depth_reference(DepthScan& out) const;

  /// The people present now, in a fixed order.
  std::span<const PersonState> people() const;
  /// How many of them have a Box2D body now: those near the robot (WorldConfig::person_body_margin).
  int person_body_count() const;
  /// How many steps were taken without b2World::Step (WorldConfig::skip_free_steps).
  std::int64_t free_step_count() const;
  /// Whether people()[index] has a Box2D body now.
  bool person_has_body(std::size_t index) const;
  /// Boxes present now and their poses.
  std::vector<BoxState> boxes() const;
  /// Where a box stands in its current turn, whether or not its window is open (empty: away this turn).
  std::optional<Pose2> box_placement(int index) const;

  /// The world frame's bounding box of everything static [m] (map, walls, obstacles).
  const Eigen::AlignedBox2d& static_bounds() const;
  /// Number of Box2D fixtures used for the static world now (with WorldConfig::lazy_map_fixtures, only the
  /// map's near the robot).
  int static_fixture_count() const;

  /// Teleports the robot (for tests and resets); its command becomes zero.
  void set_robot_pose(const Pose2& pose);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Which bumper a contact at `angle` [rad] from the heading presses, if any (the back half has none).
std::optional<Bumper> bumper_for_angle(double angle, const BumperConfig& config);

}  // namespace groundhog::sim
