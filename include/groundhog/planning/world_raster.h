#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <groundhog/core/occupancy_grid.h>
#include <groundhog/sim/world_config.h>

namespace groundhog::planning {

/// What the path planner knows of the world: the map, the walls and the fixed furniture, drawn into one
/// occupancy grid covering `bounds` at `resolution` [m]. Cells a wall passes through or touches (a
/// supercover line) and cells an obstacle overlaps are occupied; with a map, a cell is occupied when any map
/// cell it overlaps is, else unknown when any is unknown or it reaches beyond the map, else free. Without a
/// map everything else is free. Boxes, hazards and crowds are not drawn: they are what the robot learns
/// about.
OccupancyGrid rasterize_static_world(const sim::WorldConfig& world, const Eigen::AlignedBox2d& bounds,
                                     double resolution);

}  // namespace groundhog::planning
