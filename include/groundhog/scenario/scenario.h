#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Geometry>

#include <groundhog/core/config_problem.h>
#include <groundhog/core/pose2.h>
#include <groundhog/mission/run_config.h>

namespace groundhog::scenario {

/// The largest `seed`: a YAML integer goes as far, and so do the seeds given elsewhere (`--seed`, a
/// comparison's `seeds`).
inline constexpr std::int64_t kMaxSeed = INT64_MAX;

/// Which pictures a run draws (docs/pictures.md).
struct PictureConfig {
  bool vmaps_end_of_day = true;   ///< V-maps at the end of each weekday
  std::vector<int> hours;         ///< the hours to draw; empty: every hour that has any V
  double pixels_per_metre = 0.0;  ///< [px/m]; 0 picks a scale that fits the map
  /// The world rectangle the V-maps show [m]; none: the whole map and world.
  std::optional<Eigen::AlignedBox2d> view;
  bool learning_curve = true;       ///< days.png at the end of the run
  int time_lapse_day = 0;           ///< 1-based weekday to film as a video; 0 for none
  double time_lapse_period = 60.0;  ///< simulated time between frames [s]
  double time_lapse_fps = 10.0;     ///< frames a second of video
};

/// Which optional files a run writes (docs/outputs.md).
struct OutputConfig {
  bool trajectory = false;  ///< trajectory.csv: the robot's pose once a simulated second
};

/// The first thing wrong with the pictures of a run of `days` weekdays in `world` with the conditioning
/// `grid`, or none: a V-map too large to draw among them.
ConfigProblem find_problem(const PictureConfig& config, int days, const sim::WorldConfig& world,
                           const conditioning::Grid& grid);

/// A scenario file, read and checked: the run it describes (the world, the robot and its sensors, the
/// calendar's objects, the conditioning, the missions, when and how long), and what only a front end uses.
/// docs/scenarios.md documents every key.
struct Scenario {
  std::string name;                     ///< the `name` key, or the file's stem
  std::filesystem::path file;           ///< where it was read from
  mission::RunConfig run;               ///< what mission::WeekdayRunner takes, as it is
  std::map<std::string, Pose2> places;  ///< named poses (the dock, errand goals)
  PictureConfig pictures;
  OutputConfig outputs;
  /// The scenario as read, after the overrides, with file paths made absolute: YAML that load_scenario takes
  /// back to this same scenario (what a run writes as resolved_scenario.yaml).
  std::string resolved;
};

/// What is wrong with a name that becomes one output folder, `folder` ("the output folder out/<name>"):
/// empty, not UTF-8, other than letters, digits, '_', '-' and '.', "." or "..", longer than 100
/// characters; "" when nothing.
std::string folder_name_problem(const std::string& name,
                                std::string_view folder = "the output folder out/<name>");

/// An override of one key by its dotted path ("conditioning.enabled=false"), applied before checking.
struct Override {
  std::string path;   ///< "conditioning.beta.hit_left"
  std::string value;  ///< YAML text: "false", "0.5", "[1, 2]"

  /// "--set KEY=VALUE", as the user wrote it: every problem the override causes is told at it, and an
  /// InputError's given()->by names it so.
  std::string label() const { return "--set " + path + "=" + value; }
};
/// Splits "KEY=VALUE"; throws InputError when there is no '=' or the key is empty.
Override parse_override(const std::string& text);

/// The largest scenario file [bytes]: a building's worth of walls and errands is far less, and reading
/// takes about a hundred times a file's size in memory and a second or more a megabyte.
inline constexpr std::size_t kMaxScenarioBytes = std::size_t{1} << 20;

/// Reads a scenario file and everything it refers to (maps, trajectories, relative to the file). Any problem
/// is an InputError "file:line:column: key.path: what is wrong".
Scenario load_scenario(const std::filesystem::path& file, const std::vector<Override>& overrides = {});
/// The same from text; `file` names it in messages and anchors relative paths.
Scenario parse_scenario(const std::string& text, const std::filesystem::path& file,
                        const std::vector<Override>& overrides = {});

}  // namespace groundhog::scenario
