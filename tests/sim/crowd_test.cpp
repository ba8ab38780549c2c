#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <map>
#include <numbers>
#include <set>
#include <vector>

#include <gtest/gtest.h>

#include <groundhog/sim/crowd.h>

namespace groundhog::sim {
namespace {

constexpr double kHour = kSecondsPerHour;

// An L-shaped route, 8 m east then 6 m north (14 m), busy for ten minutes from 08:00 every weekday.
CrowdFlowConfig corner_flow() {
  CrowdFlowConfig config;
  config.route = {{0.0, 0.0}, {8.0, 0.0}, {8.0, 6.0}};
  config.window.from = 8 * kHour;
  config.window.to = 8 * kHour + 600.0;
  config.spawn_rate.fill(0.5);
  return config;
}

// The slowest walker's time along the whole route [s]: after it, everybody has arrived.
double longest_walk(const CrowdFlowConfig& config, double route_length) {
  return route_length / std::max(config.speed_mean - 2.0 * config.speed_spread, 0.1);
}

std::vector<PersonState> people(const CrowdFlow& flow, double t) {
  std::vector<PersonState> out;
  flow.people_at(t, out);
  return out;
}

std::vector<PersonState> people(const CrowdReplay& replay, double t) {
  std::vector<PersonState> out;
  replay.people_at(WorkCalendar().at(t), out);
  return out;
}

// Bit for bit: the same ids and the same bits in every number.
void expect_identical(const std::vector<PersonState>& a, const std::vector<PersonState>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].id, b[i].id);
    for (int k = 0; k < 2; ++k) {
      EXPECT_EQ(std::bit_cast<std::uint64_t>(a[i].p_W[k]), std::bit_cast<std::uint64_t>(b[i].p_W[k]));
      EXPECT_EQ(std::bit_cast<std::uint64_t>(a[i].v_W[k]), std::bit_cast<std::uint64_t>(b[i].v_W[k]));
    }
    EXPECT_EQ(a[i].radius, b[i].radius);
  }
}

