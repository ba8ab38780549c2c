#pragma once

#include <array>
#include <string>

#include <groundhog/conditioning/event.h>
#include <groundhog/core/config_problem.h>
#include <groundhog/core/pose2.h>
#include <groundhog/core/week_time.h>

namespace groundhog::conditioning {

/// How hour layers are keyed: one per hour of the day shared by all weekdays ("same hour as yesterday"),
/// or one per weekday and hour.
enum class LayerKeying { kHourOfDay, kWeekdayHour };

/// Layers of a keying: 24, or 120 for weekday and hour.
constexpr int layer_count(LayerKeying keying) {
  return keying == LayerKeying::kHourOfDay ? kHoursPerDay : kWeekdayCount * kHoursPerDay;
}
/// The layer holding an hour of a weekday: the hour, or weekday * 24 + hour.
constexpr int layer_index(LayerKeying keying, Weekday weekday, int hour) {
  return keying == LayerKeying::kHourOfDay ? hour : static_cast<int>(weekday) * kHoursPerDay + hour;
}

/// Which pose eq. 4.2 places an event from: the robot's at the once-a-second tick that reads the buffer (the
/// thesis's rule, 5.2: V is located "according to the current position of the robot"), or the robot's when
/// the event was sensed (an improvement the thesis's limitation asks for, 6).
enum class EventPose { kTick, kSensed };

/// The Rescorla-Wagner rule and its storage, with the thesis's values as defaults (4.2-4.6).
struct ConditioningConfig {
  double alpha = 1.0;             ///< salience of the conditioned stimulus (the place and hour), 0..1
  double lambda_present = 100.0;  ///< asymptote of V when the US occurs
  double lambda_absent = 0.0;     ///< asymptote of V when it does not
  /// Learning rate per event type: 0.3 for hits and approaches, 0.4 for danger (4.4).
  std::array<double, kEventTypeCount> beta = {0.3, 0.3, 0.3, 0.3, 0.3, 0.4};
  /// Direction of the event from the robot's heading, per type (Table 4.1) [rad].
  std::array<double, kEventTypeCount> angle = {deg_to_rad(45.0), 0.0, deg_to_rad(-45.0), 0.0, 0.0, 0.0};
  double event_distance = 0.25;  ///< from the robot's centre to the end of the sensor (eq. 4.2) [m]
  double erase_below = 10.0;     ///< a decrease that leaves V below this forgets the cell (V = 0)
  int max_entries_per_type = 2;  ///< the same event type is stored at most this often per cell and hour
  LayerKeying keying = LayerKeying::kHourOfDay;
  EventPose event_pose = EventPose::kTick;

  double beta_of(EventType type) const { return beta[index_of(type)]; }
  double angle_of(EventType type) const { return angle[index_of(type)]; }
};

/// The first thing wrong with the configuration (its rates, asymptotes, angles, storage), or none.
ConfigProblem find_problem(const ConditioningConfig& config);

}  // namespace groundhog::conditioning
