#include <cassert>
#include <cmath>
#include <utility>

#include <groundhog/planning/grid_planner.h>

#include "bump_obstacles.h"
#include "grid_search.h"
#include "learned_cost.h"
#include "static_planes.h"

namespace groundhog::planning {

static_assert(GridPlanner::kTileSide == detail::kTileSide);

ConfigProblem find_problem(const PlannerConfig& c) {
  return std::move(ConfigCheck()
                       .in(c.resolution, "resolution", 0.01, 10.0)
                       .in(c.inflation_margin, "inflation_margin", 0.0, 10.0)
                       .in(c.v_weight, "v_weight", 0.0, 1000.0)
                       .in(c.forbid_above, "forbid_above", 0.0, 1000.0, true)
                       .in(c.bump_radius, "bump_radius", 0.0, 10.0))
      .problem();
}

ConfigProblem find_problem(const PlannerConfig& c, const Eigen::AlignedBox2d& bounds) {
  ConfigCheck check;
  check.part(find_problem(c), "planner");
  if (check.failed()) return std::move(check).problem();
  const Eigen::Vector2d cells = (bounds.sizes() / c.resolution).array().ceil();
  const double count = cells.x() * cells.y();
  check.that(count <= kMaxPlanningCells, &c.resolution, "planner.resolution",  // also when not finite
             "the world is too large for the path planner: its grid would have " + shortest_text(count) +
                 " cells of " + shortest_text(c.resolution) + " m, at most " +
                 std::to_string(static_cast<long long>(kMaxPlanningCells)) +
                 " fit (give planner.resolution a coarser value, or conditioning.grid a smaller size)");
  return std::move(check).problem();
}

const char* plan_status_name(PlanStatus status) {
  switch (status) {
    case PlanStatus::kOk:
      return "ok";
    case PlanStatus::kOkThroughForbidden:
      return "ok_through_forbidden";
    case PlanStatus::kStartBlocked:
      return "start_blocked";
    case PlanStatus::kGoalBlocked:
      return "goal_blocked";
    case PlanStatus::kNoPath:
      return "no_path";
  }
  assert(false && "unknown PlanStatus");
  return "unknown";
}

// The planner's layers, each in its own file: the static world on the grid, the learned cost stamped on
// it, the temporary obstacles, and the search whose tiles hold what the others say of the cells it reaches.
struct GridPlanner::Impl {
  Impl(const PlannerConfig& planner_config, double radius, detail::StaticPlanes static_planes)
      : config(planner_config), robot_radius(radius), planes(std::move(static_planes)), search(planes) {}

  detail::TileSources sources() const { return {planes, learned, bumps}; }
  // Whether a padded cell is forbidden or near a temporary obstacle, without a tile.
  bool avoided(std::int32_t cell) const {
    return learned.forbidden(cell % planes.stride() - 1, cell / planes.stride() - 1) || bumps.contains(cell);
  }
  PlanResult plan(const Eigen::Vector2d& start, const Eigen::Vector2d& goal);

