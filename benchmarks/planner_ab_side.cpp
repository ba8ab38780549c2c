// One side of planner_ab: the planner of one tree on the benchmark grids. Compiled once for each tree, with
// -Dgroundhog=groundhog_ab_<side> so that the two trees' planners live side by side in one program, and
// GROUNDHOG_AB_SIDE naming the functions below.
#include <algorithm>
#include <memory>

#include "bench_util.h"
#include "planner_ab.h"
#include "planner_grids.h"

namespace {

using namespace groundhog;

struct Side final : planner_ab::Planner {
  Side(int size, bool maze) : grid(bench::make_planner_grid(size, maze)) {
    planner = std::make_unique<planning::GridPlanner>(grid.map, 0.0, bench::planner_config());
    planner->set_learned_cost(conditioning::layer_cost_map(*grid.memory, 0));
    const planning::PlanResult first = planner->plan(grid.start, grid.goal);
    planned = first.ok() ? first.cost : -1.0;
    expansions = first.expanded;
  }
  double cost() const override { return planned; }
  std::int64_t expanded() const override { return expansions; }
  double shortest(int plans) override {
    double best = 1e300;
    for (int i = 0; i < plans; ++i) {
      const bench::Stopwatch watch;
      const planning::PlanResult result = planner->plan(grid.start, grid.goal);
      const double seconds = watch.seconds();
      if (result.cost != planned) return -1.0;  // not the same search as the first
      best = std::min(best, seconds);
    }
    return best;
  }

  bench::PlannerGrid grid;
  std::unique_ptr<planning::GridPlanner> planner;
  double planned = -1.0;
  std::int64_t expansions = 0;
};

}  // namespace

namespace planner_ab {

#define GROUNDHOG_AB_CONCAT(a, b) a##b
#define GROUNDHOG_AB_NAME(a, b) GROUNDHOG_AB_CONCAT(a, b)
std::unique_ptr<Planner> GROUNDHOG_AB_NAME(make_, GROUNDHOG_AB_SIDE)(int size, bool maze) {
  return std::make_unique<Side>(size, maze);
}

}  // namespace planner_ab
