#pragma once

#include <algorithm>
#include <array>
#include <cassert>
#include <cstdint>
#include <vector>

#include <groundhog/core/config_problem.h>
#include <groundhog/core/week_time.h>

namespace groundhog {

/// The last calendar day a run can reach, counted from 1 as run.start.day counts it: run.start.day and
/// run.days are each at most mission::kMaxDays (run_config.cpp asserts that the two agree).
inline constexpr std::int64_t kMaxCalendarDay = 200'000;
/// The last week a run can reach, counted from 1: five weekdays a week, the first week possibly short.
inline constexpr int kMaxCalendarWeek = static_cast<int>(kMaxCalendarDay / kWeekdayCount) + 1;

/// The 0-based week of a calendar day (0-based, as WeekTime::day) falling on `weekday`: week 0 holds day 0,
/// and each Monday starts a week. With only Mon..Fri simulated, day - weekday is 5 k - w0 in week k, w0 the
/// weekday of day 0 (0..4), whose ceiling over five is k.
constexpr std::int64_t week_index(std::int64_t day, Weekday weekday) {
  const std::int64_t since_monday = day - static_cast<std::int64_t>(weekday);  // >= -4 on any calendar
  assert(day >= 0 && since_monday > -kWeekdayCount);
  return (since_monday + kWeekdayCount - 1) / kWeekdayCount;  // the ceiling, as the sum is >= 0
}

/// When a calendar object is present: in some weeks and between two calendar days, on some weekdays, from
/// one time of day to another. Every part defaults to always.
struct CalendarWindow {
  std::array<bool, kWeekdayCount> weekdays = {true, true, true, true, true};  ///< Mon..Fri
  double from = 0.0;           ///< [s] since midnight, inclusive
  double to = kSecondsPerDay;  ///< [s] since midnight, exclusive; from < to
  /// [week numbers, from 1: week 1 holds calendar day 1] the weeks it is open in; empty for every week.
  std::vector<int> weeks;
  std::int64_t first_day = 1;               ///< [calendar day, from 1 as run.start.day] the first, inclusive
  std::int64_t last_day = kMaxCalendarDay;  ///< [calendar day, from 1] the last, inclusive

  /// Whether the window is open at some time of calendar day `day` (0-based, as WeekTime::day), a `weekday`.
  bool on_day(std::int64_t day, Weekday weekday) const {
    if (!weekdays[static_cast<int>(weekday)] || day + 1 < first_day || day + 1 > last_day) return false;
    const std::int64_t week = week_index(day, weekday) + 1;
    return weeks.empty() || std::find(weeks.begin(), weeks.end(), week) != weeks.end();
  }
  /// Whether the window is open at a moment.
  bool active(const WeekTime& time) const {
    return on_day(time.day, time.weekday) && time.second_of_day >= from && time.second_of_day < to;
  }
  /// Whether it is open every day, all day: the default window.
  bool always() const {
    return weeks.empty() && first_day <= 1 && last_day >= kMaxCalendarDay && from <= 0.0 &&
           to >= kSecondsPerDay && std::all_of(weekdays.begin(), weekdays.end(), [](bool on) { return on; });
  }
};

/// The first thing wrong with a window: both ends within the day, from < to; weeks within the calendar and
/// none twice; first_day <= last_day, both within the calendar.
ConfigProblem find_problem(const CalendarWindow& window);

}  // namespace groundhog
