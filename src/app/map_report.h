#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include <groundhog/core/occupancy_grid.h>

namespace groundhog::app {

/// One line on a scenario's map, what a user checks first on a new one: "map: 384 x 384 px of 0.05 m
/// (19.2 x 19.2 m from (-10, -10)): 62.0 % free, 9.4 % occupied, 28.6 % unknown, solid as 412 rectangles".
std::string describe_map(const OccupancyGrid& map);

/// The same for summary.json: size, resolution, origin, cells by kind, solid rectangles.
nlohmann::ordered_json map_json(const OccupancyGrid& map);

}  // namespace groundhog::app
