// GridPlanner::plan against Boost.Graph's astar_search on the same 8-connected weighted grids (250 x 250
// and 1000 x 1000 cells of 0.1 m, open and maze-like, with learned cost on one 0.4 m cell in five), then
// replanning after one new V cell beside the path and after five cells' V on the path rose, then building
// the planning grid (the depot map, a 1000 x 1000 maze). Ends with the ratio lines: astar_vs_boost_<grid>
// (boost time / groundhog time on each grid), replan_on_path_vs_fresh (the median over the grids of replan
// time / fresh plan time after five cells on the path rose), then
//   ratio astar_vs_boost X    the median over the grids of boost time / groundhog time
//   ratio replan_vs_fresh X   the median over the grids of replan time / fresh plan time after a new V cell
//                             appeared beside the path
// Times are the median of the repetitions (5 unless --benchmark_repetitions says otherwise), wall clock.
// astar_vs_boost_cpu_<grid> and astar_vs_boost_cpu are the same ratios of CPU times: on a loaded machine
// wall clock times grow with the other programs' share of the cores, CPU times far less.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <map>
#include <memory>
#include <numbers>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include <benchmark/benchmark.h>
#include <boost/graph/astar_search.hpp>
#include <boost/graph/compressed_sparse_row_graph.hpp>
#include <boost/property_map/property_map.hpp>

#include <groundhog/conditioning/memory.h>
#include <groundhog/conditioning/rescorla_wagner_model.h>
#include <groundhog/core/occupancy_grid.h>
#include <groundhog/io/map_server.h>
#include <groundhog/planning/grid_planner.h>

#include "median_reporter.h"
#include "planner_grids.h"

