#include <gtest/gtest.h>

#include <groundhog/core/week_time.h>

namespace groundhog {
namespace {

// The calendar counts weekdays only: the day after Friday is Monday.
TEST(WorkCalendar, SkipsTheWeekend) {
  const WorkCalendar calendar(Weekday::kThursday);
  EXPECT_EQ(calendar.at(0.0).weekday, Weekday::kThursday);
  EXPECT_EQ(calendar.at(kSecondsPerDay).weekday, Weekday::kFriday);
  EXPECT_EQ(calendar.at(2 * kSecondsPerDay).weekday, Weekday::kMonday);
  EXPECT_EQ(calendar.at(2 * kSecondsPerDay).day, 2);
}

// Hour and second of the day follow from the time since the start.
TEST(WorkCalendar, GivesTheHourOfTheDay) {
  const WorkCalendar calendar;
  const WeekTime t = calendar.at(kSecondsPerDay + 12 * kSecondsPerHour + 59 * 60 + 59.5);
  EXPECT_EQ(t.day, 1);
  EXPECT_EQ(t.weekday, Weekday::kTuesday);
  EXPECT_EQ(t.hour(), 12);
  EXPECT_DOUBLE_EQ(t.second_of_day, 12 * kSecondsPerHour + 59 * 60 + 59.5);
}

// The absolute hour changes at midnight even when the hour of the day would repeat a day later.
TEST(WeekTime, AbsoluteHourCountsAcrossDays) {
  const WorkCalendar calendar;
  EXPECT_EQ(calendar.at(12 * kSecondsPerHour).absolute_hour(), 12);
  EXPECT_EQ(calendar.at(kSecondsPerDay + 12 * kSecondsPerHour).absolute_hour(), 36);
}

// Weekday names parse in short and long form, in any case, and nothing else.
TEST(Weekday, ParsesNames) {
  EXPECT_EQ(parse_weekday("Tue"), Weekday::kTuesday);
  EXPECT_EQ(parse_weekday("friday"), Weekday::kFriday);
  EXPECT_EQ(parse_weekday("MON"), Weekday::kMonday);
  EXPECT_FALSE(parse_weekday("Sat").has_value());
  EXPECT_EQ(weekday_name(Weekday::kWednesday), "Wed");
}

// A time of day reads as a scenario writes it: minutes alone on the minute, seconds besides off it.
TEST(WeekTime, TimeOfDayTextIsAsTheScenarioWritesIt) {
  EXPECT_EQ(time_of_day_text(9 * 3600.0 + 30 * 60.0), "09:30");
  EXPECT_EQ(time_of_day_text(9 * 3600.0 + 30 * 60.0 + 15.7), "09:30:15");
  EXPECT_EQ(time_of_day_text(0.0), "00:00");
}

}  // namespace
}  // namespace groundhog
