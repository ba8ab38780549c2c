#pragma once

#include <optional>
#include <string>
#include <vector>

#include <groundhog/conditioning/grid.h>
#include <groundhog/core/week_time.h>

namespace groundhog::conditioning {

/// One cell's V in a cost map.
struct CostCell {
  CellIndex cell;
  double v = 0.0;  ///< 0 < v <= lambda_present
};

/// The planner's question answered for one moment: V of each cell, the V-map of that moment. Cells not
/// listed have V 0.
struct CostMap {
  Grid grid{{0.0, 0.0}, 0.4, 1, 1};
  std::vector<CostCell> cells;  ///< V > 0 only, row-major
  int hour = 0;                 ///< the hour of the day the map answers for
  /// The weekday it answers for, when the model tells weekdays apart; else the map is every weekday's.
  std::optional<Weekday> weekday;
  /// What the map is, for a picture's subtitle: "V of layer 8 (08:00-09:00, every weekday)".
  std::string what;

  bool empty() const { return cells.empty(); }
};

/// "08:00-09:00": the span of an hour of the day, for what a map is.
std::string hours_text(int hour);
/// "Tue 08:00-09:00", or without a weekday "08:00-09:00, every weekday".
std::string hours_text(int hour, std::optional<Weekday> weekday);

}  // namespace groundhog::conditioning
