#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include <groundhog/core/occupancy_grid.h>
#include <groundhog/planning/grid_planner.h>
#include <groundhog/planning/world_raster.h>

#include "planner_test_support.h"

namespace groundhog::planning {
namespace {

using test::map_from_rows;

// Cells of a raster that are not free, as (i, j) pairs, row-major.
std::vector<Eigen::Vector2i> blocked_cells(const OccupancyGrid& grid) {
  std::vector<Eigen::Vector2i> result;
  for (int j = 0; j < grid.height(); ++j) {
    for (int i = 0; i < grid.width(); ++i) {
      if (!grid.traversable(i, j)) result.emplace_back(i, j);
    }
  }
  return result;
}

// Whether segment ab meets the closed box [lo, hi] (Liang-Barsky clipping).
bool segment_meets_box(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& lo,
                       const Eigen::Vector2d& hi) {
  double t0 = 0.0;
  double t1 = 1.0;
  const Eigen::Vector2d d = b - a;
  for (int axis = 0; axis < 2; ++axis) {
    if (d[axis] == 0.0) {
      if (a[axis] < lo[axis] || a[axis] > hi[axis]) return false;
      continue;
    }
    double ta = (lo[axis] - a[axis]) / d[axis];
    double tb = (hi[axis] - a[axis]) / d[axis];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  return true;
}

// The area of a convex polygon clipped to a box (Sutherland-Hodgman).
double overlap_area(std::vector<Eigen::Vector2d> polygon, const Eigen::Vector2d& lo,
                    const Eigen::Vector2d& hi) {
  for (int side = 0; side < 4; ++side) {
    const int axis = side % 2;
    const double limit = side < 2 ? lo[axis] : hi[axis];
    const auto inside = [&](const Eigen::Vector2d& p) {
      return side < 2 ? p[axis] >= limit : p[axis] <= limit;
    };
    std::vector<Eigen::Vector2d> clipped;
    for (std::size_t k = 0; k < polygon.size(); ++k) {
      const Eigen::Vector2d& p = polygon[k];
      const Eigen::Vector2d& q = polygon[(k + 1) % polygon.size()];
      if (inside(p)) clipped.push_back(p);
      if (inside(p) != inside(q)) clipped.push_back(p + (q - p) * ((limit - p[axis]) / (q[axis] - p[axis])));
    }
    polygon = std::move(clipped);
    if (polygon.empty()) return 0.0;
  }
  double area = 0.0;
  for (std::size_t k = 0; k < polygon.size(); ++k) {
    const Eigen::Vector2d& p = polygon[k];
    const Eigen::Vector2d& q = polygon[(k + 1) % polygon.size()];
    area += p.x() * q.y() - q.x() * p.y();
  }
  return 0.5 * std::abs(area);
}

// An axis-aligned wall at mid-row marks that row's cells from its first to its last, no more.
TEST(RasterizeStaticWorld, AxisAlignedWall) {
  sim::WorldConfig world;
  world.walls.push_back({{0.25, 0.55}, {0.75, 0.55}});
  const OccupancyGrid grid =
      rasterize_static_world(world, Eigen::AlignedBox2d(Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 1)), 0.1);
  ASSERT_EQ(grid.width(), 10);
  std::vector<Eigen::Vector2i> expected;
  for (int i = 2; i <= 7; ++i) expected.emplace_back(i, 5);
  EXPECT_EQ(blocked_cells(grid), expected);
}

// A slanted wall marks every cell it passes through (a supercover line), checked cell by cell.
TEST(RasterizeStaticWorld, SlantedWallMarksEveryCellItCrosses) {
  const Eigen::AlignedBox2d bounds(Eigen::Vector2d(-0.3, 0.1), Eigen::Vector2d(1.2, 1.4));
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> x(-0.5, 1.4), y(-0.1, 1.6);
  for (int trial = 0; trial < 50; ++trial) {
    sim::WorldConfig world;
    const Eigen::Vector2d a(x(rng), y(rng));
    const Eigen::Vector2d b(x(rng), y(rng));
    world.walls.push_back({a, b});
    const OccupancyGrid grid = rasterize_static_world(world, bounds, 0.1);
    for (int j = 0; j < grid.height(); ++j) {
      for (int i = 0; i < grid.width(); ++i) {
        const Eigen::Vector2d lo = bounds.min() + 0.1 * Eigen::Vector2d(i, j);
        const bool meets = segment_meets_box(a, b, lo, lo + Eigen::Vector2d::Constant(0.1));
        EXPECT_EQ(grid.at(i, j) == Occupancy::kOccupied, meets)
            << "trial " << trial << " cell " << i << ", " << j;
      }
    }
  }
}

// A wall along a cell edge marks the cells on both sides.
TEST(RasterizeStaticWorld, WallOnACellEdgeMarksBothSides) {
  sim::WorldConfig world;
  world.walls.push_back({{0.3, 0.05}, {0.3, 0.15}});
  const OccupancyGrid grid = rasterize_static_world(
      world, Eigen::AlignedBox2d(Eigen::Vector2d(0, 0), Eigen::Vector2d(0.5, 0.2)), 0.1);
  const std::vector<Eigen::Vector2i> expected = {{2, 0}, {3, 0}, {2, 1}, {3, 1}};
  EXPECT_EQ(blocked_cells(grid), expected);
}

// A rectangle obstacle marks exactly the cells it overlaps.
TEST(RasterizeStaticWorld, RectangleObstacle) {
  sim::WorldConfig world;
  world.obstacles.push_back({{{0.22, 0.22}, {0.58, 0.22}, {0.58, 0.38}, {0.22, 0.38}}});
  const OccupancyGrid grid =
      rasterize_static_world(world, Eigen::AlignedBox2d(Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 1)), 0.1);
  std::vector<Eigen::Vector2i> expected;
  for (int j = 2; j <= 3; ++j) {
    for (int i = 2; i <= 5; ++i) expected.emplace_back(i, j);
  }
  EXPECT_EQ(blocked_cells(grid), expected);
}

// A convex obstacle marks every cell whose area it overlaps, and no cell it does not at least touch.
TEST(RasterizeStaticWorld, ConvexObstacleMarksEveryCellItOverlaps) {
  const Eigen::AlignedBox2d bounds(Eigen::Vector2d(0, 0), Eigen::Vector2d(2, 2));
  sim::WorldConfig world;
  const std::vector<Eigen::Vector2d> hexagon = {{0.52, 0.31}, {1.41, 0.47}, {1.73, 1.02},
                                                {1.33, 1.66}, {0.61, 1.52}, {0.27, 0.93}};
  world.obstacles.push_back({hexagon});
  const OccupancyGrid grid = rasterize_static_world(world, bounds, 0.1);
  int marked = 0;
  for (int j = 0; j < grid.height(); ++j) {
    for (int i = 0; i < grid.width(); ++i) {
      const Eigen::Vector2d lo = 0.1 * Eigen::Vector2d(i, j);
      const Eigen::Vector2d hi = lo + Eigen::Vector2d::Constant(0.1);
      const bool is_marked = grid.at(i, j) == Occupancy::kOccupied;
      marked += is_marked ? 1 : 0;
      const Eigen::Vector2d touch = Eigen::Vector2d::Constant(1e-6);
      if (overlap_area(hexagon, lo, hi) > 1e-12) {
        EXPECT_TRUE(is_marked) << i << ", " << j;
      } else if (overlap_area(hexagon, lo - touch, hi + touch) == 0.0) {
        EXPECT_FALSE(is_marked) << i << ", " << j;
      }
    }
  }
  EXPECT_GT(marked, 80);
}

// A 5 cm map resampled to 10 cm: a cell is occupied when any map cell in it is, else unknown when any is.
TEST(RasterizeStaticWorld, ResamplesTheMapToACoarserGrid) {
  sim::WorldConfig world;
  world.map = std::make_shared<const OccupancyGrid>(map_from_rows({"....", "...?", "....", ".#.."}, 0.05));
  const OccupancyGrid grid = rasterize_static_world(
      world, Eigen::AlignedBox2d(Eigen::Vector2d(0, 0), Eigen::Vector2d(0.2, 0.2)), 0.1);
  ASSERT_EQ(grid.width(), 2);
  EXPECT_EQ(grid.at(0, 0), Occupancy::kOccupied);
  EXPECT_EQ(grid.at(1, 0), Occupancy::kFree);
  EXPECT_EQ(grid.at(0, 1), Occupancy::kFree);
  EXPECT_EQ(grid.at(1, 1), Occupancy::kUnknown);
}

// A 10 cm map resampled to 4 cm, offset: each cell takes the worst map cell it overlaps.
TEST(RasterizeStaticWorld, ResamplesTheMapToAFinerGrid) {
  sim::WorldConfig world;
  world.map = std::make_shared<const OccupancyGrid>(
      map_from_rows({"..", "#."}, 0.1));  // occupied over 0..0.1 x 0..0.1
  const OccupancyGrid grid = rasterize_static_world(
      world, Eigen::AlignedBox2d(Eigen::Vector2d(0, 0), Eigen::Vector2d(0.2, 0.2)), 0.04);
  ASSERT_EQ(grid.width(), 5);
  for (int j = 0; j < 5; ++j) {
    for (int i = 0; i < 5; ++i) {
      EXPECT_EQ(grid.at(i, j), i <= 2 && j <= 2 ? Occupancy::kOccupied : Occupancy::kFree) << i << ", " << j;
    }
  }
}

// Beyond a map's edge is unknown; without a map it is free.
TEST(RasterizeStaticWorld, BeyondTheMapIsUnknown) {
  sim::WorldConfig world;
  world.map = std::make_shared<const OccupancyGrid>(map_from_rows({"..", ".."}, 0.1));
  const Eigen::AlignedBox2d bounds(Eigen::Vector2d(-0.15, 0.0), Eigen::Vector2d(0.25, 0.2));
  const OccupancyGrid grid = rasterize_static_world(world, bounds, 0.1);
  ASSERT_EQ(grid.width(), 4);
  EXPECT_EQ(grid.at(0, 0), Occupancy::kUnknown);  // wholly beyond
  EXPECT_EQ(grid.at(1, 0), Occupancy::kUnknown);  // half on the map, half beyond
  EXPECT_EQ(grid.at(2, 0), Occupancy::kFree);
  EXPECT_EQ(grid.at(2, 1), Occupancy::kFree);
  EXPECT_EQ(grid.at(3, 1), Occupancy::kUnknown);
  world.map.reset();
  EXPECT_EQ(rasterize_static_world(world, bounds, 0.1).count(Occupancy::kFree), 8);
}

// A map's unknown cells keep the planner out unless the scenario makes them free floor; beyond the map's
// edge stays unknown whatever it says.
TEST(RasterizeStaticWorld, UnknownSpaceIsFreeOnlyWhenTheWorldSaysSo) {
  sim::WorldConfig world;
  world.map = std::make_shared<const OccupancyGrid>(map_from_rows({"?.", ".#"}, 0.1));
  const Eigen::AlignedBox2d bounds(Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(0.3, 0.2));
  for (const auto& [space, unknown] : {std::pair{sim::UnknownSpace::kSolid, Occupancy::kUnknown},
                                       std::pair{sim::UnknownSpace::kPlannerOnly, Occupancy::kUnknown},
                                       std::pair{sim::UnknownSpace::kFree, Occupancy::kFree}}) {
    world.unknown_space = space;
    const OccupancyGrid grid = rasterize_static_world(world, bounds, 0.1);
    ASSERT_EQ(grid.width(), 3);
    EXPECT_EQ(grid.at(0, 1), unknown);
    EXPECT_EQ(grid.at(1, 0), Occupancy::kOccupied);
    EXPECT_EQ(grid.at(2, 0), Occupancy::kUnknown);  // beyond the map
  }
}

// Boxes, hazards and crowds are what the robot learns about: not drawn.
TEST(RasterizeStaticWorld, LeavesOutBoxesHazardsAndCrowds) {
  sim::WorldConfig world;
  sim::BoxConfig box;
  box.name = "box";
  box.placements.push_back(Pose2(0.5, 0.5, 0.0));
  world.boxes.push_back(box);
  world.hazards.push_back({"hole", {{0.1, 0.1}, {0.4, 0.1}, {0.4, 0.4}, {0.1, 0.4}}, {}});
  const OccupancyGrid grid =
      rasterize_static_world(world, Eigen::AlignedBox2d(Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 1)), 0.1);
  EXPECT_EQ(grid.count(Occupancy::kFree), 100);
}

