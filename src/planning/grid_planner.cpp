#include <algorithm>
#include <cassert>
#include <cmath>
#include <iterator>
#include <optional>
#include <tuple>
#include <utility>
#include <vector>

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
  // The padded cell a plan from `start` begins at, or -1 when the start is blocked.
  std::int32_t start_cell(const Eigen::Vector2d& start) const;
  // The result of a search that found the trace, or of the kept trace, from the exact start to the goal.
  PlanResult result_of(const std::vector<std::int32_t>& trace, const Eigen::Vector2d& start,
                       const Eigen::Vector2d& goal, PlanStatus status, double cost) const;
  // Whether the last path stays a path of the optimal cost after the learned cost changed from `before`
  // to the stamps now (PlannerConfig::reuse_plan).
  bool keeps_last_path(std::vector<detail::LearnedCost::Stamp> before) const;

  // The last plan, when it may be kept: one search, from start to goal cell, and its trace.
  struct LastPlan {
    bool valid = false;
    std::int32_t start = -1;
    std::int32_t goal = -1;
    PlanStatus status = PlanStatus::kNoPath;
    double cost = 0.0;
    std::vector<std::int32_t> trace;  // goal to start
    std::vector<std::int32_t> cells;  // the same, sorted
  };

  PlannerConfig config;
  double robot_radius;
  detail::StaticPlanes planes;
  detail::LearnedCost learned;
  detail::BumpObstacles bumps;
  detail::GridSearch search;
  LastPlan last;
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

void GridPlanner::set_learned_cost(const conditioning::CostMap& map, double lambda_present) {
  std::vector<detail::LearnedCost::Stamp> before;
  if (impl_->last.valid) before = impl_->learned.stamps();
  impl_->learned.set(map, lambda_present, impl_->config, impl_->robot_radius, impl_->planes,
                     impl_->search.tiles());
  if (impl_->last.valid) impl_->last.valid = impl_->keeps_last_path(std::move(before));
}

void GridPlanner::clear_learned_cost() {
  impl_->learned.clear(impl_->search.tiles());
  impl_->last.valid = false;
}

void GridPlanner::add_temporary_obstacle(const Eigen::Vector2d& p_W, double radius) {
  impl_->bumps.add(p_W, radius, impl_->planes, impl_->search.tiles());
  impl_->last.valid = false;
}

void GridPlanner::clear_temporary_obstacles() {
  impl_->bumps.clear(impl_->planes, impl_->search.tiles());
  impl_->last.valid = false;
}

bool GridPlanner::Impl::keeps_last_path(std::vector<detail::LearnedCost::Stamp> before) const {
  using Stamp = detail::LearnedCost::Stamp;
  const auto order = [](const Stamp& a, const Stamp& b) {
    return std::tie(a.y0, a.x0, a.y1, a.x1, a.extra, a.forbid) <
           std::tie(b.y0, b.x0, b.y1, b.x1, b.extra, b.forbid);
  };
  const auto same_rectangle = [](const Stamp& a, const Stamp& b) {
    return std::tie(a.y0, a.x0, a.y1, a.x1) < std::tie(b.y0, b.x0, b.y1, b.x1);
  };
  std::vector<Stamp> now = learned.stamps();
  std::sort(before.begin(), before.end(), order);
  std::sort(now.begin(), now.end(), order);
  std::vector<Stamp> removed;
  std::vector<Stamp> added;
  std::set_difference(before.begin(), before.end(), now.begin(), now.end(), std::back_inserter(removed),
                      order);
  std::set_difference(now.begin(), now.end(), before.begin(), before.end(), std::back_inserter(added), order);
  const auto on_path = [&](const Stamp& s) {
    for (int y = s.y0; y <= s.y1; ++y) {
      const auto row = static_cast<std::int32_t>(y) * planes.stride();
      const auto first = std::lower_bound(last.cells.begin(), last.cells.end(), row + s.x0);
      if (first != last.cells.end() && *first <= row + s.x1) return true;
    }
    return false;
  };
  // A stamp the last search did not reach the neighbours of changed nothing it read.
  const auto unread = [&](const Stamp& s) {
    return !search.expanded_within(s.x0 - 1, s.y0 - 1, s.x1 + 1, s.y1 + 1);
  };
  // A stamp added raises its cells' cost (the highest stamp counts) unless it forbids them; one taken out
  // lowers it unless a stamp of the same cells, as high and forbidding alike, is there now.
  for (const Stamp& s : added) {
    if (!unread(s) && (s.forbid || on_path(s))) return false;
  }
  for (const Stamp& s : removed) {
    if (unread(s)) continue;
    const auto [first, end] = std::equal_range(now.begin(), now.end(), s, same_rectangle);
    const bool covered =
        std::any_of(first, end, [&](const Stamp& n) { return n.extra >= s.extra && n.forbid == s.forbid; });
    if (!covered || on_path(s)) return false;
  }
  return true;
}

