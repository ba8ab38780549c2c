#pragma once

#include <cstdint>
#include <map>
#include <vector>

#include <Eigen/Core>

#include <groundhog/core/week_time.h>
#include <groundhog/sim/crowd_config.h>
#include <groundhog/sim/person_state.h>

namespace groundhog::sim {

/// A crowd flow whose people are a pure function of the scenario, the seed and the time, so that the
/// simulation can skip ahead without stepping them. People spawn at the route's start during the window and
/// walk to its end at their own speed; they do not react to anything. Those who spawned before the window
/// closed finish their walk, past midnight too.
class CrowdFlow {
 public:
  /// `config` must be sound (find_problem gives "").
  CrowdFlow(CrowdFlowConfig config, std::uint64_t seed, WorkCalendar calendar);

  /// The people present at time t [s since midnight of day 0], in increasing id order, appended to `out`
  /// after clearing it. Ids are day * 1'000'000 + the person's arrival rank that day, so they stay far below
  /// 2^48. Not safe to call from two threads at once (it fills a cache).
  void people_at(double t, std::vector<PersonState>& out) const;

  const CrowdFlowConfig& config() const { return config_; }

 private:
  struct Walker {
    double spawn_time;  // [s] since midnight of day 0
    double speed;       // [m/s]
    double lateral;     // [m], positive to the left of the route
  };
  const std::vector<Walker>& walkers_of_day(std::int64_t day) const;

  CrowdFlowConfig config_;
  std::uint64_t seed_;
  WorkCalendar calendar_;
  std::vector<double> cumulative_length_;                     // [m] along the route at each vertex
  std::vector<Eigen::Vector2d> tangent_;                      // unit direction of each segment (0 if empty)
  double longest_walk_ = 0.0;                                 // [s] the route at the slowest speed
  mutable std::map<std::int64_t, std::vector<Walker>> days_;  // a deterministic cache, filled on demand
};

/// The replayed crowd at any time, interpolating each pedestrian linearly between samples.
class CrowdReplay {
 public:
  /// `config` must be sound (find_problem gives "").
  explicit CrowdReplay(CrowdReplayConfig config);

  /// The people present at time t, clears `out` first, in increasing id order. Ids combine the play count
  /// (loops since day 0, so a new loop brings new people) and the track's rank by id:
  /// play * track count + rank, far below 2^48.
  void people_at(const WeekTime& time, std::vector<PersonState>& out) const;

  /// Length of one play-through of the recording [s].
  double duration() const { return duration_; }

 private:
  // A track moved into the world frame.
  struct WorldTrack {
    std::vector<double> t;           // [s] since the start of the recording
    std::vector<Eigen::Vector2d> p;  // [m] world frame
  };

  CrowdReplayConfig config_;
  double duration_ = 0.0;
  std::int64_t loops_per_day_ = 1;  // more than the loops that can start in one day's window
  std::vector<WorldTrack> tracks_;  // sorted by the recording's pedestrian id
  // The recording cut into slices of equal time: each lists the ranks of the tracks whose span meets it, in
  // increasing order, so that a look-up walks only the tracks that can be present.
  std::size_t slice_of(double playback) const;
  double slice_length_ = 1.0;  // [s]
  std::vector<std::vector<std::size_t>> slices_;
};

}  // namespace groundhog::sim
