#pragma once

#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include <groundhog/core/calendar_window.h>
#include <groundhog/core/config_problem.h>
#include <groundhog/core/geometry.h>
#include <groundhog/core/occupancy_grid.h>
#include <groundhog/core/pose2.h>
#include <groundhog/sim/crowd_config.h>

namespace groundhog::sim {

/// The world lies within this distance of its origin along each axis [m]: Box2D keeps positions as float,
/// which still resolves a millimetre out here.
inline constexpr double kMaxCoordinate = 1e4;
/// Polygon corners closer than this [m] are welded by Box2D (its linear slop), and a polygon left with fewer
/// is no polygon; world.cpp asserts that the two agree.
inline constexpr double kMinCornerDistance = 0.005;
/// The most corners Box2D gives a polygon (b2_maxPolygonVertices).
inline constexpr std::size_t kMaxPolygonVertices = 8;
/// The trigger fired each time the robot is back at its route's start.
inline constexpr std::string_view kBackAtStart = "back_at_start";

/// A wall between two points [m], thin and two-sided.
struct WallSegment {
  Eigen::Vector2d a = Eigen::Vector2d::Zero();
  Eigen::Vector2d b = Eigen::Vector2d::Zero();
};

/// Fixed furniture: a convex polygon of 3 to 8 vertices [m], counter-clockwise.
struct ConvexObstacle {
  std::vector<Eigen::Vector2d> vertices;
};

/// A box that comes and goes: present while its window is open, at one placement at a time. With a trigger,
/// it moves to the next placement each time the trigger fires (the corridor experiment moves its box each
/// time the robot is back at the start); after the last placement it stays there. An empty placement means
/// the box is away for that turn.
struct BoxConfig {
  std::string name;
  Eigen::Vector2d size = Eigen::Vector2d(0.48, 0.32);  ///< [m] along its own x and y
  std::vector<std::optional<Pose2>> placements;        ///< at least one
  CalendarWindow window;
  std::string advance_on;  ///< trigger name, empty when the box never moves
};

/// Where a wheel drops: a hole or a stair edge, any simple polygon [m], there while its window is open (a
/// spill on one morning); outside it the floor is sound.
struct HazardConfig {
  std::string name;
  std::vector<Eigen::Vector2d> polygon;
  CalendarWindow window;
};

/// What a map's unknown cells (a SLAM map's grey: never seen) are, as nav2's costmaps offer it.
enum class UnknownSpace {
  kSolid,        ///< walls for the robot, the depth camera and the planner (nav2: unknown as lethal)
  kFree,         ///< free floor for all (nav2: track_unknown_space false)
  kPlannerOnly,  ///< free for the robot and the camera, but the planner keeps out (unknown_cost_value lethal)
};

/// Everything that is not the robot.
struct WorldConfig {
  /// A map_server map: every cell that is not free is solid. Shared, not copied, by the scenario, the run's
  /// config, the simulation and the world: a map can be hundreds of MB.
  std::shared_ptr<const OccupancyGrid> map;
  /// The map's unknown cells; beyond the map's edge stays solid whatever this says.
  UnknownSpace unknown_space = UnknownSpace::kSolid;
  std::vector<WallSegment> walls;
  std::vector<ConvexObstacle> obstacles;
  std::vector<BoxConfig> boxes;
  std::vector<HazardConfig> hazards;
  std::vector<CrowdFlowConfig> crowd_flows;
  std::vector<CrowdReplayConfig> crowd_replays;
  /// People farther from the robot than the depth camera's reach plus their radius plus this margin [m]
  /// have no Box2D body: they can touch nothing and no ray can reach them, and every moving body costs
  /// Box2D's broad phase each step. They are placed exactly where their body would be once they come near.
  /// Infinity gives everyone a body.
  double person_body_margin = 1.0;
  /// On (the default): a step in which none of the robot's contacts touches or can touch within the step
  /// (each other shape farther from the robot than both bodies travel in it, and no fixture created,
  /// enabled or moved by hand since Box2D's last step) is taken without b2World::Step: contacts whose boxes
  /// ceased to overlap are destroyed as Box2D's step would, the robot and the people's bodies move by the
  /// float operations Box2D's solver applies to bodies without touching contacts, so that the motion is the
  /// same, and Box2D then pairs what moved as its step would. What may differ from stepping Box2D every
  /// step (off) is when and in which order Box2D pairs fixtures (a moved body's box is not swept over the
  /// step), and so the order in which later contacts are solved; on the shipped scenarios the outputs are
  /// the same to the byte.
  bool skip_free_steps = true;
  /// At most this many steps taken at once where nothing can touch the robot in them (World::run_free),
  /// its command held through them: the path follower and the sensors are then asked once a run, not once
  /// a step, and the people walk straight to where their crowds put them at its end. 1 (the default) takes
  /// every step by itself, as the thesis's robot runs; more is faster and not the same motion (its command
  /// lags by up to a run), documented in docs/benchmarks.md. Runs need skip_free_steps.
  int free_run_steps = 1;
  /// Off (the default): every rectangle of the map is a Box2D fixture from the start. On: only those near
  /// the robot are (MapFixtures: within 1 m of it at least, made and destroyed as it moves), so that a
  /// large map does not hold tens of thousands of fixtures; the depth fan casts against the rectangles
  /// themselves either way. The motion and the scans are those of all fixtures present; what may differ is
  /// the order in which Box2D lists the fixtures and so its contacts, which decides the last bits of the
  /// solver's result where the robot touches two things at once; on the shipped scenarios the outputs are
  /// the same to the byte. World::scan_depth_reference then sees only the fixtures present.
  bool lazy_map_fixtures = false;
};

/// The longest run WorldConfig::free_run_steps may ask for: runs end before anything could touch the robot,
/// and at 60 Hz and top speed no run is longer than Box2D's 0.1 m margin lets it be in any case.
inline constexpr int kMaxFreeRunSteps = 60;

/// The first thing wrong with a world: shapes Box2D cannot take, anything beyond kMaxCoordinate, boxes,
/// hazards, crowds.
ConfigProblem find_problem(const WorldConfig& config);
/// Adds a problem when p [m] lies beyond kMaxCoordinate on an axis, naming key[0] or key[1].
void check_within_world(ConfigCheck& check, const Eigen::Vector2d& p, const std::string& key);
/// What keeps a robot of `radius` [m] from standing at p [m] in a sound world: p off the map or on a cell
/// of it that is not free floor, the robot's disc across an obstacle or a wall, or p in a hazard that is
/// there at every hour. Empty when nothing does. Boxes and hazards with a window come and go, and are not
/// asked.
std::string what_blocks(const WorldConfig& world, const Eigen::Vector2d& p, double radius);

}  // namespace groundhog::sim
