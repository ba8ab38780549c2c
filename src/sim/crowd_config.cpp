#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <string>
#include <vector>

#include <groundhog/sim/crowd_config.h>

namespace groundhog::sim {
namespace {

std::string find_window_problem(const CalendarWindow& window) {
  if (!(std::isfinite(window.from) && std::isfinite(window.to) && window.from >= 0.0 &&
        window.to <= kSecondsPerDay && window.from < window.to))
    return "window: from and to must satisfy 0 <= from < to <= 86400";
  return {};
}

// The median time between consecutive samples of a track, over all tracks; 0 when no track has two.
double median_sample_spacing(const std::vector<PedestrianTrack>& tracks) {
  std::vector<double> spacing;
  for (const PedestrianTrack& track : tracks) {
    for (std::size_t i = 1; i < track.t.size(); ++i) spacing.push_back(track.t[i] - track.t[i - 1]);
  }
  if (spacing.empty()) return 0.0;
  const auto middle = spacing.begin() + static_cast<std::ptrdiff_t>(spacing.size() / 2);
  std::nth_element(spacing.begin(), middle, spacing.end());
  return *middle;
}

}  // namespace

double recording_duration(const std::vector<PedestrianTrack>& tracks) {
  double last = 0.0;
  for (const PedestrianTrack& track : tracks) {
    if (!track.t.empty()) last = std::max(last, track.t.back());
  }
  return last + median_sample_spacing(tracks);
}

std::string find_problem(const CrowdFlowConfig& c) {
  if (c.route.size() < 2) return "route must have at least two points";
  for (const Eigen::Vector2d& point : c.route) {
    if (!point.allFinite()) return "route points must be finite";
  }
  double length = 0.0;
  for (std::size_t i = 1; i < c.route.size(); ++i) length += (c.route[i] - c.route[i - 1]).norm();
  if (!(length > 0.0 && std::isfinite(length))) return "route must have a length > 0";
  if (std::string problem = find_window_problem(c.window); !problem.empty()) return problem;
  if (!(std::isfinite(c.spawn_rate) && c.spawn_rate >= 0.0)) return "spawn_rate must be >= 0";
  if (c.spawn_rate * (c.window.to - c.window.from) > kMaxArrivalsPerWindow)
    return "spawn_rate is too high: more than 500000 arrivals a day";
  if (!(std::isfinite(c.speed_mean) && c.speed_mean > kMinWalkingSpeed))
    return "speed_mean must be > 0.1 m/s";
  if (!(std::isfinite(c.speed_spread) && c.speed_spread >= 0.0)) return "speed_spread must be >= 0";
  if (!(c.speed_mean + kSpeedClampSpreads * c.speed_spread <= kMaxPersonSpeed))
    return "speed_mean + 2 speed_spread must not exceed 10 m/s";
  if (!(std::isfinite(c.lateral_spread) && c.lateral_spread >= 0.0)) return "lateral_spread must be >= 0";
  if (!(std::isfinite(c.radius) && c.radius > 0.0)) return "radius must be > 0";
  return {};
}

std::string find_problem(const CrowdReplayConfig& c) {
  bool any_sample = false;
  std::set<int> ids;
  for (std::size_t i = 0; i < c.tracks.size(); ++i) {
    const PedestrianTrack& track = c.tracks[i];
    const std::string name = "tracks[" + std::to_string(i) + "]: ";
    if (track.t.size() != track.p.size()) return name + "needs as many times as positions";
    if (track.t.empty()) return name + "has no samples";
    if (!ids.insert(track.id).second) return name + "pedestrian id " + std::to_string(track.id) + " repeats";
    for (std::size_t k = 0; k < track.t.size(); ++k) {
      if (!(std::isfinite(track.t[k]) && track.t[k] >= 0.0)) return name + "times must be finite and >= 0";
      if (k > 0 && !(track.t[k] > track.t[k - 1])) return name + "times must increase";
      if (!track.p[k].allFinite()) return name + "positions must be finite";
    }
    any_sample = true;
  }
  if (!any_sample) return "a replay needs at least one track";
  if (!(recording_duration(c.tracks) >= 0.1)) return "the recording must last at least 0.1 s";
  if (!c.offset.allFinite()) return "offset must be finite";
  if (!std::isfinite(c.rotation)) return "rotation must be finite";
  if (!(std::isfinite(c.scale) && c.scale > 0.0)) return "scale must be > 0";
  for (const PedestrianTrack& track : c.tracks) {
    for (std::size_t k = 1; k < track.t.size(); ++k) {
      const double speed = c.scale * (track.p[k] - track.p[k - 1]).norm() / (track.t[k] - track.t[k - 1]);
      if (!(speed <= kMaxPersonSpeed)) {
        char at[32];
        std::snprintf(at, sizeof at, "%.3g", speed);
        return "pedestrian " + std::to_string(track.id) + " would move at " + at +
               " m/s, faster than 10 m/s: check scale and the frame timing";
      }
    }
  }
  if (std::string problem = find_window_problem(c.window); !problem.empty()) return problem;
  if (!(c.region_min.x() <= c.region_max.x() && c.region_min.y() <= c.region_max.y()))
    return "region_min must not exceed region_max";
  if (!(std::isfinite(c.radius) && c.radius > 0.0)) return "radius must be > 0";
  return {};
}

}  // namespace groundhog::sim
