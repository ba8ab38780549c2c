// The planner of this tree against that of another (its sources in GROUNDHOG_AB_BASE), both in one program
// on planner_bench's four grids: in each round the two plan in turn, the one to go first alternating, so
// that whatever speed the machine runs at is the same for both. Between processes a plan's time can move
// by more than a change to the search gains.
//
// Usage: planner_ab [--rounds N] (default 30)
// Prints, for each grid, each side's shortest plan over the rounds and the median over the rounds of
// tree / base (below 1 when this tree is faster), then
//   ratio ab_<grid> X   that median
// Exits 1 when the two trees' plans differ in cost (they are then not the same search).
#include "planner_ab.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "bench_util.h"

namespace {

struct Grid {
  const char* name;
  int size;
  bool maze;
  int plans;  // timed a side's turn, so that a turn takes a few milliseconds
};

int run(int rounds) {
  static constexpr Grid kGrids[] = {{"open_250", 250, false, 20},
                                    {"maze_250", 250, true, 5},
                                    {"open_1000", 1000, false, 5},
                                    {"maze_1000", 1000, true, 1}};
  int status = 0;
  for (const Grid& grid : kGrids) {
    const std::unique_ptr<planner_ab::Planner> base = planner_ab::make_base(grid.size, grid.maze);
    const std::unique_ptr<planner_ab::Planner> tree = planner_ab::make_tree(grid.size, grid.maze);
    if (base->cost() < 0.0 || base->cost() != tree->cost()) {
      std::fprintf(stderr, "planner_ab: %s: base cost %.17g, tree cost %.17g: not the same search\n",
                   grid.name, base->cost(), tree->cost());
      status = 1;
      continue;
    }
    base->shortest(grid.plans);  // each side's first timed turn starts warm
    tree->shortest(grid.plans);
    double base_best = 1e300;
    double tree_best = 1e300;
    std::vector<double> ratios;
    for (int r = 0; r < rounds; ++r) {
      double b = 0.0;
      double t = 0.0;
      if (r % 2 == 0) {
        b = base->shortest(grid.plans);
        t = tree->shortest(grid.plans);
      } else {
        t = tree->shortest(grid.plans);
        b = base->shortest(grid.plans);
      }
      if (b < 0.0 || t < 0.0) {
        std::fprintf(stderr, "planner_ab: %s: a plan's cost changed between repetitions\n", grid.name);
        return 1;
      }
      base_best = std::min(base_best, b);
      tree_best = std::min(tree_best, t);
      ratios.push_back(t / b);
    }
    const double ratio = groundhog::bench::median(ratios);
    std::printf("%-10s base %9.4f ms  tree %9.4f ms (shortest)  tree/base %.3f (median of %d rounds)%s\n",
                grid.name, 1e3 * base_best, 1e3 * tree_best, ratio, rounds,
                base->expanded() == tree->expanded() ? "" : "  expansions differ");
    groundhog::bench::print_ratio(std::string("ab_") + grid.name, ratio);
  }
  return status;
}

}  // namespace

int main(int argc, char** argv) {
  int rounds = 30;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--rounds") == 0 && i + 1 < argc && std::atoi(argv[i + 1]) > 0) {
      rounds = std::atoi(argv[++i]);
    } else {
      std::fprintf(stderr, "usage: planner_ab [--rounds N]\n");
      return 2;
    }
  }
  return run(rounds);
}