PlanResult GridPlanner::plan(const Eigen::Vector2d& start, const Eigen::Vector2d& goal) {
  return impl_->plan(start, goal);
}

std::int32_t GridPlanner::Impl::start_cell(const Eigen::Vector2d& start) const {
  const std::int32_t cell = planes.cell_at(start);
  // A start in the inflation moves to the nearest free cell. Obstacles are blocked cells: only a blocked
  // start needs the (dearer) obstacle test.
  if (cell >= 0 && planes.blocked(cell)) return planes.obstacle(cell) ? -1 : planes.nearest_free(start);
  return cell;
}

PlanResult GridPlanner::Impl::plan(const Eigen::Vector2d& start, const Eigen::Vector2d& goal) {
  PlanResult result;
  const std::int32_t start_cell = this->start_cell(start);
  if (start_cell < 0) {
    result.status = PlanStatus::kStartBlocked;
    return result;
  }
  const std::int32_t goal_cell = planes.cell_at(goal);
  if (goal_cell < 0 || planes.blocked(goal_cell)) {
    result.status = PlanStatus::kGoalBlocked;
    return result;
  }

  if (config.reuse_plan && last.valid && last.start == start_cell && last.goal == goal_cell) {
    result = result_of(last.trace, start, goal, last.status, last.cost);
    result.reused = true;
    return result;
  }
  last.valid = false;

  const detail::TileSources layers = sources();
  bool found = false;
  bool one_search = false;
  result.status = PlanStatus::kOk;
  if (!learned.forbids() && bumps.empty()) {
    found = search.run(start_cell, goal_cell, detail::kBlockedStatic, layers, result.expanded);
    one_search = true;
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
  const std::int64_t expanded = result.expanded;
  result = result_of(trace, start, goal, result.status, search.cost_of(goal_cell));
  result.expanded = expanded;
  if (config.reuse_plan && one_search) {
    last.valid = true;
    last.start = start_cell;
    last.goal = goal_cell;
    last.status = result.status;
    last.cost = result.cost;
    last.trace = trace;
    last.cells = trace;
    std::sort(last.cells.begin(), last.cells.end());
  }
  return result;
}

PlanResult GridPlanner::Impl::result_of(const std::vector<std::int32_t>& trace, const Eigen::Vector2d& start,
                                        const Eigen::Vector2d& goal, PlanStatus status, double cost) const {
  PlanResult result;
  result.status = status;
  result.path.reserve(trace.size() + 2);
  const auto append = [&result](const Eigen::Vector2d& p) {
    if (result.path.empty() || result.path.back() != p) result.path.push_back(p);
  };
  append(start);
  if (!trace.empty()) {
    // A trace steps from cell to neighbouring cell: its column and row follow without dividing the index.
    const int stride = planes.stride();
    int x = trace.back() % stride;
    int y = trace.back() / stride;
    append(planes.center_of(x, y));
    for (std::size_t k = trace.size() - 1; k-- > 0;) {
      const std::int32_t delta = trace[k] - trace[k + 1];
      const int dy = delta > 1 ? 1 : (delta < -1 ? -1 : 0);
      const int dx = delta - dy * stride;
      assert(dx >= -1 && dx <= 1 && (dx != 0 || dy != 0));
      x += dx;
      y += dy;
      append(planes.center_of(x, y));
    }
  }
  append(goal);
  result.cost = cost;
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

std::optional<Eigen::Vector2i> GridPlanner::cell_of(const Eigen::Vector2d& p_W) const {
  const std::int32_t cell = impl_->planes.cell_at(p_W);
  if (cell < 0) return std::nullopt;
  const int stride = impl_->planes.stride();
  return Eigen::Vector2i(cell % stride - 1, cell / stride - 1);
}

bool Reach::contains(int i, int j) const {
  const std::span<const Run> runs = row(j);
  const auto after =
      std::upper_bound(runs.begin(), runs.end(), i, [](int x, const Run& r) { return x < r.first; });
  return after != runs.begin() && i <= std::prev(after)->last;
}

Reach GridPlanner::reachable_from(const Eigen::Vector2d& start) const {
  const detail::StaticPlanes& planes = impl_->planes;
  const int height = planes.height();
  const std::int32_t first = impl_->start_cell(start);
  if (first < 0) return Reach({}, std::vector<std::size_t>(static_cast<std::size_t>(height) + 1, 0));
  // Every row's runs of free cells, joined where runs of neighbouring rows share a column: a diagonal move
  // needs both cells beside it open, so the straight moves alone reach the same cells.
  std::vector<Reach::Run> runs;
  std::vector<std::size_t> starts(static_cast<std::size_t>(height) + 1, 0);
  std::vector<std::size_t> parent;  // a union-find over the runs
  const auto root = [&parent](std::size_t r) {
    while (parent[r] != r) r = parent[r] = parent[parent[r]];
    return r;
  };
  for (int j = 0; j < height; ++j) {
    const std::size_t previous = j > 0 ? starts[static_cast<std::size_t>(j) - 1] : 0;
    const std::size_t mine = runs.size();
    starts[static_cast<std::size_t>(j)] = mine;
    planes.free_runs(j, [&](int a, int b) {
      parent.push_back(runs.size());
      runs.push_back({a, b});
    });
    for (std::size_t p = previous, q = mine; p < mine && q < runs.size();) {
      if (runs[p].first <= runs[q].last && runs[q].first <= runs[p].last) parent[root(q)] = root(p);
      runs[p].last < runs[q].last ? ++p : ++q;
    }
  }
  starts.back() = runs.size();
  const int stride = planes.stride();
  const int start_i = first % stride - 1;
  const int start_j = first / stride - 1;
  std::size_t holder = starts[static_cast<std::size_t>(start_j)];
  while (runs[holder].last < start_i) ++holder;  // the start's cell is free: a run of its row holds it
  assert(runs[holder].first <= start_i);
  const std::size_t reached = root(holder);
  std::vector<Reach::Run> kept;
  std::vector<std::size_t> kept_starts(starts.size(), 0);
  for (int j = 0; j < height; ++j) {
    kept_starts[static_cast<std::size_t>(j)] = kept.size();
    for (std::size_t r = starts[static_cast<std::size_t>(j)]; r < starts[static_cast<std::size_t>(j) + 1];
         ++r) {
      if (root(r) == reached) kept.push_back(runs[r]);
    }
  }
  kept_starts.back() = kept.size();
  return Reach(std::move(kept), std::move(kept_starts));
}

std::size_t GridPlanner::tile_count() const { return impl_->search.tiles().count(); }

std::size_t GridPlanner::allocated_bytes() const {
  return impl_->planes.bytes() + impl_->learned.bytes() + impl_->bumps.bytes() + impl_->search.bytes();
}

}  // namespace groundhog::planning
