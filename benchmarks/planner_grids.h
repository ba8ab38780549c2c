// The planner benchmarks' grids: 8-connected weighted grids of 0.1 m cells, open or maze-like, with learned
// cost on one 0.4 m cell in five. planner_bench and planner_ab plan on them.
#pragma once

#include <cmath>
#include <cstdint>
#include <memory>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include <groundhog/conditioning/memory.h>
#include <groundhog/conditioning/rescorla_wagner_model.h>
#include <groundhog/core/occupancy_grid.h>
#include <groundhog/planning/grid_planner.h>

namespace groundhog::bench {

inline constexpr double kGridResolution = 0.1;  // [m], the planner's default
inline constexpr double kMemoryCell = 0.4;      // [m], the thesis's conditioning cell
inline constexpr int kMazePitch = 4;            // maze corridors 3 cells wide between walls 1 cell thick

// A maze by randomised depth-first search on a lattice of kMazePitch cells, then a tenth of the remaining
// inner walls knocked through so that there are loops and the shortest way is not the only way.
inline OccupancyGrid make_maze(int size, std::mt19937& rng) {
  const int n = (size - 1) / kMazePitch;  // lattice cells a side
  std::vector<Occupancy> cells(static_cast<std::size_t>(size) * size, Occupancy::kOccupied);
  const auto open = [&](int i, int j) { cells[static_cast<std::size_t>(j) * size + i] = Occupancy::kFree; };
  const auto open_room = [&](int x, int y) {
    for (int j = 1; j < kMazePitch; ++j) {
      for (int i = 1; i < kMazePitch; ++i) open(kMazePitch * x + i, kMazePitch * y + j);
    }
  };
  // The wall between lattice cell (x, y) and its neighbour in direction d (0 +x, 1 +y).
  const auto open_wall = [&](int x, int y, int d) {
    for (int k = 1; k < kMazePitch; ++k) {
      if (d == 0)
        open(kMazePitch * (x + 1), kMazePitch * y + k);
      else
        open(kMazePitch * x + k, kMazePitch * (y + 1));
    }
  };
  std::vector<std::uint8_t> seen(static_cast<std::size_t>(n) * n, 0);
  std::vector<std::pair<int, int>> stack = {{0, 0}};
  seen[0] = 1;
  open_room(0, 0);
  constexpr int kDx[4] = {1, -1, 0, 0};
  constexpr int kDy[4] = {0, 0, 1, -1};
  while (!stack.empty()) {
    const auto [x, y] = stack.back();
    int choices[4];
    int count = 0;
    for (int d = 0; d < 4; ++d) {
      const int nx = x + kDx[d];
      const int ny = y + kDy[d];
      if (nx >= 0 && ny >= 0 && nx < n && ny < n && seen[static_cast<std::size_t>(ny) * n + nx] == 0)
        choices[count++] = d;
    }
    if (count == 0) {
      stack.pop_back();
      continue;
    }
    const int d = choices[rng() % static_cast<unsigned>(count)];
    const int nx = x + kDx[d];
    const int ny = y + kDy[d];
    if (d == 0 || d == 2)
      open_wall(x, y, d == 0 ? 0 : 1);
    else
      open_wall(nx, ny, d == 1 ? 0 : 1);
    seen[static_cast<std::size_t>(ny) * n + nx] = 1;
    open_room(nx, ny);
    stack.emplace_back(nx, ny);
  }
  for (int y = 0; y < n; ++y) {
    for (int x = 0; x < n; ++x) {
      if (x + 1 < n && rng() % 10 == 0) open_wall(x, y, 0);
      if (y + 1 < n && rng() % 10 == 0) open_wall(x, y, 1);
    }
  }
  return OccupancyGrid(size, size, kGridResolution, Eigen::Vector2d::Zero(), std::move(cells));
}

inline OccupancyGrid make_open(int size) {
  return OccupancyGrid(size, size, kGridResolution, Eigen::Vector2d::Zero(),
                       std::vector<Occupancy>(static_cast<std::size_t>(size) * size, Occupancy::kFree));
}

// The planner's settings on these grids: their resolution, and with a robot of radius 0 no margin, so that
// the planning grid is the map, cell for cell.
inline planning::PlannerConfig planner_config() {
  planning::PlannerConfig config;
  config.resolution = kGridResolution;
  config.inflation_margin = 0.0;
  return config;
}

// One grid of the benchmarks and its learned cost: V on one memory cell in five, the same V in layers 0
// and 1 of `memory`, from the seed the grid's size and kind make. start and goal are two far corners' free
// cells [m].
struct PlannerGrid {
  std::string name;  // "open_250", "maze_1000" ...
  OccupancyGrid map;
  std::unique_ptr<conditioning::Memory> memory;
  Eigen::Vector2d start;
  Eigen::Vector2d goal;
};

inline PlannerGrid make_planner_grid(int size, bool maze) {
  std::mt19937 rng(static_cast<std::uint32_t>(1000 * size + (maze ? 1 : 0)));
  PlannerGrid c{std::string(maze ? "maze_" : "open_") + std::to_string(size),
                maze ? make_maze(size, rng) : make_open(size),
                nullptr,
                {},
                {}};
  const auto cols = static_cast<std::int32_t>(std::ceil(size * kGridResolution / kMemoryCell));
  c.memory = std::make_unique<conditioning::Memory>(conditioning::Grid({0.0, 0.0}, kMemoryCell, cols, cols),
                                                    conditioning::LayerKeying::kHourOfDay);
  std::uniform_real_distribution<double> v(1.0, 100.0);
  for (std::int32_t y = 0; y < cols; ++y) {
    for (std::int32_t x = 0; x < cols; ++x) {
      if (rng() % 5 == 0) {
        const double value = v(rng);
        c.memory->store(0, {x, y}, conditioning::CellState(value));
        c.memory->store(1, {x, y}, conditioning::CellState(value));
      }
    }
  }
  const int far = maze ? kMazePitch * ((size - 1) / kMazePitch - 1) + 2 : size - 3;
  c.start = kGridResolution * Eigen::Vector2d(2.5, 2.5);
  c.goal = kGridResolution * Eigen::Vector2d(far + 0.5, far + 0.5);
  return c;
}

}  // namespace groundhog::bench