namespace groundhog::planning {
namespace {

using bench::make_maze;
using bench::planner_config;
constexpr double kResolution = bench::kGridResolution;
constexpr int kRepetitions = 5;

// One case: a grid, its learned cost (layer 0; layer 1 the same with a few cells on the path raised;
// layer 2 the same as layer 0 with one new cell beside the path), a planner holding each layer, and the
// request.
struct Case {
  std::string name;
  std::unique_ptr<GridPlanner> planner;    // layer 0
  std::unique_ptr<GridPlanner> planner_b;  // layer 1
  std::unique_ptr<GridPlanner> planner_c;  // layer 2
  std::unique_ptr<GridPlanner> reusing;    // with reuse_plan
  std::unique_ptr<conditioning::Memory> memory;
  Eigen::Vector2d start;
  Eigen::Vector2d goal;
};

Case make_case(int size, bool maze) {
  bench::PlannerGrid planner_grid = bench::make_planner_grid(size, maze);
  Case c;
  c.name = planner_grid.name;
  const OccupancyGrid& map = planner_grid.map;
  c.memory = std::move(planner_grid.memory);
  c.start = planner_grid.start;
  c.goal = planner_grid.goal;
  c.planner = std::make_unique<GridPlanner>(map, 0.0, planner_config());
  c.planner->set_learned_cost(conditioning::layer_cost_map(*c.memory, 0));
  // Layer 1: five cells along the path of layer 0 become V = 100.
  const PlanResult first = c.planner->plan(c.start, c.goal);
  if (!first.ok()) {
    std::fprintf(stderr, "planner_bench: no path on %s\n", c.name.c_str());
    std::abort();
  }
  for (int k = 1; k <= 5; ++k) {
    const Eigen::Vector2d& p = first.path[first.path.size() * static_cast<std::size_t>(k) / 6];
    if (const auto cell = c.memory->grid().cell_of(p))
      c.memory->store(1, *cell, conditioning::CellState(100.0));
  }
  c.planner_b = std::make_unique<GridPlanner>(map, 0.0, planner_config());
  c.planner_b->set_learned_cost(conditioning::layer_cost_map(*c.memory, 1));
  // Layer 2: a cell of no V beside the middle of the path, holding none of its cells, becomes V = 100.
  c.memory->for_each_cell(0, [&](conditioning::CellIndex cell, const conditioning::CellState& state) {
    c.memory->store(2, cell, conditioning::CellState(state.v));
  });
  const conditioning::Grid& grid = c.memory->grid();
  const conditioning::CellIndex middle = *grid.cell_of(first.path[first.path.size() / 2]);
  bool placed = false;
  for (int k = 0; k < 8 && !placed; ++k) {
    static constexpr int kDx[8] = {1, -1, 0, 0, 1, -1, 1, -1};
    static constexpr int kDy[8] = {0, 0, 1, -1, 1, 1, -1, -1};
    const conditioning::CellIndex next{middle.x + kDx[k], middle.y + kDy[k]};
    if (!grid.contains(next) || c.memory->v(0, next) > 0.0) continue;
    if (std::any_of(first.path.begin(), first.path.end(), [&](const Eigen::Vector2d& p) {
          const auto held = grid.cell_of(p);
          return held && held->x == next.x && held->y == next.y;
        }))
      continue;
    c.memory->store(2, next, conditioning::CellState(100.0));
    placed = true;
  }
  if (!placed) {
    std::fprintf(stderr, "planner_bench: no free cell beside the path on %s\n", c.name.c_str());
    std::abort();
  }
  c.planner_c = std::make_unique<GridPlanner>(map, 0.0, planner_config());
  c.planner_c->set_learned_cost(conditioning::layer_cost_map(*c.memory, 2));
  PlannerConfig reuse = planner_config();
  reuse.reuse_plan = true;
  c.reusing = std::make_unique<GridPlanner>(map, 0.0, reuse);
  return c;
}

// ---- Boost.Graph on the same grid

// The graph a performance-minded Boost user builds for a fixed grid: compressed_sparse_row_graph, Boost's
// static graph, with the edges and their weights built once from the planner's own cells (free cells, 8
// neighbours, no corner cutting, weight = move length * (1 + learned cost of the cell entered)). Blocked
// cells are vertices without edges, so that vertex and cell indices agree. grid_graph, Boost's implicit
// grid, has no diagonal neighbours.
struct EdgeWeight {
  double weight;
};
using BoostGraph = boost::compressed_sparse_row_graph<boost::directedS, boost::no_property, EdgeWeight>;
using Vertex = boost::graph_traits<BoostGraph>::vertex_descriptor;

struct BoostCase {
  std::string name;
  int width = 0;
  BoostGraph graph;
  // Property maps, allocated once and reused: astar_search still initialises every vertex on each call.
  std::vector<Vertex> predecessor;
  std::vector<double> distance;
  std::vector<double> rank;
  std::vector<boost::default_color_type> color;
};

std::unique_ptr<BoostCase> make_boost_case(const Case& c) {
  const GridPlanner& p = *c.planner;
  const int w = p.width();
  const int h = p.height();
  std::vector<std::pair<std::size_t, std::size_t>> edges;
  std::vector<EdgeWeight> weights;
  const auto id = [w](int i, int j) { return static_cast<std::size_t>(j) * w + i; };
  for (int j = 0; j < h; ++j) {
    for (int i = 0; i < w; ++i) {
      if (p.blocked(i, j)) continue;
      for (int dj = -1; dj <= 1; ++dj) {
        for (int di = -1; di <= 1; ++di) {
          if ((di == 0 && dj == 0) || p.blocked(i + di, j + dj)) continue;  // blocked() is defined one beyond
          if (di != 0 && dj != 0 && (p.blocked(i + di, j) || p.blocked(i, j + dj))) continue;
          const double step = di != 0 && dj != 0 ? kResolution * std::numbers::sqrt2 : kResolution;
          edges.emplace_back(id(i, j), id(i + di, j + dj));
          weights.push_back({step * (1.0 + static_cast<double>(p.learned(i + di, j + dj)))});
        }
      }
    }
  }
  auto b = std::make_unique<BoostCase>();
  b->name = c.name;
  b->width = w;
  const std::size_t n = static_cast<std::size_t>(w) * h;
  b->graph = BoostGraph(boost::edges_are_sorted, edges.begin(), edges.end(), weights.begin(), n);
  b->predecessor.resize(n);
  b->distance.resize(n);
  b->rank.resize(n);
  b->color.resize(n);
  return b;
}

// The same octile heuristic [m] as the planner's.
class OctileHeuristic : public boost::astar_heuristic<BoostGraph, double> {
 public:
  OctileHeuristic(int width, Vertex goal)
      : width_(width), gx_(static_cast<int>(goal) % width), gy_(static_cast<int>(goal) / width) {}
  double operator()(Vertex v) const {
    const int dx = std::abs(static_cast<int>(v) % width_ - gx_);
    const int dy = std::abs(static_cast<int>(v) / width_ - gy_);
    const int lo = std::min(dx, dy);
    return kResolution * (dx + dy - 2 * lo) + kResolution * std::numbers::sqrt2 * lo;
  }

 private:
  int width_;
  int gx_;
  int gy_;
};

// Stops the search when the goal is taken from the queue, as Boost's documentation does.
struct FoundGoal {};
class GoalVisitor : public boost::default_astar_visitor {
 public:
  explicit GoalVisitor(Vertex goal) : goal_(goal) {}
  void examine_vertex(Vertex u, const BoostGraph&) const {
    if (u == goal_) throw FoundGoal{};
  }

