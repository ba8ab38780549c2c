#pragma once

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

#include <groundhog/core/calendar_window.h>
#include <groundhog/core/config_problem.h>

namespace groundhog::sim {

/// A flow expects at most this many arrivals in one day's window, on any weekday.
inline constexpr double kMaxArrivalsPerWindow = 500'000.0;
/// Nobody walks slower than this [m/s], whatever the spread: a walker must reach the route's end.
inline constexpr double kMinWalkingSpeed = 0.1;
/// Nobody walks or runs faster than this [m/s]: it bounds how far a person moves in a step.
inline constexpr double kMaxPersonSpeed = 10.0;
/// A flow's speeds are clamped to the mean +- this many standard deviations.
inline constexpr double kSpeedClampSpreads = 2.0;

/// People walking along a route while a calendar window is open.
struct CrowdFlowConfig {
  std::string name;                    ///< for people reading outputs; may be empty
  std::vector<Eigen::Vector2d> route;  ///< [m] polyline in the world frame, at least two points
  CalendarWindow window;
  /// Mean arrivals at the route's start (a Poisson process) on each weekday, Mon..Fri [1/s]; 0 for none.
  std::array<double, kWeekdayCount> spawn_rate = {0.1, 0.1, 0.1, 0.1, 0.1};
  double speed_mean = 1.15;     ///< walking speed [m/s] (median of the zara01 recording)
  double speed_spread = 0.15;   ///< standard deviation of the speed [m/s]; speeds stay within mean +- 2 sd
  double lateral_spread = 0.2;  ///< people walk up to this far left or right of the route [m]
  double radius = 0.25;         ///< [m]: people are discs about 0.5 m across
};

/// The first thing wrong with a flow (its route, window, rate, speeds), or none.
ConfigProblem find_problem(const CrowdFlowConfig& config);

/// When a flow's people come: its window, closed on the weekdays whose rate is 0.
inline CalendarWindow arrival_window(const CrowdFlowConfig& flow) {
  CalendarWindow window = flow.window;
  for (int d = 0; d < kWeekdayCount; ++d) window.weekdays[d] = window.weekdays[d] && flow.spawn_rate[d] > 0.0;
  return window;
}

/// A recorded pedestrian: samples at increasing times, in the recording's own frame.
struct PedestrianTrack {
  int id = 0;
  std::vector<double> t;           ///< [s] since the start of the recording
  std::vector<Eigen::Vector2d> p;  ///< [m] in the recording's frame
};

/// Length of one play-through of a recording [s]: its last sample plus the median time between samples.
double recording_duration(const std::vector<PedestrianTrack>& tracks);

/// A real crowd replayed into the world: the recording rotated, scaled and moved into place, played from
/// the window's opening each day it is open, looped while the window lasts.
struct CrowdReplayConfig {
  std::string name;  ///< for people reading outputs; may be empty
  std::vector<PedestrianTrack> tracks;
  Eigen::Vector2d offset = Eigen::Vector2d::Zero();  ///< where the recording's origin lands [m]
  double rotation = 0.0;                             ///< [rad], applied before the offset
  double scale = 1.0;                                ///< applied before the rotation
  CalendarWindow window;
  /// People outside this world rectangle [m] are left out (a recording rarely fits a map's walls).
  Eigen::Vector2d region_min = Eigen::Vector2d::Constant(-1e9);
  Eigen::Vector2d region_max = Eigen::Vector2d::Constant(1e9);
  double radius = 0.25;  ///< [m]
};

/// The first thing wrong with a replay (its tracks, placement, window), or none.
ConfigProblem find_problem(const CrowdReplayConfig& config);

}  // namespace groundhog::sim
