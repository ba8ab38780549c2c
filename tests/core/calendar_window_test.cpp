#include <gtest/gtest.h>

#include <groundhog/core/calendar_window.h>

namespace groundhog {
namespace {

// A calendar starting on a Wednesday: days 0..2 (Wed..Fri) are week 0, the Monday after (day 3) starts
// week 1, and day 8 (the second Monday after) week 2.
TEST(CalendarWeeks, AWeekStartsEachMondayWhateverTheFirstDay) {
  const WorkCalendar calendar(Weekday::kWednesday);
  const auto week = [&](std::int64_t day) {
    const WeekTime t = calendar.at(WorkCalendar::start_of_day(day));
    return week_index(t.day, t.weekday);
  };
  EXPECT_EQ(week(0), 0);
  EXPECT_EQ(week(2), 0);
  EXPECT_EQ(week(3), 1);
  EXPECT_EQ(week(7), 1);
  EXPECT_EQ(week(8), 2);
}

// For every first weekday, the week changes exactly at each Monday and never otherwise.
TEST(CalendarWeeks, WeeksChangeOnMondaysOnly) {
  for (int first = 0; first < kWeekdayCount; ++first) {
    const WorkCalendar calendar(static_cast<Weekday>(first));
    std::int64_t previous = 0;
    for (std::int64_t day = 0; day < 40; ++day) {
      const WeekTime t = calendar.at(WorkCalendar::start_of_day(day));
      const std::int64_t week = week_index(t.day, t.weekday);
      EXPECT_EQ(week, previous + (day > 0 && t.weekday == Weekday::kMonday ? 1 : 0)) << first << " " << day;
      previous = week;
    }
  }
}

// A window of weeks [1, 2] on a calendar starting on a Wednesday: open on days 0..7 (1-based 1..8), shut
// from the third week's Monday.
TEST(CalendarWindow, OpenInItsWeeksOnly) {
  CalendarWindow window;
  window.weeks = {1, 2};
  const WorkCalendar calendar(Weekday::kWednesday);
  const auto open = [&](std::int64_t day) {
    return window.active(calendar.at(WorkCalendar::start_of_day(day) + 3600.0));
  };
  EXPECT_TRUE(open(0));
  EXPECT_TRUE(open(7));
  EXPECT_FALSE(open(8));
  EXPECT_FALSE(open(20));
}

// first_day and last_day count calendar days from 1, both inclusive.
TEST(CalendarWindow, OpenFromItsFirstToItsLastDay) {
  CalendarWindow window;
  window.first_day = 3;
  window.last_day = 4;
  const WorkCalendar calendar;
  const auto open = [&](std::int64_t day) {
    return window.on_day(day, calendar.at(WorkCalendar::start_of_day(day)).weekday);
  };
  EXPECT_FALSE(open(1));
  EXPECT_TRUE(open(2));
  EXPECT_TRUE(open(3));
  EXPECT_FALSE(open(4));
}

// Date ranges and weekdays both hold: weeks [2] on Tuesdays is the second week's Tuesday alone.
TEST(CalendarWindow, WeeksAndWeekdaysTogether) {
  CalendarWindow window;
  window.weeks = {2};
  window.weekdays = {false, true, false, false, false};
  EXPECT_FALSE(window.on_day(1, Weekday::kTuesday));
  EXPECT_TRUE(window.on_day(6, Weekday::kTuesday));
  EXPECT_FALSE(window.on_day(7, Weekday::kWednesday));
}

// The default window is always open; any date range makes it not.
TEST(CalendarWindow, DefaultIsAlways) {
  CalendarWindow window;
  EXPECT_TRUE(window.always());
  EXPECT_FALSE(find_problem(window));
  window.last_day = 10;
  EXPECT_FALSE(window.always());
}

// Weeks within the calendar and none twice; first_day <= last_day, both within the calendar.
TEST(CalendarWindow, RefusesBadDateRanges) {
  CalendarWindow zero_week;
  zero_week.weeks = {0};
  EXPECT_EQ(find_problem(zero_week).key, "weeks[0]");
  CalendarWindow twice;
  twice.weeks = {2, 3, 2};
  EXPECT_EQ(find_problem(twice).key, "weeks[2]");
  EXPECT_EQ(find_problem(twice).what, "week 2 is given twice");
  CalendarWindow far;
  far.weeks = {kMaxCalendarWeek + 1};
  EXPECT_TRUE(find_problem(far));
  CalendarWindow backwards;
  backwards.first_day = 5;
  backwards.last_day = 4;
  EXPECT_EQ(find_problem(backwards).key, "last_day");
  CalendarWindow day_zero;
  day_zero.first_day = 0;
  EXPECT_EQ(find_problem(day_zero).key, "first_day");
  CalendarWindow beyond;
  beyond.last_day = kMaxCalendarDay + 1;
  EXPECT_EQ(find_problem(beyond).key, "last_day");
}

}  // namespace
}  // namespace groundhog
