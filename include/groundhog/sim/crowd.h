#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>

#include <groundhog/core/week_time.h>
#include <groundhog/sim/calendar_window.h>

namespace groundhog::sim {

/// A person of a crowd at one moment.
struct PersonState {
  std::uint64_t id = 0;  ///< unique within its crowd, stable while the person is present
  Eigen::Vector2d p_W = Eigen::Vector2d::Zero();  ///< position [m]
  Eigen::Vector2d v_W = Eigen::Vector2d::Zero();  ///< velocity [m/s]
  double radius = 0.25;                           ///< [m]
};

/// A flow expects at most this many arrivals in one day's window.
inline constexpr double kMaxArrivalsPerWindow = 500'000.0;
/// Nobody walks slower than this [m/s], whatever the spread: a walker must reach the route's end.
inline constexpr double kMinWalkingSpeed = 0.1;
/// Nobody walks or runs faster than this [m/s]: it bounds how far a person moves in a step.
inline constexpr double kMaxPersonSpeed = 10.0;

/// People walking along a route while a calendar window is open.
struct CrowdFlowConfig {
  std::vector<Eigen::Vector2d> route;  ///< [m] polyline in the world frame, at least two points
  CalendarWindow window;
  double spawn_rate = 0.1;      ///< mean arrivals at the route's start (a Poisson process) [1/s]
  double speed_mean = 1.15;     ///< walking speed [m/s] (median of the zara01 recording)
  double speed_spread = 0.15;   ///< standard deviation of the speed [m/s]; speeds stay within mean +- 2 sd
  double lateral_spread = 0.2;  ///< people walk up to this far left or right of the route [m]
  double radius = 0.25;         ///< [m]: people are discs about 0.5 m across
};

/// The first thing wrong with a flow ("route must have at least two points"), or "" when it is sound.
std::string find_problem(const CrowdFlowConfig& config);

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

/// A recorded pedestrian: samples at increasing times, in the recording's own frame.
struct PedestrianTrack {
  int id = 0;
  std::vector<double> t;           ///< [s] since the start of the recording
  std::vector<Eigen::Vector2d> p;  ///< [m] in the recording's frame
};

/// A real crowd replayed into the world: the recording rotated, scaled and moved into place, played from
/// the window's opening each day it is open, looped while the window lasts.
struct CrowdReplayConfig {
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

/// The first thing wrong with a replay ("tracks[3]: times must increase"), or "" when it is sound.
std::string find_problem(const CrowdReplayConfig& config);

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