// Distance from a point to a polyline [m].
double distance_to_route(const Eigen::Vector2d& p, const std::vector<Eigen::Vector2d>& route) {
  double best = INFINITY;
  for (std::size_t i = 1; i < route.size(); ++i) {
    const Eigen::Vector2d ab = route[i] - route[i - 1];
    const double s = std::clamp((p - route[i - 1]).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    best = std::min(best, (route[i - 1] + s * ab - p).norm());
  }
  return best;
}

// Stepped at 60 Hz through a window, a flow gives bit for bit the people that a fresh flow computes
// directly at the same moment.
TEST(CrowdFlow, SteppingAt60HzMatchesDirectEvaluation) {
  CrowdFlowConfig config = corner_flow();
  config.window.from = 60.0;
  config.window.to = 360.0;
  const CrowdFlow stepped(config, 42, WorkCalendar());
  std::vector<PersonState> out;
  std::size_t most_present = 0;
  for (int k = 0; k <= 400 * 60; ++k) {
    const double t = k / 60.0;
    stepped.people_at(t, out);
    most_present = std::max(most_present, out.size());
    if (k % 600 == 0) {
      SCOPED_TRACE(t);
      expect_identical(out, people(CrowdFlow(config, 42, WorkCalendar()), t));
    }
  }
  EXPECT_GE(most_present, 5u);
}

// A day's people do not depend on which days were asked for before: skipping ahead, or back, gives
// the same people as a fresh flow.
TEST(CrowdFlow, DaysDoNotDependOnTheOrderTheyAreAskedFor) {
  const CrowdFlowConfig config = corner_flow();
  const CrowdFlow flow(config, 7, WorkCalendar());
  const double minute_in = 8 * kHour + 60.0;
  for (std::int64_t day : {4, 0, 2, 9, 1}) {
    const double t = WorkCalendar::start_of_day(day) + minute_in;
    SCOPED_TRACE(day);
    const std::vector<PersonState> skipped = people(flow, t);
    EXPECT_FALSE(skipped.empty());
    expect_identical(skipped, people(CrowdFlow(config, 7, WorkCalendar()), t));
  }
}

// On a day the window is on, nobody is there before it opens, nor once the last walker has arrived.
TEST(CrowdFlow, NobodyOutsideTheWindow) {
  const CrowdFlowConfig config = corner_flow();
  const CrowdFlow flow(config, 1, WorkCalendar());
  const double day = WorkCalendar::start_of_day(3);
  for (double s = 0.0; s < config.window.from; s += 1.0) ASSERT_TRUE(people(flow, day + s).empty()) << s;
  for (double s = config.window.to + longest_walk(config, 14.0); s < kSecondsPerDay; s += 10.0)
    ASSERT_TRUE(people(flow, day + s).empty()) << s;
  EXPECT_FALSE(people(flow, day + config.window.from + 120.0).empty());
}

// Nobody walks on a weekday the window is off, at any time of that day.
TEST(CrowdFlow, NobodyOnAWeekdayTheWindowIsOff) {
  CrowdFlowConfig config = corner_flow();
  config.window.weekdays = {true, false, true, false, false};  // Mon, Wed
  const CrowdFlow flow(config, 1, WorkCalendar(Weekday::kMonday));
  for (std::int64_t day : {1, 3, 4}) {  // Tue, Thu, Fri
    for (double s = 0.0; s < kSecondsPerDay; s += 5.0)
      ASSERT_TRUE(people(flow, WorkCalendar::start_of_day(day) + s).empty()) << day << " " << s;
  }
  const double open = config.window.from + 120.0;
  EXPECT_FALSE(people(flow, WorkCalendar::start_of_day(0) + open).empty());
  EXPECT_FALSE(people(flow, WorkCalendar::start_of_day(2) + open).empty());
}

// Nobody comes on a weekday whose rate is 0, and the flow's arrival window is closed then: what the
// calendar's truth and the preview's label go by.
TEST(CrowdFlow, ArrivalWindowClosesOnWeekdaysOfNoRate) {
  CrowdFlowConfig config = corner_flow();
  config.window.weekdays = {true, true, true, false, true};
  config.spawn_rate = {0.1, 0.0, 0.2, 0.1, 0.0};
  const CrowdFlow flow(config, 1, WorkCalendar(Weekday::kMonday));
  for (std::int64_t day : {1, 4}) {  // Tue, Fri
    for (double s = 0.0; s < kSecondsPerDay; s += 5.0)
      ASSERT_TRUE(people(flow, WorkCalendar::start_of_day(day) + s).empty()) << day << " " << s;
  }
  const std::array<bool, kWeekdayCount> open = {true, false, true, false, false};
  EXPECT_EQ(arrival_window(config).weekdays, open);
  EXPECT_EQ(arrival_window(config).from, config.window.from);
  EXPECT_EQ(arrival_window(config).to, config.window.to);
}

// Over many days, the mean count of arrivals is the rate times the window's length (a Poisson count).
TEST(CrowdFlow, ArrivalsAverageRateTimesWindow) {
  CrowdFlowConfig config;
  config.route = {{0.0, 0.0}, {10.0, 0.0}};  // at least 6.9 s a walk: sampling each second sees everybody
  config.window.from = 12 * kHour;
  config.window.to = 12 * kHour + 600.0;
  config.spawn_rate.fill(0.05);
  const CrowdFlow flow(config, 2024, WorkCalendar());
  constexpr int kDays = 200;
  std::set<std::uint64_t> ids;
  for (int day = 0; day < kDays; ++day) {
    const double start = WorkCalendar::start_of_day(day);
    for (double s = config.window.from; s < config.window.to + longest_walk(config, 10.0); s += 1.0) {
      for (const PersonState& person : people(flow, start + s)) ids.insert(person.id);
    }
  }
  const double expected = kDays * config.spawn_rate[0] * 600.0;  // 6000
  // Five standard deviations of a Poisson count (sqrt(6000) = 77): a sound flow is never further out.
  EXPECT_NEAR(static_cast<double>(ids.size()), expected, 5.0 * std::sqrt(expected));
}

// People keep within the lateral spread of the route, and do use the width they are given.
TEST(CrowdFlow, PeopleStayOnTheRouteWithinTheLateralSpread) {
  const CrowdFlowConfig config = corner_flow();
  const CrowdFlow flow(config, 3, WorkCalendar());
  double widest = 0.0;
  int seen = 0;
  for (double s = config.window.from; s < config.window.to + 20.0; s += 0.5) {
    for (const PersonState& person : people(flow, s)) {
      const double d = distance_to_route(person.p_W, config.route);
      ASSERT_LE(d, config.lateral_spread + 1e-12);
      widest = std::max(widest, d);
      ++seen;
    }
  }
  EXPECT_GT(seen, 1000);
  EXPECT_GT(widest, 0.9 * config.lateral_spread);
}

// Speeds stay within two standard deviations of the mean, and people walk along the route.
TEST(CrowdFlow, SpeedsStayWithinTwoSpreadsOfTheMean) {
  CrowdFlowConfig config = corner_flow();
  config.speed_spread = 0.3;
  const CrowdFlow flow(config, 4, WorkCalendar());
  std::set<std::uint64_t> ids;
  for (double s = config.window.from; s < config.window.to; s += 1.0) {
    for (const PersonState& person : people(flow, s)) {
      const double speed = person.v_W.norm();
      ASSERT_GE(speed, config.speed_mean - 2 * config.speed_spread - 1e-12);
      ASSERT_LE(speed, config.speed_mean + 2 * config.speed_spread + 1e-12);
      // Along one of the two legs: east or north.
      ASSERT_NEAR(std::abs(person.v_W.x()) * std::abs(person.v_W.y()), 0.0, 1e-12);
      ASSERT_TRUE(person.v_W.x() > 0.0 || person.v_W.y() > 0.0);
      ids.insert(person.id);
    }
  }
  EXPECT_GT(ids.size(), 200u);
}

// However slow the mean and wide the spread, nobody walks slower than 0.1 m/s.
TEST(CrowdFlow, NobodyWalksSlowerThanATenthOfAMetreASecond) {
  CrowdFlowConfig config = corner_flow();
  config.speed_mean = 0.3;
  config.speed_spread = 0.2;
  const CrowdFlow flow(config, 5, WorkCalendar());
  double slowest = INFINITY;
  for (double s = config.window.from; s < config.window.to; s += 1.0) {
    for (const PersonState& person : people(flow, s)) slowest = std::min(slowest, person.v_W.norm());
  }
  EXPECT_GE(slowest, 0.1);
  EXPECT_LT(slowest, 0.11);  // the clamp is reached: one speed in six falls below 0.1 m/s
}

// The same seed gives the same crowd; another seed another crowd.
TEST(CrowdFlow, SeedDecidesTheCrowd) {
  const CrowdFlowConfig config = corner_flow();
  const double t = WorkCalendar::start_of_day(1) + config.window.from + 200.0;
  const std::vector<PersonState> a = people(CrowdFlow(config, 11, WorkCalendar()), t);
  expect_identical(a, people(CrowdFlow(config, 11, WorkCalendar()), t));
  const std::vector<PersonState> b = people(CrowdFlow(config, 12, WorkCalendar()), t);
  ASSERT_FALSE(a.empty());
  ASSERT_FALSE(b.empty());
  const bool same = a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(),
                                                       [](auto& x, auto& y) { return x.p_W == y.p_W; });
  EXPECT_FALSE(same);
}

