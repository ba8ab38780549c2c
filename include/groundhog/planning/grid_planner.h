#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <groundhog/conditioning/conditioning_config.h>
#include <groundhog/conditioning/cost_map.h>
#include <groundhog/core/occupancy_grid.h>
#include <groundhog/planning/world_raster.h>
#include <groundhog/sim/world_config.h>

namespace groundhog::planning {

/// The path planner's settings (docs/planning.md).
struct PlannerConfig {
  double resolution = 0.1;  ///< planning cell size [m], finer than the 0.4 m conditioning grid
  /// Kept clear beyond the robot's radius [m] (nav2's inscribed radius + margin).
  double inflation_margin = 0.05;
  /// Extra cost of a move per unit of V / lambda_present (the conditioning's asymptote, 100 by default) of
  /// the conditioning cell it enters, as a multiple of the move's length: a cell of V = lambda_present costs
  /// (1 + v_weight) times its length.
  double v_weight = 4.0;
  /// Cells of V at or above this are forbidden unless no path exists without them; above lambda_present
  /// disables it.
  double forbid_above = 101.0;
  /// Radius of the temporary obstacle a bump or a wheel drop leaves where it happened, for the rest of the
  /// errand [m] (what a navigation stack's bumper and cliff layers do); 0, the thesis's planner, leaves it
  /// out.
  double bump_radius = 0.0;
  /// Spread each conditioning cell's learned cost over the planning cells within the robot's radius of it,
  /// so that the robot's body, not only its centre, keeps out of a cell it learned to avoid. Off, the
  /// thesis's rule: a cell's V costs a path whose centre enters it.
  bool spread_learned = false;
  /// A plan from the same start and goal cells as the last plan, after set_learned_cost, keeps the last
  /// path instead of searching again when the change cannot make it worse than another: V changed only
  /// where the last search did not look (then it is the path a fresh search finds), or rose only off the
  /// path (then it is a path of the cost a fresh search finds, which may pick another of that cost). No plan
  /// is kept while cells are to be avoided (forbidden, or near a temporary obstacle). Off, every plan
  /// searches afresh.
  bool reuse_plan = false;
};

/// The most cells a planner's dense grid may have: about 20 bytes each, 10^8 cells is 2 GB, a 1 km x 1 km
/// world at 0.1 m.
inline constexpr double kMaxPlanningCells = 1e8;

/// The first thing wrong with the settings (the resolution, the weights), or none.
ConfigProblem find_problem(const PlannerConfig& config);
/// The same, and whether a grid over `bounds` [m] fits kMaxPlanningCells; keys start with "planner.".
ConfigProblem find_problem(const PlannerConfig& config, const Eigen::AlignedBox2d& bounds);

/// What a planning request came to. Expected outcomes, not errors.
enum class PlanStatus {
  kOk,                  ///< a path, avoiding forbidden cells and temporary obstacles
  kOkThroughForbidden,  ///< a path, but only through forbidden cells or temporary obstacles
  kStartBlocked,        ///< the start is inside an obstacle or its inflation (and no free cell is near)
  kGoalBlocked,         ///< the goal is
  kNoPath,              ///< start and goal are not connected
};

/// "ok", "ok_through_forbidden", "start_blocked", "goal_blocked", "no_path".
const char* plan_status_name(PlanStatus status);

struct PlanResult {
  PlanStatus status = PlanStatus::kNoPath;
  /// The exact start, the cell centres from the start cell to the goal cell, and the exact goal [m]
  /// (consecutive duplicates left out). Empty unless ok().
  std::vector<Eigen::Vector2d> path;
  double cost = 0.0;          ///< the cost of the cell moves, start cell to goal cell [m-equivalent]
  double length = 0.0;        ///< the length of `path` as a polyline [m]
  std::int64_t expanded = 0;  ///< nodes expanded, over both searches when there were two, for benchmarks
  bool reused = false;        ///< the last plan's path, kept (PlannerConfig::reuse_plan): nothing expanded
  bool ok() const { return status == PlanStatus::kOk || status == PlanStatus::kOkThroughForbidden; }
};

/// The cells of a planning grid that a plan from one start can reach past the static obstacles, kept as
/// runs of cells along each row: a 1 km grid of open floor takes a few runs a row, not a bit a cell.
class Reach {
 public:
  struct Run {
    int first;  ///< the run's first column
    int last;   ///< its last column, inclusive
  };

  Reach() = default;
  /// Runs given row by row: row j's are runs[row_starts[j] .. row_starts[j + 1]), in column order.
  Reach(std::vector<Run> runs, std::vector<std::size_t> row_starts)
      : runs_(std::move(runs)), row_starts_(std::move(row_starts)) {}

  /// Whether no cell is reached: the start is blocked.
  bool empty() const { return runs_.empty(); }
  /// The reached runs of row j, in column order.
  std::span<const Run> row(int j) const {
    const auto k = static_cast<std::size_t>(j);
    return {runs_.data() + row_starts_[k], row_starts_[k + 1] - row_starts_[k]};
  }
  /// Whether cell (i, j) is reached; (i, j) must lie on the grid.
  bool contains(int i, int j) const;

