// The worlds the benchmarks measure: office_week as shipped, an open floor with a crowd of a chosen size, and
// generated buildings up to 1 km across.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include <groundhog/conditioning/memory.h>
#include <groundhog/mission/weekday_runner.h>
#include <groundhog/scenario/scenario.h>

namespace groundhog::bench {

/// The shipped scenarios scenarios/office_week.yaml and scenarios/gdc_week.yaml (a SLAM map of a real
/// floor), read as the command line reads them.
scenario::Scenario office_week();
scenario::Scenario gdc_week();

/// A drive for DriveLoop: the run's settings, when it starts, and the goals the robot visits in turn from
/// the robot's start pose.
struct DriveTask {
  std::string name;
  mission::RunConfig config;
  double start_time = 0.0;  ///< [s] since midnight of day 0
  std::vector<Eigen::Vector2d> goals;
};

/// office_week from the dock on day `day` at `time_of_day` [s]: at 08:30 through the entrance hall where
/// the replayed zara01 crowd walks, at 12:15 past the lunch crowd's aisle.
DriveTask office_drive(std::int64_t day, double time_of_day);
/// The same from office_week as already read.
DriveTask office_drive(const scenario::Scenario& office, std::int64_t day, double time_of_day);
/// gdc_week from the dock on day `day` at `time_of_day` [s] (by default 12:15, through the north corridor
/// where the lunch crowd walks), to each of its places in turn.
DriveTask gdc_drive(std::int64_t day, double time_of_day = 12.25 * kSecondsPerHour);
/// The same from gdc_week as already read.
DriveTask gdc_drive(const scenario::Scenario& gdc, std::int64_t day, double time_of_day);

/// A free 40 m x 40 m floor crossed by eight crowd flows (four along x, four along y) whose rates put
/// `people` people on it on average, the robot driving between its corners through them. The drive starts
/// an hour after the flows began, when the number present has settled.
DriveTask crowd_floor(int people);
/// The flows' speed, for working out their rates: the mean time a walker takes per metre [s/m].
double crowd_seconds_per_metre();

/// A generated building `side` metres square: rooms 10 m across with walls 0.5 m thick, a 2 m door in the
/// middle of every wall between two rooms, and a block of furniture in each room; the map's cells are
/// 0.5 m. The robot drives between the centres of the four rooms in the lower-left corner, whatever the
/// size, so that what changes with the size is the world and not the errands.
DriveTask generated_building(double side, std::uint64_t seed);

/// A memory over `grid` whose every layer holds `cells_per_layer` cells (or every cell of the grid, if
/// fewer) at random places, with V between 1 and 100 and one entry each.
conditioning::Memory filled_memory(const conditioning::Grid& grid, conditioning::LayerKeying keying,
                                   std::int64_t cells_per_layer, std::uint64_t seed);

/// One event the robot meets in month_memory: where, and which.
struct MonthVisit {
  conditioning::CellIndex cell;
  conditioning::EventType type;
};
/// The cells month_memory's robot meets an event at in each hour of the day, the same every day:
/// `cells_per_hour` of them (or every cell of the grid, if fewer) drawn at random for each hour, each cell
/// with its own event type.
std::vector<std::vector<MonthVisit>> month_visits(const conditioning::Grid& grid, std::int64_t cells_per_hour,
                                                  std::uint64_t seed);
/// A memory after `weekdays` weekdays from a Monday (a month: 20) in which, in every hour of every day, the
/// robot met the hour's `visits`: every visit is one trial of Algorithm 1 at that cell in the hour's layer.
/// With hour keying each layer ends with its hour's cells; with weekday keying each weekday's layer of that
/// hour holds them too, with the states of as many trials as that weekday has had.
conditioning::Memory month_memory(const std::vector<std::vector<MonthVisit>>& visits,
                                  const conditioning::Grid& grid,
                                  const conditioning::ConditioningConfig& config, int weekdays);

}  // namespace groundhog::bench
