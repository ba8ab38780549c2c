#include <array>
#include <cassert>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <string>

#include <groundhog/core/week_time.h>

namespace groundhog {
namespace {

constexpr std::array<std::string_view, kWeekdayCount> kShortNames = {"Mon", "Tue", "Wed", "Thu", "Fri"};
constexpr std::array<std::string_view, kWeekdayCount> kLongNames = {"monday", "tuesday", "wednesday",
                                                                    "thursday", "friday"};

std::string lower(std::string_view text) {
  std::string out(text);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

}  // namespace

std::string_view weekday_name(Weekday day) { return kShortNames[static_cast<int>(day)]; }

std::string time_of_day_text(double second_of_day) {
  const auto s = static_cast<int>(std::floor(second_of_day));
  char text[16];
  if (s % 60 == 0)
    std::snprintf(text, sizeof text, "%02d:%02d", s / 3600, s / 60 % 60);
  else
    std::snprintf(text, sizeof text, "%02d:%02d:%02d", s / 3600, s / 60 % 60, s % 60);
  return text;
}

std::optional<Weekday> parse_weekday(std::string_view text) {
  const std::string key = lower(text);
  for (int i = 0; i < kWeekdayCount; ++i) {
    if (key == lower(kShortNames[i]) || key == kLongNames[i]) return static_cast<Weekday>(i);
  }
  return std::nullopt;
}

WeekTime WorkCalendar::at(double t) const {
  assert(t >= 0.0 && std::isfinite(t));
  WeekTime out;
  out.day = static_cast<std::int64_t>(std::floor(t / kSecondsPerDay));
  out.second_of_day = t - static_cast<double>(out.day) * kSecondsPerDay;
  // Guard the rounding at the very end of a day.
  if (out.second_of_day >= kSecondsPerDay) {
    out.day += 1;
    out.second_of_day = 0.0;
  }
  out.weekday = static_cast<Weekday>((static_cast<int>(first_day_) + out.day) % kWeekdayCount);
  return out;
}

}  // namespace groundhog