// Ids come in increasing order, and an id stays with one walker: between two samples it moves by its
// velocity on a straight route.
TEST(CrowdFlow, IdsAreOrderedAndFollowOneWalker) {
  CrowdFlowConfig config = corner_flow();
  config.route = {{0.0, 0.0}, {10.0, 10.0}};
  const CrowdFlow flow(config, 6, WorkCalendar());
  constexpr double kDt = 0.1;
  std::map<std::uint64_t, PersonState> before;
  int followed = 0;
  for (double s = config.window.from; s < config.window.to; s += kDt) {
    const std::vector<PersonState> now = people(flow, s);
    ASSERT_TRUE(std::is_sorted(now.begin(), now.end(), [](auto& a, auto& b) { return a.id < b.id; }));
    ASSERT_TRUE(std::adjacent_find(now.begin(), now.end(), [](auto& a, auto& b) { return a.id == b.id; }) ==
                now.end());
    std::map<std::uint64_t, PersonState> next;
    for (const PersonState& person : now) {
      const auto it = before.find(person.id);
      if (it != before.end()) {
        ASSERT_LT((it->second.p_W + kDt * it->second.v_W - person.p_W).norm(), 1e-9);
        ++followed;
      }
      next.emplace(person.id, person);
    }
    before = std::move(next);
  }
  EXPECT_GT(followed, 10000);
}

// People who spawned before the window closed finish their walk after it.
TEST(CrowdFlow, WalkersFinishAfterTheWindowCloses) {
  const CrowdFlowConfig config = corner_flow();
  const CrowdFlow flow(config, 8, WorkCalendar());
  EXPECT_FALSE(people(flow, config.window.to + 2.0).empty());
}