 private:
  Vertex goal_;
};

// The cost Boost finds, or infinity.
double boost_plan(BoostCase& b, Vertex start, Vertex goal) {
  const auto index = boost::get(boost::vertex_index, b.graph);
  try {
    boost::astar_search(
        b.graph, start, OctileHeuristic(b.width, goal),
        boost::predecessor_map(boost::make_iterator_property_map(b.predecessor.begin(), index))
            .distance_map(boost::make_iterator_property_map(b.distance.begin(), index))
            .rank_map(boost::make_iterator_property_map(b.rank.begin(), index))
            .color_map(boost::make_iterator_property_map(b.color.begin(), index))
            .weight_map(boost::get(&EdgeWeight::weight, b.graph))
            .visitor(GoalVisitor(goal)));
  } catch (const FoundGoal&) {
    return b.distance[goal];
  }
  return std::numeric_limits<double>::infinity();
}

Vertex vertex_of(const GridPlanner& p, const Eigen::Vector2d& point) {
  const Eigen::Vector2d q = (point - p.origin()) / p.resolution();
  return static_cast<Vertex>(static_cast<int>(q.y()) * p.width() + static_cast<int>(q.x()));
}

// ---- Benchmarks

std::vector<Case>& cases() {
  static std::vector<Case> all;
  return all;
}

// The Boost graph of one case at a time (they run one after another), built outside the timed loop.
BoostCase& boost_case(const Case& c) {
  static std::unique_ptr<BoostCase> cached;
  if (!cached || cached->name != c.name) {
    cached.reset();
    cached = make_boost_case(c);
  }
  return *cached;
}

void BM_Groundhog(benchmark::State& state, const Case* c) {
  std::int64_t expanded = 0;
  for (auto _ : state) {
    const PlanResult result = c->planner->plan(c->start, c->goal);
    expanded = result.expanded;
    benchmark::DoNotOptimize(result.cost);
  }
  state.counters["expanded"] = static_cast<double>(expanded);
}

void BM_Boost(benchmark::State& state, const Case* c) {
  BoostCase& b = boost_case(*c);
  const Vertex start = vertex_of(*c->planner, c->start);
  const Vertex goal = vertex_of(*c->planner, c->goal);
  const double ours = c->planner->plan(c->start, c->goal).cost;
  const double theirs = boost_plan(b, start, goal);
  if (!(std::abs(ours - theirs) <= 1e-9 * std::max(1.0, theirs))) {
    std::fprintf(stderr, "planner_bench: %s: groundhog cost %.12f, boost cost %.12f\n", c->name.c_str(), ours,
                 theirs);
    std::abort();
  }
  for (auto _ : state) benchmark::DoNotOptimize(boost_plan(b, start, goal));
}

// Fresh: a plan on a planner that already holds the learned cost of `layer` (1 or 2).
void BM_Fresh(benchmark::State& state, const Case* c, int layer) {
  GridPlanner& planner = layer == 1 ? *c->planner_b : *c->planner_c;
  for (auto _ : state) benchmark::DoNotOptimize(planner.plan(c->start, c->goal).cost);
}

// Replan: a planner that keeps its last path when it may (PlannerConfig::reuse_plan) has planned on layer
// 0; V changes to `layer`'s (five cells on the path raised, or one new cell beside it), the learned cost is
// set again and the planner plans. Timed: set_learned_cost and plan. Then, untimed, back to layer 0 and its
// plan. Its cost is checked against the fresh plan's.
void BM_Replan(benchmark::State& state, const Case* c, int layer) {
  GridPlanner& p = *c->reusing;
  p.set_learned_cost(conditioning::layer_cost_map(*c->memory, 0));
  p.plan(c->start, c->goal);
  const double fresh = (layer == 1 ? *c->planner_b : *c->planner_c).plan(c->start, c->goal).cost;
  bool kept = false;
  for (auto _ : state) {
    p.set_learned_cost(conditioning::layer_cost_map(*c->memory, layer));
    const PlanResult result = p.plan(c->start, c->goal);
    state.PauseTiming();
    if (!(std::abs(result.cost - fresh) <= 1e-9 * std::max(1.0, fresh))) {
      std::fprintf(stderr, "planner_bench: %s: replan cost %.12f, fresh cost %.12f\n", c->name.c_str(),
                   result.cost, fresh);
      std::abort();
    }
    kept = result.reused;
    p.set_learned_cost(conditioning::layer_cost_map(*c->memory, 0));
    p.plan(c->start, c->goal);
    state.ResumeTiming();
  }
  state.SetLabel(kept ? "kept" : "searched");
}

// Building the planning grid with the Kobuki's radius and the default margin and resolution.
void BM_BuildDepot(benchmark::State& state) {
  const OccupancyGrid map = io::load_map_server(GROUNDHOG_SOURCE_DIR "/assets/maps/depot.yaml");
  for (auto _ : state) benchmark::DoNotOptimize(GridPlanner(map, 0.18).width());
  state.SetLabel(std::to_string(map.width()) + "x" + std::to_string(map.height()) + " map");
}

void BM_BuildMaze1000(benchmark::State& state) {
  std::mt19937 rng(1);
  OccupancyGrid map = make_maze(1000, rng);
  PlannerConfig config;
  config.resolution = map.resolution();
  for (auto _ : state) benchmark::DoNotOptimize(GridPlanner(map, 0.18, config).width());
}

using bench::median;
using bench::MedianReporter;

int run(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  for (const int size : {250, 1000}) {
    for (const bool maze : {false, true}) cases().push_back(make_case(size, maze));
  }
  const auto configure = [](benchmark::internal::Benchmark* b) {
    b->Unit(benchmark::kMillisecond)->UseRealTime()->Repetitions(kRepetitions)->ReportAggregatesOnly(true);
  };
  for (const Case& c : cases()) {
    configure(benchmark::RegisterBenchmark(("astar/groundhog/" + c.name).c_str(), BM_Groundhog, &c));
    configure(benchmark::RegisterBenchmark(("astar/boost/" + c.name).c_str(), BM_Boost, &c));
  }
  for (const Case& c : cases()) {
    configure(benchmark::RegisterBenchmark(("replan/fresh/" + c.name).c_str(), BM_Fresh, &c, 2));
    configure(benchmark::RegisterBenchmark(("replan/update/" + c.name).c_str(), BM_Replan, &c, 2));
    configure(benchmark::RegisterBenchmark(("replan_on_path/fresh/" + c.name).c_str(), BM_Fresh, &c, 1));
    configure(benchmark::RegisterBenchmark(("replan_on_path/update/" + c.name).c_str(), BM_Replan, &c, 1));
  }
  configure(benchmark::RegisterBenchmark("build/depot", BM_BuildDepot));
  configure(benchmark::RegisterBenchmark("build/maze_1000_inflated", BM_BuildMaze1000));

  MedianReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  std::vector<double> astar;
  std::vector<double> astar_cpu;
  std::vector<double> replan;
  std::vector<double> replan_on_path;
  for (const Case& c : cases()) {
    const double ours = reporter.time("astar/groundhog/" + c.name);
    const double theirs = reporter.time("astar/boost/" + c.name);
    const double fresh = reporter.time("replan/fresh/" + c.name);
    const double update = reporter.time("replan/update/" + c.name);
    const double fresh_on_path = reporter.time("replan_on_path/fresh/" + c.name);
    const double update_on_path = reporter.time("replan_on_path/update/" + c.name);
    std::printf(
        "%-10s groundhog %9.3f ms  boost %9.3f ms  x%.2f   fresh %9.3f ms  replan %9.3f ms  x%.3f"
        "   on the path: fresh %9.3f ms  replan %9.3f ms  x%.3f\n",
        c.name.c_str(), ours, theirs, theirs / ours, fresh, update, update / fresh, fresh_on_path,
        update_on_path, update_on_path / fresh_on_path);
    astar.push_back(theirs / ours);
    astar_cpu.push_back(reporter.cpu_time("astar/boost/" + c.name) /
                        reporter.cpu_time("astar/groundhog/" + c.name));
    replan.push_back(update / fresh);
    replan_on_path.push_back(update_on_path / fresh_on_path);
  }
  for (std::size_t k = 0; k < cases().size(); ++k)
    std::printf("ratio astar_vs_boost_%s %.3f\n", cases()[k].name.c_str(), astar[k]);
  for (std::size_t k = 0; k < cases().size(); ++k)
    std::printf("ratio astar_vs_boost_cpu_%s %.3f\n", cases()[k].name.c_str(), astar_cpu[k]);
  std::printf("ratio astar_vs_boost_cpu %.3f\n", median(astar_cpu));
  std::printf("ratio replan_on_path_vs_fresh %.3f\n", median(replan_on_path));
  std::printf("ratio astar_vs_boost %.3f\n", median(astar));
  std::printf("ratio replan_vs_fresh %.3f\n", median(replan));
  benchmark::Shutdown();
  return 0;
}

}  // namespace
}  // namespace groundhog::planning

int main(int argc, char** argv) { return groundhog::planning::run(argc, argv); }
