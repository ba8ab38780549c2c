#pragma once

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

#include <Eigen/Geometry>

#include <groundhog/conditioning/grid.h>
#include <groundhog/core/config_problem.h>
#include <groundhog/core/occupancy_grid.h>
#include <groundhog/sim/world_config.h>

// What part of the world a V-map shows and how large it comes out, worked out before anything is drawn.
// Header-only, so that a scenario's pictures are checked when it is read, by the same arithmetic, without
// the image library.
namespace groundhog::render {

/// A V-map's plot is at most this many pixels a side: larger pictures are a wrong scale, not a wish.
inline constexpr int kMaxVMapSide = 16384;
/// The automatic scale: the view about kVMapAutoWidth px across, kept within kVMapAutoMinScale ..
/// kVMapAutoMaxScale [px/m].
inline constexpr double kVMapAutoWidth = 1240.0;    // [px]
inline constexpr double kVMapAutoMinScale = 20.0;   // [px/m]: a 0.4 m cell no smaller than 8 px
inline constexpr double kVMapAutoMaxScale = 130.0;  // [px/m]: a 0.4 m cell no larger than 52 px
inline constexpr int kVMapViewPadding = 6;          // [px] around the drawn world, so walls on its edge show

/// The world rectangle drawn [m], its scale [px/m] and the plot's size [px].
struct VMapFrame {
  Eigen::AlignedBox2d view;
  double pixels_per_metre = 0.0;
  double width_px = 0.0;
  double height_px = 0.0;

  /// Why the plot cannot be drawn, or "" when it can.
  std::string problem() const {
    if (width_px >= 1.0 && height_px >= 1.0 && width_px <= kMaxVMapSide && height_px <= kMaxVMapSide)
      return {};
    return "a V-map of " + fixed_text(view.sizes().x(), 2) + " m x " + fixed_text(view.sizes().y(), 2) +
           " m at " + fixed_text(pixels_per_metre, 2) + " px/m would be " + fixed_text(width_px, 0) + " x " +
           fixed_text(height_px, 0) + " px; choose a scale that gives 1 to " + std::to_string(kMaxVMapSide) +
           " px a side";
  }
};

/// The map, walls, obstacles and hazards [m]; empty when there are none.
inline Eigen::AlignedBox2d v_map_static_extent(const sim::WorldConfig* world, const OccupancyGrid* map) {
  Eigen::AlignedBox2d box;  // empty
  if (map != nullptr && map->width() > 0 && map->height() > 0) {
    box.extend(map->origin());
    box.extend(map->origin() + map->size());
  }
  if (world != nullptr) {
    for (const sim::WallSegment& wall : world->walls) box.extend(wall.a).extend(wall.b);
    for (const sim::ConvexObstacle& obstacle : world->obstacles) {
      for (const Eigen::Vector2d& v : obstacle.vertices) box.extend(v);
    }
    for (const sim::HazardConfig& hazard : world->hazards) {
      for (const Eigen::Vector2d& v : hazard.polygon) box.extend(v);
    }
  }
  return box;
}

/// The scale for a scale asked for (0: automatic) and a view width [m] > 0 [px/m].
inline double v_map_scale(double pixels_per_metre, double view_width) {
  if (pixels_per_metre > 0.0) return pixels_per_metre;
  return std::clamp(kVMapAutoWidth / view_width, kVMapAutoMinScale, kVMapAutoMaxScale);
}

/// What render_v_map draws: `view` when given, else the world's static extent (the grid's when that is
/// empty) with a few pixels of room around, at `pixels_per_metre` (0: automatic).
inline VMapFrame v_map_frame(const sim::WorldConfig* world, const OccupancyGrid* map,
                             const conditioning::Grid& grid, double pixels_per_metre,
                             const std::optional<Eigen::AlignedBox2d>& view) {
  if (map == nullptr && world != nullptr && world->map) map = &*world->map;
  VMapFrame frame;
  frame.view = view.value_or(v_map_static_extent(world, map));
  if (frame.view.isEmpty() || frame.view.sizes().minCoeff() <= 0.0) {
    const Eigen::Vector2d size = grid.cell_size() * Eigen::Vector2d(grid.cols(), grid.rows());
    frame.view = Eigen::AlignedBox2d(grid.origin(), grid.origin() + size);
  }
  frame.pixels_per_metre = v_map_scale(pixels_per_metre, frame.view.sizes().x());
  if (!view) {
    const Eigen::Vector2d pad = Eigen::Vector2d::Constant(kVMapViewPadding / frame.pixels_per_metre);
    frame.view = Eigen::AlignedBox2d(frame.view.min() - pad, frame.view.max() + pad);
  }
  frame.width_px = std::ceil(frame.view.sizes().x() * frame.pixels_per_metre - 1e-9);
  frame.height_px = std::ceil(frame.view.sizes().y() * frame.pixels_per_metre - 1e-9);
  return frame;
}

}  // namespace groundhog::render