// Walkers who set off just before midnight are still walking on the next day, even one the window is off.
TEST(CrowdFlow, WalkersFromThePreviousDayCarryOnPastMidnight) {
  CrowdFlowConfig config;
  config.route = {{0.0, 0.0}, {100.0, 0.0}};  // 69 s to 118 s a walk
  config.window.weekdays = {true, false, false, false, false};
  config.window.from = kSecondsPerDay - 60.0;
  config.spawn_rate.fill(0.5);
  const CrowdFlow flow(config, 9, WorkCalendar(Weekday::kMonday));
  const double midnight = WorkCalendar::start_of_day(1);
  const std::vector<PersonState> before = people(flow, midnight - 1.0 / 60.0);
  const std::vector<PersonState> after = people(flow, midnight + 30.0);
  EXPECT_FALSE(after.empty());
  // The same people, further along.
  for (const PersonState& person : after) {
    const auto it = std::find_if(before.begin(), before.end(), [&](auto& p) { return p.id == person.id; });
    ASSERT_TRUE(it != before.end()) << person.id;
    EXPECT_GT(person.p_W.x(), it->p_W.x());
  }
  EXPECT_TRUE(people(flow, midnight + 200.0).empty());
}

// A flow with a one-point route is refused with a message.
TEST(CrowdFlow, FindsAProblemInAOnePointRoute) {
  CrowdFlowConfig config = corner_flow();
  EXPECT_FALSE(find_problem(config)) << find_problem(config).message();
  config.route = {{1.0, 1.0}};
  EXPECT_EQ(find_problem(config).message(), "route: must have at least two points");
}

// Two pedestrians, recorded at 1 s, in the recording's frame.
CrowdReplayConfig two_walkers() {
  CrowdReplayConfig config;
  PedestrianTrack a;
  a.id = 7;
  a.t = {0.0, 1.0, 2.0};
  a.p = {{0.0, 0.0}, {1.0, 0.0}, {1.0, 2.0}};
  PedestrianTrack b;
  b.id = 3;
  b.t = {1.0, 3.0};
  b.p = {{2.0, 2.0}, {4.0, 2.0}};
  config.tracks = {a, b};
  config.offset = {10.0, 5.0};
  config.rotation = std::numbers::pi / 2;
  config.scale = 2.0;
  config.window.from = 8 * kHour;
  config.window.to = 9 * kHour;
  return config;
}

// Where the recording's point lands in the world: offset + R(90 deg) * (2 p).
Eigen::Vector2d placed(double x, double y) { return {10.0 - 2.0 * y, 5.0 + 2.0 * x}; }

constexpr double kOpen = 8 * kHour;

void expect_near(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  EXPECT_NEAR(a.x(), b.x(), 1e-12);
  EXPECT_NEAR(a.y(), b.y(), 1e-12);
}

// The duration is the last sample time plus the median sample spacing.
TEST(CrowdReplay, DurationIsTheLastSamplePlusOnePeriod) {
  EXPECT_EQ(CrowdReplay(two_walkers()).duration(), 4.0);  // last sample 3 s, spacings 1, 1, 2
}

// At a sample time, people stand on their transformed samples, in increasing id order.
TEST(CrowdReplay, MatchesTheTransformedSamplesAtSampleTimes) {
  const CrowdReplay replay(two_walkers());
  const std::vector<PersonState> at = people(replay, kOpen + 1.0);
  ASSERT_EQ(at.size(), 2u);
  EXPECT_LT(at[0].id, at[1].id);
  expect_near(at[0].p_W, placed(2.0, 2.0));  // id 3 first
  expect_near(at[1].p_W, placed(1.0, 0.0));
  expect_near(people(replay, kOpen + 2.0)[1].p_W, placed(1.0, 2.0));
}

// Between samples, positions are interpolated and velocities are the segment's, rotated and scaled.
TEST(CrowdReplay, InterpolatesBetweenSamples) {
  const CrowdReplay replay(two_walkers());
  const std::vector<PersonState> at = people(replay, kOpen + 1.5);
  ASSERT_EQ(at.size(), 2u);
  expect_near(at[0].p_W, placed(2.5, 2.0));
  expect_near(at[0].v_W, {0.0, 2.0});  // 1 m/s along x, turned to +y and doubled
  expect_near(at[1].p_W, placed(1.0, 1.0));
  expect_near(at[1].v_W, {-4.0, 0.0});  // 2 m/s along y, turned to -x and doubled
  EXPECT_EQ(at[1].radius, 0.25);
}

