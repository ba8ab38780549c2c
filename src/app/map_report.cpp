#include "map_report.h"

#include <cstdio>

#include <groundhog/sim/static_geometry.h>

namespace groundhog::app {
namespace {

std::string percent(std::int64_t part, std::int64_t whole) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f %%",
                whole > 0 ? 100.0 * static_cast<double>(part) / static_cast<double>(whole) : 0.0);
  return text;
}

}  // namespace

std::string describe_map(const sim::WorldConfig& world) {
  const OccupancyGrid& map = *world.map;
  const sim::MapSummary m = sim::summarize_map(map, world.unknown_space == sim::UnknownSpace::kSolid);
  const std::int64_t cells = static_cast<std::int64_t>(map.width()) * map.height();
  // Six digits: a size of 604 px x 0.05 m reads 30.2, not 30.200000000000003.
  const auto n = [](double x) {
    char text[32];
    std::snprintf(text, sizeof text, "%.6g", x);
    return std::string(text);
  };
  return "map: " + std::to_string(map.width()) + " x " + std::to_string(map.height()) + " px of " +
         n(map.resolution()) + " m (" + n(map.size().x()) + " x " + n(map.size().y()) + " m from (" +
         n(map.origin().x()) + ", " + n(map.origin().y()) + ")): " + percent(m.free, cells) + " free, " +
         percent(m.occupied, cells) + " occupied, " + percent(m.unknown, cells) + " unknown, solid as " +
         std::to_string(m.solid_rectangles) + " rectangles";
}

nlohmann::ordered_json map_json(const sim::WorldConfig& world) {
  const OccupancyGrid& map = *world.map;
  const sim::MapSummary m = sim::summarize_map(map, world.unknown_space == sim::UnknownSpace::kSolid);
  return {{"width_px", map.width()},
          {"height_px", map.height()},
          {"resolution_m", map.resolution()},
          {"origin_x", map.origin().x()},
          {"origin_y", map.origin().y()},
          {"free_cells", m.free},
          {"occupied_cells", m.occupied},
          {"unknown_cells", m.unknown},
          {"solid_rectangles", m.solid_rectangles}};
}

}  // namespace groundhog::app
