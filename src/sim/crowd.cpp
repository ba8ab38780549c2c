#include <algorithm>
#include <cassert>
#include <cmath>
#include <numbers>
#include <utility>

#include <Eigen/Geometry>

#include <groundhog/core/random.h>
#include <groundhog/sim/crowd.h>

namespace groundhog::sim {
namespace {

// Ids of one day's walkers are day * kIdsPerDay + arrival rank.
constexpr std::int64_t kIdsPerDay = 1'000'000;
// kMaxArrivalsPerWindow keeps the Poisson count below kIdsPerDay by hundreds of standard deviations.
static_assert(kMaxArrivalsPerWindow < kIdsPerDay);
// Days of walkers kept in the cache: the current day, the one before and a spare.
constexpr std::size_t kCachedDays = 3;
// Extra time [s] scanned before the earliest spawn that can still be walking, so that rounding in the
// scan's bound never hides a walker; whether one is present is decided exactly, on its own walked length.
constexpr double kScanMargin = 1.0;
// A replay's recording is cut into at most this many slices of time, each listing the tracks present in it.
constexpr std::size_t kMaxReplaySlices = 1024;

std::int64_t day_of(double t) { return static_cast<std::int64_t>(std::floor(t / kSecondsPerDay)); }

}  // namespace

CrowdFlow::CrowdFlow(CrowdFlowConfig config, std::uint64_t seed, WorkCalendar calendar)
    : config_(std::move(config)), seed_(seed), calendar_(calendar) {
  assert(!find_problem(config_));
  const std::vector<Eigen::Vector2d>& route = config_.route;
  cumulative_length_.push_back(0.0);
  for (std::size_t i = 1; i < route.size(); ++i) {
    const Eigen::Vector2d step = route[i] - route[i - 1];
    const double length = step.norm();
    cumulative_length_.push_back(cumulative_length_.back() + length);
    tangent_.push_back(length > 0.0 ? Eigen::Vector2d(step / length) : Eigen::Vector2d::Zero());
  }
  const double slowest =
      std::max(config_.speed_mean - kSpeedClampSpreads * config_.speed_spread, kMinWalkingSpeed);
  longest_walk_ = cumulative_length_.back() / slowest;
}

const std::vector<CrowdFlow::Walker>& CrowdFlow::walkers_of_day(std::int64_t day) const {
  const auto found = days_.find(day);
  if (found != days_.end()) return found->second;

  std::vector<Walker>& walkers = days_[day];
  const double rate =
      config_.spawn_rate[static_cast<int>(calendar_.at(WorkCalendar::start_of_day(day)).weekday)];
  if (rate <= 0.0) return walkers;
  // The day's walkers depend on the seed, the day and its weekday's rate alone, never on which days were
  // generated before.
  Random draw(mix_seed(mix_seed(seed_) + static_cast<std::uint64_t>(day)));
  const double day_start = WorkCalendar::start_of_day(day);
  const double window_length = config_.window.to - config_.window.from;
  walkers.reserve(static_cast<std::size_t>(rate * window_length * 1.1) + 8);
  double since_open = 0.0;  // [s] since the window opened
  for (std::int64_t rank = 0; rank < kIdsPerDay; ++rank) {
    since_open += draw.exponential(rate);
    if (since_open >= window_length) break;
    const double spread = kSpeedClampSpreads * config_.speed_spread;
    double speed = config_.speed_mean + config_.speed_spread * draw.normal();
    speed = std::max(std::clamp(speed, config_.speed_mean - spread, config_.speed_mean + spread),
                     kMinWalkingSpeed);
    const double lateral = (2.0 * draw.uniform() - 1.0) * config_.lateral_spread;
    walkers.push_back({day_start + (config_.window.from + since_open), speed, lateral});
  }
  return walkers;
}

void CrowdFlow::people_at(double t, std::vector<PersonState>& out) const {
  out.clear();
  const double route_length = cumulative_length_.back();
  // Walkers who spawned before this have reached the route's end.
  const double earliest = t - longest_walk_ - kScanMargin;
  const std::int64_t last_day = day_of(t);
  const std::int64_t first_day = std::max<std::int64_t>(0, day_of(std::max(earliest, 0.0)));
  for (std::int64_t day = first_day; day <= last_day; ++day) {
    if (!config_.window.on_day(day, calendar_.at(WorkCalendar::start_of_day(day)).weekday)) continue;
    const std::vector<Walker>& walkers = walkers_of_day(day);
    const auto spawned_before = [](const Walker& w, double time) { return w.spawn_time < time; };
    const auto begin = std::lower_bound(walkers.begin(), walkers.end(), earliest, spawned_before);
    const auto end = std::upper_bound(begin, walkers.end(), t,
                                      [](double time, const Walker& w) { return time < w.spawn_time; });
    for (auto it = begin; it != end; ++it) {
      const double walked = (t - it->spawn_time) * it->speed;  // [m] along the route
      if (walked >= route_length) continue;
      // The segment the walker is on: the last vertex at or before the walked length. Empty segments
      // are skipped because the next vertex's cumulative length is then equal, not greater.
      const auto next_vertex = std::upper_bound(cumulative_length_.begin(), cumulative_length_.end(), walked);
      const std::size_t segment = static_cast<std::size_t>(next_vertex - cumulative_length_.begin()) - 1;
      const Eigen::Vector2d& tangent = tangent_[segment];
      const Eigen::Vector2d left(-tangent.y(), tangent.x());
      PersonState person;
      person.id = static_cast<std::uint64_t>(day * kIdsPerDay + (it - walkers.begin()));
      person.p_W =
          config_.route[segment] + (walked - cumulative_length_[segment]) * tangent + it->lateral * left;
      person.v_W = it->speed * tangent;
      person.radius = config_.radius;
      out.push_back(person);
    }
  }
  // Keep the cache small, dropping the days farthest from this one.
  while (days_.size() > kCachedDays) {
    const std::int64_t oldest = days_.begin()->first;
    const std::int64_t newest = std::prev(days_.end())->first;
    days_.erase(last_day - oldest >= newest - last_day ? days_.begin() : std::prev(days_.end()));
  }
}

CrowdReplay::CrowdReplay(CrowdReplayConfig config) : config_(std::move(config)) {
  assert(!find_problem(config_));
  duration_ = recording_duration(config_.tracks);
  // More than the loops that can start while the window is open, so that plays of two days never share
  // a number.
  loops_per_day_ =
      static_cast<std::int64_t>(std::floor((config_.window.to - config_.window.from) / duration_)) + 1;

  std::vector<const PedestrianTrack*> by_id;
  for (const PedestrianTrack& track : config_.tracks) by_id.push_back(&track);
  std::sort(by_id.begin(), by_id.end(), [](const auto* a, const auto* b) { return a->id < b->id; });
  const Eigen::Matrix2d scaled_rotation =
      config_.scale * Eigen::Rotation2Dd(config_.rotation).toRotationMatrix();
  for (const PedestrianTrack* track : by_id) {
    WorldTrack& world = tracks_.emplace_back();
    world.t = track->t;
    for (const Eigen::Vector2d& p : track->p) world.p.push_back(config_.offset + scaled_rotation * p);
  }
  // Each slice of the recording lists, in rank order, the tracks whose time span meets it.
  const std::size_t slices = std::clamp<std::size_t>(tracks_.size(), 1, kMaxReplaySlices);
  slice_length_ = duration_ / static_cast<double>(slices);
  slices_.resize(slices);
  for (std::size_t rank = 0; rank < tracks_.size(); ++rank) {
    const std::size_t first = slice_of(tracks_[rank].t.front());
    const std::size_t last = slice_of(tracks_[rank].t.back());
    for (std::size_t slice = first; slice <= last; ++slice) slices_[slice].push_back(rank);
  }
}

std::size_t CrowdReplay::slice_of(double playback) const {
  // Monotone in the playback time, so that a track holding a time is listed in that time's slice.
  const double slice = std::floor(playback / slice_length_);
  if (!(slice > 0.0)) return 0;
  return std::min(static_cast<std::size_t>(std::min(slice, 1e9)), slices_.size() - 1);
}

void CrowdReplay::people_at(const WeekTime& time, std::vector<PersonState>& out) const {
  out.clear();
  if (!config_.window.active(time)) return;
  const double since_open = time.second_of_day - config_.window.from;  // [s]
  std::int64_t loop = static_cast<std::int64_t>(std::floor(since_open / duration_));
  double playback = since_open - static_cast<double>(loop) * duration_;  // [s] into the recording
  // Keep the loop count and the playback time consistent where the division rounds across a boundary.
  if (playback < 0.0) {
    --loop;
    playback += duration_;
  } else if (playback >= duration_) {
    ++loop;
    playback -= duration_;
  }
  const std::uint64_t play = static_cast<std::uint64_t>(time.day * loops_per_day_ + loop);

  for (const std::size_t rank : slices_[slice_of(playback)]) {
    const WorldTrack& track = tracks_[rank];
    if (playback < track.t.front() || playback > track.t.back()) continue;
    PersonState person;
    if (track.t.size() == 1) {
      person.p_W = track.p.front();
    } else {
      // The segment [k, k + 1] holding the playback time; the last one at the last sample.
      const auto after = std::upper_bound(track.t.begin(), track.t.end(), playback);
      const std::size_t k =
          std::min(static_cast<std::size_t>(after - track.t.begin()) - 1, track.t.size() - 2);
      const double dt = track.t[k + 1] - track.t[k];
      const Eigen::Vector2d step = track.p[k + 1] - track.p[k];
      person.p_W = track.p[k] + ((playback - track.t[k]) / dt) * step;
      person.v_W = step / dt;
    }
    if ((person.p_W.array() < config_.region_min.array()).any() ||
        (person.p_W.array() > config_.region_max.array()).any())
      continue;
    person.id = play * tracks_.size() + rank;
    person.radius = config_.radius;
    out.push_back(person);
  }
}

}  // namespace groundhog::sim