// A pedestrian is there only between its first and last sample.
TEST(CrowdReplay, PeopleArePresentBetweenTheirFirstAndLastSample) {
  const CrowdReplay replay(two_walkers());
  ASSERT_EQ(people(replay, kOpen + 0.5).size(), 1u);
  expect_near(people(replay, kOpen + 0.5)[0].p_W, placed(0.5, 0.0));
  ASSERT_EQ(people(replay, kOpen + 2.5).size(), 1u);
  expect_near(people(replay, kOpen + 2.5)[0].p_W, placed(3.5, 2.0));
  EXPECT_TRUE(people(replay, kOpen + 3.5).empty());  // after the last sample, before the loop restarts
}

// Among many tracks of scattered spans, those present at each moment are exactly the ones whose span holds
// the playback time, in rank order, however the recording is sliced for the look-up.
TEST(CrowdReplay, ManyTracksPresentExactlyWithinTheirSpans) {
  CrowdReplayConfig config;
  std::uint64_t state = 12345;
  const auto next = [&state] {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(state >> 11) / 9007199254740992.0;
  };
  for (int id = 0; id < 300; ++id) {
    PedestrianTrack track;
    track.id = 1000 - id;  // ranks run against the order of the tracks
    double t = 600.0 * next() * next();
    const int samples = 1 + static_cast<int>(40.0 * next());
    for (int k = 0; k < samples; ++k) {
      track.t.push_back(t);
      track.p.push_back({t, static_cast<double>(id)});
      t += 0.4;
    }
    config.tracks.push_back(track);
  }
  config.window.from = 8 * kHour;
  config.window.to = 9 * kHour;
  const CrowdReplay replay(config);
  std::vector<const PedestrianTrack*> by_rank;
  for (const PedestrianTrack& track : config.tracks) by_rank.push_back(&track);
  std::sort(by_rank.begin(), by_rank.end(), [](const auto* a, const auto* b) { return a->id < b->id; });
  for (double playback = 0.0; playback < replay.duration(); playback += 0.0625) {
    std::vector<std::uint64_t> expected;
    for (std::size_t rank = 0; rank < by_rank.size(); ++rank) {
      if (by_rank[rank]->t.front() <= playback && playback <= by_rank[rank]->t.back())
        expected.push_back(rank);
    }
    std::vector<std::uint64_t> present;
    for (const PersonState& person : people(replay, kOpen + playback)) present.push_back(person.id % 300);
    ASSERT_EQ(present, expected) << "at " << playback << " s into the recording";
  }
}

// The recording loops while the window is open, and a new loop brings new people.
TEST(CrowdReplay, LoopRestartsWithNewIds) {
  const CrowdReplay replay(two_walkers());
  const std::vector<PersonState> first = people(replay, kOpen + 1.5);
  const std::vector<PersonState> second = people(replay, kOpen + 4.0 + 1.5);
  ASSERT_EQ(second.size(), first.size());
  for (std::size_t i = 0; i < first.size(); ++i) {
    expect_near(second[i].p_W, first[i].p_W);
    EXPECT_NE(second[i].id, first[i].id);
    EXPECT_NE(second[i].id, first[1 - i].id);
  }
}

// Each day the window is on, the recording plays again from the window's opening, with new people.
TEST(CrowdReplay, PlaysFromTheOpeningEachDay) {
  const CrowdReplay replay(two_walkers());
  const std::vector<PersonState> monday = people(replay, kOpen + 1.5);
  const std::vector<PersonState> tuesday = people(replay, kSecondsPerDay + kOpen + 1.5);
  ASSERT_EQ(tuesday.size(), monday.size());
  for (std::size_t i = 0; i < monday.size(); ++i) {
    expect_near(tuesday[i].p_W, monday[i].p_W);
    EXPECT_GT(tuesday[i].id, monday.back().id);
  }
}

// Nobody is replayed outside the window, nor on a weekday it is off.
TEST(CrowdReplay, NobodyOutsideTheWindow) {
  CrowdReplayConfig config = two_walkers();
  config.window.weekdays = {true, false, true, true, true};
  const CrowdReplay replay(config);
  EXPECT_TRUE(people(replay, kOpen - 2.0).empty());  // a loop before the opening would be at 2 s
  EXPECT_TRUE(people(replay, 9 * kHour + 1.0).empty());
  EXPECT_TRUE(people(replay, kSecondsPerDay + kOpen + 1.5).empty());  // Tuesday
  EXPECT_FALSE(people(replay, 2 * kSecondsPerDay + kOpen + 1.5).empty());
}

