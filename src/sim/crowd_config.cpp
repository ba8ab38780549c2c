#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <string>
#include <vector>

#include <groundhog/sim/crowd_config.h>
#include <groundhog/sim/world_config.h>

namespace groundhog::sim {
namespace {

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

ConfigProblem find_problem(const CrowdFlowConfig& c) {
  ConfigCheck check;
  check.that(c.route.size() >= 2, &c.route, "route", "must have at least two points");
  double length = 0.0;
  for (std::size_t i = 0; i < c.route.size(); ++i) {
    check_within_world(check, c.route[i], "route[" + std::to_string(i) + "]");
    if (i > 0) length += (c.route[i] - c.route[i - 1]).norm();
  }
  check.that(length >= 1e-6, &c.route, "route", "the route has no length")
      .part(find_problem(c.window), "window");
  const std::array<double, kWeekdayCount>& rates = c.spawn_rate;
  if (std::all_of(rates.begin(), rates.end(), [&](double r) { return r == rates[0]; })) {
    // One rate every weekday, as a single number gives it.
    check.that(rates[0] > 0.0, &c.spawn_rate, "spawn_rate", "must be > 0");
  } else {
    for (int d = 0; d < kWeekdayCount; ++d) {
      const std::string key = "spawn_rate." + std::string(weekday_name(static_cast<Weekday>(d)));
      check.that(rates[d] >= 0.0, &rates[d], key, "must be >= 0");
    }
    check.that(std::any_of(rates.begin(), rates.end(), [](double r) { return r > 0.0; }), &c.spawn_rate,
               "spawn_rate", "must be > 0 on at least one weekday");
  }
  for (int d = 0; d < kWeekdayCount; ++d) {
    const std::string key = "spawn_rate." + std::string(weekday_name(static_cast<Weekday>(d)));
    check.that(rates[d] * (c.window.to - c.window.from) <= kMaxArrivalsPerWindow, &rates[d], key,
               "too many people: more than 500000 arrivals in the window");
  }
  check.in(c.speed_mean, "speed_mean", kMinWalkingSpeed, kMaxPersonSpeed, true)
      .in(c.speed_spread, "speed_spread", 0.0, kMaxPersonSpeed)
      .that(c.speed_mean + kSpeedClampSpreads * c.speed_spread <= kMaxPersonSpeed, &c.speed_spread,
            "speed_spread", "speed + 2 speed_sd must not exceed 10 m/s")
      .in(c.lateral_spread, "lateral_spread", 0.0, 100.0)
      .in(c.radius, "radius", 0.05, 2.0);
  return std::move(check).problem();
}

ConfigProblem find_problem(const CrowdReplayConfig& c) {
  ConfigCheck check;
  check_within_world(check, c.offset, "offset");
  bool any_sample = false;
  std::set<int> ids;
  for (std::size_t i = 0; i < c.tracks.size() && !check.failed(); ++i) {
    const PedestrianTrack& track = c.tracks[i];
    const std::string name = "tracks[" + std::to_string(i) + "]";
    check.that(track.t.size() == track.p.size(), &c.tracks, name, "needs as many times as positions")
        .that(!track.t.empty(), &c.tracks, name, "has no samples")
        .that(ids.insert(track.id).second, &c.tracks, name,
              "pedestrian id " + std::to_string(track.id) + " repeats");
    for (std::size_t k = 0; k < track.t.size() && !check.failed(); ++k) {
      check
          .that(std::isfinite(track.t[k]) && track.t[k] >= 0.0, &c.tracks, name,
                "times must be finite and >= 0")
          .that(k == 0 || track.t[k] > track.t[k - 1], &c.tracks, name, "times must increase")
          .that(track.p[k].allFinite(), &c.tracks, name, "positions must be finite");
    }
    any_sample = true;
  }
  check.that(any_sample, &c.tracks, "tracks", "a replay needs at least one track")
      .that(check.failed() || recording_duration(c.tracks) >= 0.1, &c.tracks, "tracks",
            "the recording must last at least 0.1 s")
      .degrees_in(c.rotation, "rotation_deg", -360.0, 360.0)
      .in(c.scale, "scale", 0.0, 1000.0, true);
  for (const PedestrianTrack& track : c.tracks) {
    for (std::size_t k = 1; k < track.t.size() && !check.failed(); ++k) {
      const double speed = c.scale * (track.p[k] - track.p[k - 1]).norm() / (track.t[k] - track.t[k - 1]);
      if (!(speed <= kMaxPersonSpeed)) {
        char at[32];
        std::snprintf(at, sizeof at, "%.3g", speed);
        check.that(false, &c.scale, "scale",
                   "pedestrian " + std::to_string(track.id) + " would move at " + at +
                       " m/s, faster than 10 m/s: check scale and the frame timing");
      }
    }
  }
  check.part(find_problem(c.window), "window")
      .that(c.region_min.x() < c.region_max.x() && c.region_min.y() < c.region_max.y(), &c.region_min,
            "region_min", "min must be below max")
      .in(c.radius, "radius", 0.05, 2.0);
  if (!check.failed()) {
    // Rotation keeps distances: bound the farthest sample, scaled, plus the offset.
    double farthest = 0.0;
    for (const PedestrianTrack& track : c.tracks) {
      for (const Eigen::Vector2d& p : track.p) farthest = std::max(farthest, p.norm());
    }
    const double reach = c.scale * farthest + c.offset.norm();
    char at[32];
    std::snprintf(at, sizeof at, "%.0f", std::ceil(reach));
    check.that(reach <= kMaxCoordinate, &c.scale, "scale",
               std::string("the replayed tracks reach ") + at +
                   " m from the world's origin, beyond 10000 m: check scale and offset");
  }
  return std::move(check).problem();
}

}  // namespace groundhog::sim
