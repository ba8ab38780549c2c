#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include <groundhog/sim/world_config.h>

namespace groundhog::app {

/// One line on a world's map (`world` has one), what a user checks first on a new one: "map: 384 x 384 px of
/// 0.05 m (19.2 x 19.2 m from (-10, -10)): 62.0 % free, 9.4 % occupied, 28.6 % unknown, solid as 412
/// rectangles"; the rectangles are those of its unknown space's setting.
std::string describe_map(const sim::WorldConfig& world);

/// The same for summary.json: size, resolution, origin, cells by kind, solid rectangles.
nlohmann::ordered_json map_json(const sim::WorldConfig& world);

}  // namespace groundhog::app
