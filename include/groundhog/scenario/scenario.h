#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <groundhog/conditioning/conditioning_config.h>
#include <groundhog/conditioning/grid.h>
#include <groundhog/core/pose2.h>
#include <groundhog/core/week_time.h>
#include <groundhog/mission/mission_config.h>
#include <groundhog/mission/weekday_runner.h>
#include <groundhog/planning/grid_planner.h>
#include <groundhog/planning/path_follower.h>
#include <groundhog/sim/simulation.h>

namespace groundhog::scenario {

/// When the run starts and how long it lasts.
struct RunConfig {
  Weekday start_weekday = Weekday::kMonday;
  double start_time = 8.0 * kSecondsPerHour;  ///< [s] since midnight of the first day
  /// The first day's index in the simulated calendar, 0-based: a run that continues another's memory can
  /// continue its calendar too, so that crowds and days are those of one longer run.
  std::int64_t first_day = 0;
  int days = 1;            ///< simulated weekdays
  std::uint64_t seed = 1;  ///< every random generator derives from it

  /// The calendar whose day first_day is start_weekday.
  WorkCalendar calendar() const {
    const auto shift = static_cast<int>(first_day % kWeekdayCount);
    return WorkCalendar(
        static_cast<Weekday>((static_cast<int>(start_weekday) + kWeekdayCount - shift) % kWeekdayCount));
  }
  /// When the run starts [s since midnight of day 0].
  double start() const { return WorkCalendar::start_of_day(first_day) + start_time; }
};

/// Which pictures a run draws (docs/pictures.md).
struct PictureConfig {
  bool vmaps_end_of_day = true;     ///< V-maps at the end of each weekday
  std::vector<int> hours;           ///< the hours to draw; empty: every hour that has any V
  double pixels_per_metre = 0.0;    ///< [px/m]; 0 picks a scale that fits the map
  bool learning_curve = true;       ///< days.png at the end of the run
  int time_lapse_day = 0;           ///< 1-based weekday to film as a video; 0 for none
  double time_lapse_period = 60.0;  ///< simulated time between frames [s]
  double time_lapse_fps = 10.0;     ///< frames a second of video
};

/// A scenario file, read and checked: the world, the robot and its sensors, the calendar's objects, the
/// conditioning and the run. docs/scenarios.md documents every key.
struct Scenario {
  std::string name;            ///< the `name` key, or the file's stem
  std::filesystem::path file;  ///< where it was read from
  RunConfig run;
  sim::SimulationConfig sim;
  bool conditioning_enabled = true;
  conditioning::ConditioningConfig conditioning;
  conditioning::Grid grid{{0.0, 0.0}, 0.4, 1, 1};
  std::map<std::string, Pose2> places;  ///< named poses (the dock, errand goals)
  mission::MissionConfig missions;
  planning::PlannerConfig planner;
  planning::FollowerConfig follower;
  bool skip_idle = true;  ///< skip ahead while the robot waits and nothing can reach it
  PictureConfig pictures;
  /// The scenario as read, after the overrides, with file paths made absolute: YAML that load_scenario takes
  /// back to this same scenario (what a run writes as resolved_scenario.yaml).
  std::string resolved;
};

/// The run the scenario describes, as the mission runner takes it.
mission::RunConfig run_config(const Scenario& scenario);

/// An override of one key by its dotted path ("conditioning.enabled=false"), applied before checking.
struct Override {
  std::string path;   ///< "conditioning.beta.hit_left"
  std::string value;  ///< YAML text: "false", "0.5", "[1, 2]"
};
/// Splits "KEY=VALUE"; throws InputError when there is no '=' or the key is empty.
Override parse_override(const std::string& text);

/// Reads a scenario file and everything it refers to (maps, trajectories, relative to the file). Any problem
/// is an InputError "file:line:column: key.path: what is wrong".
Scenario load_scenario(const std::filesystem::path& file, const std::vector<Override>& overrides = {});
/// The same from text; `file` names it in messages and anchors relative paths.
Scenario parse_scenario(const std::string& text, const std::filesystem::path& file,
                        const std::vector<Override>& overrides = {});

}  // namespace groundhog::scenario
