#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace groundhog {

/// The robot works Monday to Friday; weekends are not simulated.
enum class Weekday : std::uint8_t { kMonday, kTuesday, kWednesday, kThursday, kFriday };

inline constexpr int kWeekdayCount = 5;
inline constexpr int kHoursPerDay = 24;
inline constexpr double kSecondsPerDay = 86400.0;
inline constexpr double kSecondsPerHour = 3600.0;

/// "Mon" .. "Fri".
std::string_view weekday_name(Weekday day);
/// Accepts "Mon" .. "Fri" and the full English names, in any case.
std::optional<Weekday> parse_weekday(std::string_view text);
/// A time of day as a scenario writes it: "09:30", or "09:30:15" off the minute [s since midnight, whole
/// seconds shown].
std::string time_of_day_text(double second_of_day);

/// A moment on the working calendar.
struct WeekTime {
  std::int64_t day = 0;  ///< 0-based index of the simulated weekday
  Weekday weekday = Weekday::kMonday;
  double second_of_day = 0.0;  ///< [s] since midnight, in [0, 86400)

  int hour() const { return static_cast<int>(second_of_day / kSecondsPerHour); }
  /// Hours since midnight of day 0; differs whenever the hour of the day changes, across days too.
  std::int64_t absolute_hour() const { return day * kHoursPerDay + hour(); }
  /// Seconds since midnight of day 0 [s].
  double absolute_seconds() const { return static_cast<double>(day) * kSecondsPerDay + second_of_day; }
};

/// The simulated calendar: weekdays back to back, each 24 h long, starting at midnight of day 0.
class WorkCalendar {
 public:
  explicit WorkCalendar(Weekday first_day = Weekday::kMonday) : first_day_(first_day) {}

  Weekday first_day() const { return first_day_; }
  /// The moment t [s] after midnight of day 0 (t >= 0).
  WeekTime at(double t) const;
  /// Time [s] since midnight of day 0 at which simulated weekday `day` starts.
  static double start_of_day(std::int64_t day) { return static_cast<double>(day) * kSecondsPerDay; }

 private:
  Weekday first_day_;
};

}  // namespace groundhog