// The raster of the corridor world plans from the start through the doorway.
TEST(RasterizeStaticWorld, CorridorWorldPlans) {
  sim::WorldConfig world;
  world.walls = {
      {{0.0, 0.0}, {4.0, 0.0}}, {{4.0, 0.0}, {4.0, 3.8}}, {{4.0, 3.8}, {0.0, 3.8}}, {{0.0, 3.8}, {0.0, 0.0}}};
  world.obstacles.push_back({{{0.0, 2.05}, {1.29, 2.05}, {1.29, 2.53}, {0.0, 2.53}}});
  world.obstacles.push_back({{{2.61, 2.05}, {4.0, 2.05}, {4.0, 2.53}, {2.61, 2.53}}});
  const Eigen::AlignedBox2d bounds(Eigen::Vector2d(-0.1, -0.1), Eigen::Vector2d(4.1, 3.9));
  GridPlanner planner(rasterize_static_world(world, bounds, 0.05), 0.18);
  const PlanResult result = planner.plan({1.95, 0.6}, {0.6, 3.2});
  ASSERT_EQ(result.status, PlanStatus::kOk);
  for (const Eigen::Vector2d& p : result.path) {
    if (p.y() > 2.0 && p.y() < 2.6) {
      EXPECT_TRUE(p.x() > 1.29 + 0.18 && p.x() < 2.61 - 0.18);  // through the doorway
    }
  }
}

}  // namespace
}  // namespace groundhog::planning