  PlannerConfig config;
  double robot_radius;
  detail::StaticPlanes planes;
  detail::LearnedCost learned;
  detail::BumpObstacles bumps;
  detail::GridSearch search;
};

GridPlanner::GridPlanner(const OccupancyGrid& map, double robot_radius, const PlannerConfig& config) {
  assert(!find_problem(config));
  assert(std::isfinite(robot_radius) && robot_radius >= 0.0);
  impl_ = std::make_unique<Impl>(
      config, robot_radius,
      detail::StaticPlanes(map, config.resolution, robot_radius + config.inflation_margin));
}

GridPlanner::GridPlanner(const sim::WorldConfig& world, const Eigen::AlignedBox2d& bounds,
                         double robot_radius, const PlannerConfig& config) {
  assert(!find_problem(config));
  assert(std::isfinite(robot_radius) && robot_radius >= 0.0);
  impl_ = std::make_unique<Impl>(
      config, robot_radius,
      detail::StaticPlanes(world, bounds, config.resolution, robot_radius + config.inflation_margin));
}

GridPlanner::GridPlanner(const GridPlanner& other) : impl_(std::make_unique<Impl>(*other.impl_)) {}

GridPlanner& GridPlanner::operator=(const GridPlanner& other) {
  if (this != &other) impl_ = std::make_unique<Impl>(*other.impl_);
  return *this;
}

GridPlanner::GridPlanner(GridPlanner&& other) noexcept = default;
GridPlanner& GridPlanner::operator=(GridPlanner&& other) noexcept = default;
GridPlanner::~GridPlanner() = default;

void GridPlanner::set_learned_cost(const conditioning::Memory& memory, int layer, double lambda_present) {
  impl_->learned.set(memory, layer, lambda_present, impl_->config, impl_->robot_radius, impl_->planes,
                     impl_->search.tiles());
}

void GridPlanner::clear_learned_cost() { impl_->learned.clear(impl_->search.tiles()); }

void GridPlanner::add_temporary_obstacle(const Eigen::Vector2d& p_W, double radius) {
  impl_->bumps.add(p_W, radius, impl_->planes, impl_->search.tiles());
}

void GridPlanner::clear_temporary_obstacles() { impl_->bumps.clear(impl_->planes, impl_->search.tiles()); }

PlanResult GridPlanner::plan(const Eigen::Vector2d& start, const Eigen::Vector2d& goal) {
  return impl_->plan(start, goal);
}

PlanResult GridPlanner::Impl::plan(const Eigen::Vector2d& start, const Eigen::Vector2d& goal) {
  PlanResult result;
  std::int32_t start_cell = planes.cell_at(start);
  if (start_cell < 0 || planes.obstacle(start_cell)) {
    result.status = PlanStatus::kStartBlocked;
    return result;
  }
  if (planes.blocked(start_cell)) {
    start_cell = planes.nearest_free(start);
    if (start_cell < 0) {
      result.status = PlanStatus::kStartBlocked;
      return result;
    }
  }
  const std::int32_t goal_cell = planes.cell_at(goal);
  if (goal_cell < 0 || planes.blocked(goal_cell)) {
    result.status = PlanStatus::kGoalBlocked;
    return result;
  }

  const detail::TileSources layers = sources();
  bool found = false;
  result.status = PlanStatus::kOk;
  if (!learned.forbids() && bumps.empty()) {
    found = search.run(start_cell, goal_cell, detail::kBlockedStatic, layers, result.expanded);
  } else {
    // An avoided goal cannot be reached without avoided cells: skip the search that would prove it.
    if (!avoided(goal_cell))
      found = search.run(start_cell, goal_cell, detail::kBlockedStatic | detail::kAvoided, layers,
                         result.expanded);
    if (!found) {
      found = search.run(start_cell, goal_cell, detail::kBlockedStatic, layers, result.expanded);
      result.status = PlanStatus::kOkThroughForbidden;
    }
  }
  if (!found) {
    result.status = PlanStatus::kNoPath;
    return result;
  }

  const std::vector<std::int32_t>& trace = search.trace(start_cell, goal_cell);
  result.path.reserve(trace.size() + 2);
  const auto append = [&result](const Eigen::Vector2d& p) {
    if (result.path.empty() || result.path.back() != p) result.path.push_back(p);
  };
  append(start);
  for (auto it = trace.rbegin(); it != trace.rend(); ++it) append(planes.center_of(*it));
  append(goal);
  result.cost = search.cost_of(goal_cell);
  for (std::size_t k = 1; k < result.path.size(); ++k)
    result.length += (result.path[k] - result.path[k - 1]).norm();
  return result;
}

const PlannerConfig& GridPlanner::config() const { return impl_->config; }
int GridPlanner::width() const { return impl_->planes.width(); }
int GridPlanner::height() const { return impl_->planes.height(); }
double GridPlanner::resolution() const { return impl_->planes.resolution(); }
const Eigen::Vector2d& GridPlanner::origin() const { return impl_->planes.origin(); }
double GridPlanner::inflation_radius() const { return impl_->planes.inflation_radius(); }
bool GridPlanner::blocked(int i, int j) const { return impl_->planes.blocked(impl_->planes.index(i, j)); }
bool GridPlanner::forbidden(int i, int j) const { return impl_->learned.forbidden(i, j); }
bool GridPlanner::avoided(int i, int j) const {
  return impl_->avoided(static_cast<std::int32_t>(impl_->planes.index(i, j)));
}
float GridPlanner::learned(int i, int j) const { return impl_->learned.extra(i, j); }

double GridPlanner::cost_along(std::span<const Eigen::Vector2d> path) const {
  const detail::StaticPlanes& planes = impl_->planes;
  const double step = planes.resolution();
  double cost = 0.0;
  for (std::size_t k = 1; k < path.size(); ++k) {
    const Eigen::Vector2d d = path[k] - path[k - 1];
    const double length = d.norm();
    // Sampled at the middles of pieces no longer than a cell, so that a taut path's long legs are costed
    // by every cell they cross, as A*'s moves are.
    const int pieces = std::max(1, static_cast<int>(std::ceil(length / step - 1e-9)));
    for (int n = 0; n < pieces; ++n) {
      const std::int32_t cell = planes.cell_at(path[k - 1] + d * ((n + 0.5) / pieces));
      const double extra =
          cell >= 0 ? impl_->learned.extra(cell % planes.stride() - 1, cell / planes.stride() - 1) : 0.0;
      cost += length / pieces * (1.0 + extra);
    }
  }
  return cost;
}

std::size_t GridPlanner::tile_count() const { return impl_->search.tiles().count(); }

std::size_t GridPlanner::allocated_bytes() const {
  return impl_->planes.bytes() + impl_->learned.bytes() + impl_->bumps.bytes() + impl_->search.bytes();
}

}  // namespace groundhog::planning
