#include "export_command.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include <groundhog/core/input_error.h>
#include <groundhog/io/atomic_file.h>
#include <groundhog/io/text_format.h>
#include <groundhog/render/png.h>
#include <groundhog/scenario/scenario.h>

#include "render_command.h"

namespace groundhog::app {
namespace {

namespace fs = std::filesystem;

// The masks' raster: the map's pixels, or the memory's grid's cells without a map.
struct MaskGeometry {
  int width = 0;
  int height = 0;
  double resolution = 0.0;  ///< [m]
  Eigen::Vector2d origin;   ///< [m] the lower-left pixel's corner
};

MaskGeometry geometry_of(const scenario::Scenario& s) {
  if (const auto& map = s.run.sim.world.map)
    return {map->width(), map->height(), map->resolution(), map->origin()};
  const conditioning::Grid& g = s.run.grid;
  return {g.cols(), g.rows(), g.cell_size(), g.origin()};
}

// The mask's value of V, the costmap value nav2 reads back: 0..100, V at or above the ceiling 100 (lethal).
int mask_value(double v, double ceiling) {
  return static_cast<int>(std::lround(std::min(v, ceiling) / ceiling * 100.0));
}

// The grey level that nav2's map_server reads as `value` in mode scale with free_thresh 0 and
// occupied_thresh 1: occupancy (255 - p) / 255, times 100, rounded. The round trip is exact: the level is
// within half a level of 255 (100 - value) / 100, 0.2 % of occupancy, less than half of one value.
std::uint8_t grey_level(int value) {
  return static_cast<std::uint8_t>(std::lround(255.0 * (100 - value) / 100.0));
}

render::Image mask_image(const conditioning::CostMap& map, const MaskGeometry& m, double ceiling) {
  const conditioning::Grid& g = map.grid;
  std::vector<double> v(static_cast<std::size_t>(g.cols()) * g.rows(), 0.0);
  for (const conditioning::CostCell& cell : map.cells)
    v[static_cast<std::size_t>(g.linear(cell.cell))] = cell.v;
  render::Image image(m.width, m.height, render::Bgr{255, 255, 255});
  for (int row = 0; row < m.height; ++row) {
    // Image rows from the top: the top row is the map's highest.
    const double y = m.origin.y() + (m.height - 1 - row + 0.5) * m.resolution;
    for (int column = 0; column < m.width; ++column) {
      const double x = m.origin.x() + (column + 0.5) * m.resolution;
      const auto cell = g.cell_of({x, y});
      const int value = cell ? mask_value(v[static_cast<std::size_t>(g.linear(*cell))], ceiling) : 0;
      const std::uint8_t level = grey_level(value);
      std::uint8_t* px = &image.bgr[(static_cast<std::size_t>(row) * m.width + column) * 3];
      px[0] = px[1] = px[2] = level;  // map_server takes the mean of the channels
    }
  }
  return image;
}

std::string mask_yaml(const std::string& image, const MaskGeometry& m) {
  std::string yaml = "image: " + image + "\nmode: scale\nresolution: " + io::format_number(m.resolution) +
                     "\norigin: [" + io::format_number(m.origin.x()) + ", " + io::format_number(m.origin.y());
  yaml += ", 0.0]\nnegate: 0\noccupied_thresh: 1.0\nfree_thresh: 0.0\n";
  return yaml;
}

}  // namespace

int export_memory(const ExportOptions& options) {
  if (options.format != "nav2") throw InputError("--format " + options.format + ": the formats are: nav2");
  if (!(options.ceiling > 0.0 && options.ceiling <= 100.0))
    throw InputError("--ceiling: must be in (0, 100], not " + io::format_number(options.ceiling));
  const scenario::Scenario s = scenario::load_scenario(options.scenario);
  const std::unique_ptr<conditioning::LearningModel> model = load_any_memory(options.memory, s.run);
  const bool by_weekday = model->cost_map(WeekTime{}).weekday.has_value();
  std::vector<Weekday> weekdays = {Weekday::kMonday};
  if (options.weekday) {
    const auto w = parse_weekday(*options.weekday);
    if (!w) throw InputError("--weekday " + *options.weekday + ": a weekday is Mon, Tue, Wed, Thu or Fri");
    if (!by_weekday)
      throw InputError("--weekday " + *options.weekday + ": " + options.memory +
                       " keys its maps by the hour alone: give no weekday");
    weekdays = {*w};
  } else if (by_weekday) {
    weekdays.clear();
    for (int d = 0; d < kWeekdayCount; ++d) weekdays.push_back(static_cast<Weekday>(d));
  }
  std::vector<int> hours = options.hours;
  if (hours.empty())
    for (int h = 0; h < kHoursPerDay; ++h) hours.push_back(h);
  std::sort(hours.begin(), hours.end());
  hours.erase(std::unique(hours.begin(), hours.end()), hours.end());
  const MaskGeometry geometry = geometry_of(s);

  std::error_code error;
  fs::create_directories(options.out, error);
  if (error) throw InputError("--out " + options.out + ": cannot create the folder: " + error.message());
  // Nothing is written before this point.
  std::string index = "# nav2 costmap filter masks of " + options.memory + " over " + s.name +
                      " (docs/interop.md): one a " + (by_weekday ? "weekday and hour" : "hour") + "\n";
  index += "memory: " + fs::absolute(options.memory).lexically_normal().string() + "\n";
  index += "scenario: " + s.file.string() + "\nceiling: " + io::format_number(options.ceiling) + "\nmasks:\n";
  for (Weekday weekday : weekdays) {
    for (int hour : hours) {
      const conditioning::CostMap map = model->cost_map({options.day - 1, weekday, hour * kSecondsPerHour});
      char stem[32];
      if (by_weekday)
        std::snprintf(stem, sizeof stem, "mask_%s_h%02d", std::string(weekday_name(weekday)).c_str(), hour);
      else
        std::snprintf(stem, sizeof stem, "mask_h%02d", hour);
      const std::string png = std::string(stem) + ".png";
      const std::string yaml = std::string(stem) + ".yaml";
      io::write_file_atomically(fs::path(options.out) / png,
                                render::encode_png(mask_image(map, geometry, options.ceiling)));
      io::write_file_atomically(fs::path(options.out) / yaml, mask_yaml(png, geometry));
      index += "  - {hour: " + std::to_string(hour);
      if (by_weekday) index += ", weekday: " + std::string(weekday_name(weekday));
      index += ", from: \"" + std::string(hour < 10 ? "0" : "") + std::to_string(hour) +
               ":00\", yaml: " + yaml + "}\n";
    }
  }
  io::write_file_atomically(fs::path(options.out) / "masks.yaml", index);
  std::printf("%zu masks in %s (masks.yaml lists them)\n", weekdays.size() * hours.size(),
              options.out.c_str());
  return 0;
}

}  // namespace groundhog::app