// People outside the region are left out.
TEST(CrowdReplay, RegionClipsPeople) {
  CrowdReplayConfig config = two_walkers();
  config.region_min = placed(1.0, 1.0) - Eigen::Vector2d::Constant(0.5);
  config.region_max = placed(1.0, 1.0) + Eigen::Vector2d::Constant(0.5);
  const CrowdReplay replay(config);
  const std::vector<PersonState> at = people(replay, kOpen + 1.5);
  ASSERT_EQ(at.size(), 1u);
  expect_near(at[0].p_W, placed(1.0, 1.0));
}

// A track whose times do not increase is refused with a message.
TEST(CrowdReplay, FindsAProblemInTimesThatGoBack) {
  CrowdReplayConfig config = two_walkers();
  EXPECT_FALSE(find_problem(config)) << find_problem(config).message();
  config.tracks[1].t = {3.0, 1.0};
  EXPECT_EQ(find_problem(config).message(), "tracks[1]: times must increase");
}

// A weekday whose rate is 0 has no walkers at any time; the others have theirs.
TEST(CrowdFlow, NobodyOnAWeekdayWithoutArrivals) {
  CrowdFlowConfig config = corner_flow();
  config.spawn_rate = {0.5, 0.0, 0.5, 0.5, 0.5};  // none on Tuesdays
  const CrowdFlow flow(config, 1, WorkCalendar(Weekday::kMonday));
  for (double s = 0.0; s < kSecondsPerDay; s += 5.0)
    ASSERT_TRUE(people(flow, WorkCalendar::start_of_day(1) + s).empty()) << s;
  EXPECT_FALSE(people(flow, WorkCalendar::start_of_day(2) + config.window.from + 120.0).empty());
}

// A day's walkers are those of its own weekday's rate: changing Tuesday's leaves Monday's and Wednesday's
// people the same, bit for bit.
TEST(CrowdFlow, ADaysWalkersDependOnItsOwnRateAlone) {
  CrowdFlowConfig quiet = corner_flow();
  quiet.spawn_rate = {0.5, 0.1, 0.2, 0.5, 0.5};
  CrowdFlowConfig busy = quiet;
  busy.spawn_rate[1] = 2.0;
  const CrowdFlow a(quiet, 9, WorkCalendar());
  const CrowdFlow b(busy, 9, WorkCalendar());
  for (std::int64_t day : {0, 2}) {
    for (double s = 60.0; s < 600.0; s += 60.0) {
      const double t = WorkCalendar::start_of_day(day) + quiet.window.from + s;
      expect_identical(people(a, t), people(b, t));
    }
  }
  const double tuesday = WorkCalendar::start_of_day(1) + quiet.window.from + 300.0;
  EXPECT_GT(people(b, tuesday).size(), people(a, tuesday).size());
}

// Nobody walks outside the window's weeks: weeks [2] on a calendar starting on Monday opens on day 5.
TEST(CrowdFlow, NobodyOutsideTheWindowsWeeks) {
  CrowdFlowConfig config = corner_flow();
  config.window.weeks = {2};
  const CrowdFlow flow(config, 1, WorkCalendar());
  const double open = config.window.from + 120.0;
  EXPECT_TRUE(people(flow, WorkCalendar::start_of_day(0) + open).empty());
  EXPECT_TRUE(people(flow, WorkCalendar::start_of_day(4) + open).empty());
  EXPECT_FALSE(people(flow, WorkCalendar::start_of_day(5) + open).empty());
  EXPECT_TRUE(people(flow, WorkCalendar::start_of_day(10) + open).empty());
}

// Per weekday, a rate is >= 0, one is > 0, and none brings more than the window can hold.
TEST(CrowdFlow, FindsAProblemInPerWeekdayRates) {
  CrowdFlowConfig config = corner_flow();
  config.spawn_rate = {0.5, -0.1, 0.5, 0.5, 0.5};
  EXPECT_EQ(find_problem(config).message(), "spawn_rate.Tue: must be >= 0");
  config.spawn_rate = {0.0, 0.0, 0.0, 0.0, 0.0};
  EXPECT_EQ(find_problem(config).message(), "spawn_rate: must be > 0");
  config.spawn_rate = {0.0, 0.0, 0.1, 0.0, 0.0};
  EXPECT_FALSE(find_problem(config)) << find_problem(config).message();
  config.spawn_rate = {0.0, 0.0, 0.1, 0.0, 1000.0};  // 600000 in ten minutes
  EXPECT_EQ(find_problem(config).message(),
            "spawn_rate.Fri: too many people: more than 500000 arrivals in the window");
}

}  // namespace
}  // namespace groundhog::sim