 private:
  std::vector<Run> runs_;
  std::vector<std::size_t> row_starts_;  // one more than the grid's rows
};

/// A* on an 8-connected grid with the octile heuristic and no corner cutting (a diagonal move needs both
/// cells beside it free), optimal for its costs: moving into a cell costs the move's length (resolution or
/// resolution * sqrt 2 [m]) times (1 + v_weight * V / lambda_present) of the conditioning cell holding that
/// cell's centre. Static obstacles come from an occupancy grid inflated by the robot's radius plus a margin;
/// the learned cost comes from one hour layer of the conditioning memory. Memory grows with what is used, not
/// with the map: the static obstacles are bit planes, the learned cost is one rectangle a conditioning
/// cell, and the search works in square tiles allocated when a search first reaches them and kept between
/// plans (a stamp marks what belongs to the current one, so nothing is cleared); see
/// docs/planning.md.
class GridPlanner {
 public:
  /// Builds the planning grid over the map's extent at the configured resolution; a planning cell is
  /// blocked when any map cell it covers is not free, when it reaches beyond the map, or when its centre
  /// lies closer than robot_radius + inflation_margin [m] to a map cell that is not free or to the map's
  /// edge. robot_radius >= 0 [m]; the config must pass find_problem.
  GridPlanner(const OccupancyGrid& map, double robot_radius, const PlannerConfig& config = {});
  /// The same planner as GridPlanner(rasterize_static_world(world, bounds, config.resolution), ...), built
  /// band by band so that the whole raster is never held.
  GridPlanner(const sim::WorldConfig& world, const Eigen::AlignedBox2d& bounds, double robot_radius,
              const PlannerConfig& config = {});
  /// Copies are deep; a moved-from planner may only be assigned to or destroyed.
  GridPlanner(const GridPlanner& other);
  GridPlanner& operator=(const GridPlanner& other);
  GridPlanner(GridPlanner&& other) noexcept;
  GridPlanner& operator=(GridPlanner&& other) noexcept;
  ~GridPlanner();

  /// Sets the learned cost from a model's cost map (cells with no V cost nothing extra), replacing the
  /// previous one; cells of V >= forbid_above become forbidden. lambda_present > 0 is what the map's V is
  /// normalised by: its conditioning config's.
  void set_learned_cost(const conditioning::CostMap& map,
                        double lambda_present = conditioning::ConditioningConfig{}.lambda_present);
  /// Clears the learned cost and the forbidden cells.
  void clear_learned_cost();

  /// Marks a short-lived obstacle, such as what a bumper just hit: planning cells within `radius` [m] of it
  /// plus the inflation radius are avoided, like forbidden cells, unless no path exists without them. The
  /// learned cost is untouched: this is what the robot knows now, not what it has learned.
  void add_temporary_obstacle(const Eigen::Vector2d& p_W, double radius);
  void clear_temporary_obstacles();

  /// Plans from start to goal [m], world frame. A start that lies in the inflation of an obstacle but not
  /// in the obstacle (the robot was pushed against a wall) is moved to the nearest free cell centre within
  /// the inflation radius; the path then still begins at the exact start.
  PlanResult plan(const Eigen::Vector2d& start, const Eigen::Vector2d& goal);

  const PlannerConfig& config() const;
  int width() const;
  int height() const;
  double resolution() const;
  const Eigen::Vector2d& origin() const;
  /// robot_radius + inflation_margin [m].
  double inflation_radius() const;
  /// Whether a cell is statically blocked (obstacle or inflation); cells one beyond the grid count as
  /// blocked.
  bool blocked(int i, int j) const;
  /// Whether a cell's V is at or above forbid_above in the learned cost.
  bool forbidden(int i, int j) const;
  /// Whether a cell is avoided unless there is no other way: forbidden, or near a temporary obstacle.
  bool avoided(int i, int j) const;
  /// The extra cost factor v_weight * V / lambda_present of a planning cell.
  float learned(int i, int j) const;
  /// The cost of a polyline [m-equivalent] under the learned cost now: each piece of it, a cell long at
  /// most, costs its length times (1 + the extra cost of the cell holding its middle), as A*'s moves do.
  /// Static obstacles and avoided cells are not counted: this measures how V changed on a planned path.
  double cost_along(std::span<const Eigen::Vector2d> path) const;

  /// The cell (i, j) holding a world point [m], or nothing off the grid.
  std::optional<Eigen::Vector2i> cell_of(const Eigen::Vector2d& p_W) const;
  /// The cells a plan from `start` [m] can reach past the static obstacles alone (the learned cost and the
  /// temporary obstacles left out), among them the cell a plan from there starts at (the start's own, or for
  /// a start in the inflation the nearest free one); none when a plan from there ends start_blocked. A goal
  /// outside them always ends no_path or goal_blocked.
  Reach reachable_from(const Eigen::Vector2d& start) const;

  /// Search tiles allocated so far (kTileSide x kTileSide cells each).
  std::size_t tile_count() const;
  /// Bytes held by the planner's own buffers: bit planes, learned-cost rectangles, tiles, queue [B].
  std::size_t allocated_bytes() const;
  static constexpr int kTileSide = 64;  // cells a side of a search tile

 private:
  // The static world, the learned cost, the temporary obstacles and the search (grid_planner.cpp).
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace groundhog::planning
