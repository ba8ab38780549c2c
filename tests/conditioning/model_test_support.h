#pragma once

#include <cstdint>
#include <vector>

#include <groundhog/conditioning/update.h>
#include <groundhog/core/week_time.h>

namespace groundhog::conditioning::testing {

/// Keeps every update a model or unit reports.
class RecordingListener : public UpdateListener {
 public:
  void on_update(const Update& update) override { updates.push_back(update); }
  std::vector<Update> updates;
};

/// A weekday of the first week (its day the weekday's index), at an hour and seconds.
inline WeekTime at(Weekday day, int hour, double seconds = 0.0) {
  return {static_cast<int>(day), day, hour * kSecondsPerHour + seconds};
}

/// Day `day` of the calendar (day 0 a Monday), at an hour and seconds.
inline WeekTime on_day(std::int64_t day, int hour, double seconds = 0.0) {
  return {day, static_cast<Weekday>(day % kWeekdayCount), hour * kSecondsPerHour + seconds};
}

}  // namespace groundhog::conditioning::testing
