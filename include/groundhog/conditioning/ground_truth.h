#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include <groundhog/conditioning/grid.h>
#include <groundhog/core/calendar_window.h>
#include <groundhog/core/week_time.h>

namespace groundhog::conditioning {

/// Where something that hurts the robot is, and when: a calendar object's shape, a polygon (closed) or a
/// path (open) grown by a radius, present while its calendar window is open.
struct HarmRegion {
  std::string name;
  std::vector<Eigen::Vector2d> points;  ///< [m], at least one
  bool closed = true;                   ///< a polygon's area; else the path through the points
  double radius = 0.0;                  ///< [m] grown around the shape
  CalendarWindow window;                ///< when it is there: weeks, days, weekdays, times of day
};

/// The calendar's own truth, as the oracle and the scoring of predictions read it: a cell holds harm in an
/// hour if a region open at some moment of that hour overlaps the cell grown by the robot's radius.
class GroundTruth {
 public:
  GroundTruth(const Grid& grid, std::vector<HarmRegion> regions, double robot_radius);

  const Grid& grid() const { return grid_; }
  const std::vector<HarmRegion>& regions() const { return regions_; }
  /// The cells holding harm at some moment of [from, to) [s since midnight] of calendar day `day` (0-based,
  /// as WeekTime::day), a `weekday`; row-major, each once.
  std::vector<CellIndex> cells(std::int64_t day, Weekday weekday, double from, double to) const;
  /// Those of the hour that holds `when`.
  std::vector<CellIndex> cells_in_hour(const WeekTime& when) const;

 private:
  Grid grid_;
  std::vector<HarmRegion> regions_;
  std::vector<std::vector<std::int64_t>> region_cells_;  // linear indices, sorted, a list per region
};

}  // namespace groundhog::conditioning
