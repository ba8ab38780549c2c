#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <groundhog/core/occupancy_grid.h>

namespace groundhog::io {

/// How map_server turns pixels into occupancy (the `mode` key of its YAML file). A pixel p of an image with
/// maxval M (255 for 8-bit, 65535 for 16-bit) has occupancy (M - p) / M, or p / M with negate.
enum class MapMode {
  kTrinary,  ///< occupancy above occupied_thresh is occupied, below free_thresh free, else unknown
  kScale,    ///< as trinary, but what nav2 grades between the thresholds is occupied where it grades it
             ///< 100 and free where 0, the rest unknown (groundhog has no cost between)
  kRaw,      ///< p scaled to 0..255 is occupancy in percent: >= occupied_thresh * 100 occupied,
             ///< <= free_thresh * 100 free, else (and above 100) unknown; negate does not apply (as nav2)
};

/// A map's cell size [m]: from a millimetre, finer than any scan, to 100 m; beyond, the map's cells are no
/// floor a robot drives on (1e-300 would put the whole map within a point).
inline constexpr double kMinMapResolution = 0.001;
inline constexpr double kMaxMapResolution = 100.0;

struct MapMetadata {
  std::filesystem::path image;                       ///< resolved against the YAML file's folder
  double resolution = 0.05;                          ///< [m] per pixel
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();  ///< [m] the lower-left pixel's corner; yaw must be 0
  bool negate = false;
  double occupied_thresh = 0.65;  ///< occupancy above this is occupied
  double free_thresh = 0.196;     ///< occupancy below this is free
  MapMode mode = MapMode::kTrinary;
};

/// Reads a map_server YAML file and its image (binary or ASCII PGM with '#' comment lines, or PNG).
/// Throws InputError naming the file, line and key for any problem.
/// The image's top row becomes the grid's top row (highest y). As in nav2's map_server, a pixel's p is the
/// mean of its red, green and blue (a grey pixel's three alike) and, in trinary mode, of its alpha too; in
/// scale mode a pixel that is not fully opaque is unknown, and raw mode does not look at alpha.
OccupancyGrid load_map_server(const std::filesystem::path& yaml_path);

/// A map's pixels as nav2's map_server puts them in its OccupancyGrid message, in all three modes: 0 free to
/// 100 occupied, graded between the thresholds in scale mode, -1 unknown (docs/interop.md).
struct MapValues {
  int width = 0;
  int height = 0;
  double resolution = 0.05;                          ///< [m] per pixel
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();  ///< [m] the lower-left pixel's corner
  std::vector<std::int8_t> values;                   ///< row-major from the bottom row, as OccupancyGrid
};
/// Reads a map_server YAML file and its image as nav2 reads them, grey levels kept.
MapValues load_map_values(const std::filesystem::path& yaml_path);

/// Reads only the YAML part.
MapMetadata read_map_metadata(const std::filesystem::path& yaml_path);

/// Turns an image's bytes into occupancy with the given metadata; `source` names the image in messages.
OccupancyGrid decode_map_image(const std::string& bytes, const MapMetadata& metadata,
                               const std::string& source);

}  // namespace groundhog::io
