#pragma once

#include <array>

#include <groundhog/core/config_problem.h>
#include <groundhog/core/week_time.h>

namespace groundhog::sim {

/// When a calendar object is present: on some weekdays, from one time of day to another.
struct CalendarWindow {
  std::array<bool, kWeekdayCount> weekdays = {true, true, true, true, true};  ///< Mon..Fri
  double from = 0.0;           ///< [s] since midnight, inclusive
  double to = kSecondsPerDay;  ///< [s] since midnight, exclusive; from < to

  bool on(Weekday day) const { return weekdays[static_cast<int>(day)]; }
  /// Whether the window is open at a moment.
  bool active(const WeekTime& time) const {
    return on(time.weekday) && time.second_of_day >= from && time.second_of_day < to;
  }
};

/// The first thing wrong with a window: both ends within the day, from < to.
ConfigProblem find_problem(const CalendarWindow& window);

}  // namespace groundhog::sim
