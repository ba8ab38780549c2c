#include <vector>

#include <gtest/gtest.h>

#include <groundhog/mission/evaluation.h>
#include <groundhog/scenario/scenario.h>

namespace groundhog::mission {
namespace {

using conditioning::CellIndex;
using conditioning::EventType;

// A room 8 m x 4 m on a grid of 0.4 m cells reaching 0.8 m beyond its east wall (22 x 10), a box by the east
// wall on Monday mornings only, errands at 09:00 and 10:00 (scored: 09:00 to 10:10, the time-out 600 s).
constexpr const char* kRoom = R"(
name: room
run: {start: {weekday: Mon, time: "07:30"}, days: 3}
world:
  walls:
    - [[0, 0], [8, 0]]
    - [[8, 0], [8, 4]]
    - [[8, 4], [0, 4]]
    - [[0, 4], [0, 0]]
  boxes:
    - name: crate
      size: [0.4, 0.4]
      pose: [6.2, 2.2, 0]
      window: {days: [Mon], from: "08:00", to: "12:00"}
robot: {start: [1.0, 2.0, 0]}
places: {dock: [1.0, 2.0, 0], east: [7.0, 2.0, 0]}
missions:
  dock: dock
  errands:
    - to: [east]
      at: ["09:00", "10:00"]
conditioning:
  grid: {origin: [0, 0], size: [22, 10]}
)";

mission::RunConfig room() { return scenario::parse_scenario(kRoom, "room.yaml").run; }

WeekTime at(std::int64_t day, double hour) {
  return {day, static_cast<Weekday>(day % kWeekdayCount), hour * kSecondsPerHour};
}

PlacedEvent bump_at(const RunConfig& run, const WeekTime& when, const Eigen::Vector2d& p) {
  PlacedEvent e;
  e.event.type = EventType::kHitFront;
  e.event.time = when;
  e.tick = when;
  e.placed.position = p;
  e.placed.cell = run.grid.cell_of(p);
  return e;
}

DayStats day_stats(std::int64_t day) {
  DayStats d;
  d.day = day;
  d.weekday = static_cast<Weekday>(day % kWeekdayCount);
  return d;
}

TEST(PredictionScore, BrierIsTheMeanSquaredError) {
  PredictionScore s;
  s.add(0.5, true);
  s.add(0.0, false);
  s.add(1.0, false);
  ASSERT_TRUE(s.brier());
  EXPECT_DOUBLE_EQ(*s.brier(), (0.25 + 0.0 + 1.0) / 3.0);
}

// Harmful 0.8 and 0.2 against harmless 0.2 and 0: three wins and one tie of four pairs.
TEST(PredictionScore, AucCountsTiesAsHalf) {
  PredictionScore s;
  s.add(0.8, true);
  s.add(0.2, true);
  s.add(0.2, false);
  s.add(0.0, false);
  ASSERT_TRUE(s.auc());
  EXPECT_DOUBLE_EQ(*s.auc(), 3.5 / 4.0);
}

TEST(PredictionScore, AucNeedsHarmfulAndHarmlessSamples) {
  PredictionScore s;
  s.add(0.3, false);
  s.add(0.0, false);
  EXPECT_FALSE(s.auc());
  EXPECT_TRUE(s.brier());
}

TEST(PredictionScore, AddingScoresIsScoringTheirSamplesTogether) {
  PredictionScore a;
  PredictionScore b;
  PredictionScore all;
  for (auto [p, harm] : {std::pair{0.9, true}, std::pair{0.1, false}}) {
    a.add(p, harm);
    all.add(p, harm);
  }
  for (auto [p, harm] : {std::pair{0.1, true}, std::pair{0.5, false}}) {
    b.add(p, harm);
    all.add(p, harm);
  }
  a.add(b);
  EXPECT_EQ(a.samples(), all.samples());
  EXPECT_DOUBLE_EQ(*a.brier(), *all.brier());
  EXPECT_DOUBLE_EQ(*a.auc(), *all.auc());
}

// The hours scored are those an errand may be under way in; each scores every reachable cell once.
TEST(RunEvaluation, ScoresTheReachableCellsInTheErrandsHours) {
  const RunConfig run = room();
  std::vector<bool> reachable(static_cast<std::size_t>(run.grid.cell_count()), false);
  for (int k = 0; k < 30; ++k) reachable[static_cast<std::size_t>(k)] = true;
  RunEvaluation evaluation(run, reachable);
  EXPECT_EQ(evaluation.scored_hours(), (std::vector<int>{9, 10}));
  const conditioning::CostMap empty{run.grid, {}, 8, {}, ""};
  evaluation.on_hour(at(0, 8.0), empty);
  evaluation.on_hour(at(0, 9.0), empty);
  evaluation.on_day_end(day_stats(0));
  ASSERT_EQ(evaluation.days().size(), 1u);
  EXPECT_EQ(evaluation.days()[0].prediction.samples(), 30);
}

// Harm is where the crate stands, on Monday mornings: a map holding V there predicts it.
TEST(RunEvaluation, AMapWithVOnTheCrateScoresBetterThanAnEmptyOne) {
  const RunConfig run = room();
  const std::vector<bool> all(static_cast<std::size_t>(run.grid.cell_count()), true);
  RunEvaluation empty(run, all);
  RunEvaluation knowing(run, all);
  conditioning::CostMap map{run.grid, {}, 9, {}, ""};
  empty.on_hour(at(0, 9.0), map);
  map.cells.push_back({*run.grid.cell_of({6.2, 2.2}), 100.0});
  knowing.on_hour(at(0, 9.0), map);
  empty.on_day_end(day_stats(0));
  knowing.on_day_end(day_stats(0));
  const PredictionScore& e = empty.days()[0].prediction;
  const PredictionScore& k = knowing.days()[0].prediction;
  EXPECT_GT(e.positives(), 0);
  EXPECT_DOUBLE_EQ(*e.auc(), 0.5);
  EXPECT_GT(*k.auc(), 0.5);
  EXPECT_LT(*k.brier(), *e.brier());
}

// A person 0.3 m from the robot's outline for 0.5 s: within both distances; one 1 m away only the personal.
TEST(RunEvaluation, TimeNearPeopleIsMeasuredBetweenOutlines) {
  const RunConfig run = room();
  RunEvaluation evaluation(run, std::vector<bool>(static_cast<std::size_t>(run.grid.cell_count()), true));
  sim::PersonState near;
  near.p_W = {2.0 + 0.18 + 0.25 + 0.3, 2.0};
  sim::PersonState farther;
  farther.p_W = {2.0, 2.0 + 0.18 + 0.25 + 1.0};
  const double t = at(0, 9.0).absolute_seconds();
  const std::vector<sim::PersonState> both{near, farther};
  const std::vector<sim::PersonState> one{farther};
  evaluation.on_motion({t, 0.5, {2.0, 2.0}, 0.18, both, 0.0});
  evaluation.on_motion({t + 0.25, 0.25, {2.0, 2.0}, 0.18, one, 0.0});
  evaluation.on_day_end(day_stats(0));
  const PeopleExposure& p = evaluation.days()[0].people;
  ASSERT_TRUE(p.min_gap);
  EXPECT_NEAR(*p.min_gap, 0.3, 1e-12);
  EXPECT_DOUBLE_EQ(p.within_intimate, 0.5);
  EXPECT_DOUBLE_EQ(p.within_personal, 0.75);
}

// Hurt by the crate on Monday, its only day: it is not avoided within the run, it is gone from Tuesday, and
// its cells are used again on Wednesday, after a day of detours at its hours.
TEST(RunEvaluation, ACalendarObjectIsFollowedUntilItsCellsAreUsedAgain) {
  const RunConfig run = room();
  RunEvaluation evaluation(run, std::vector<bool>(static_cast<std::size_t>(run.grid.cell_count()), true));
  const conditioning::CostMap empty{run.grid, {}, 9, {}, ""};
  evaluation.on_hour(at(0, 9.0), empty);
  evaluation.on_event(bump_at(run, at(0, 9.1), {6.2, 2.2}));
  evaluation.on_event(bump_at(run, at(0, 9.2), {2.0, 2.0}));  // not the crate's
  evaluation.on_day_end(day_stats(0));
  for (std::int64_t day : {1, 2}) {
    evaluation.on_hour(at(day, 9.0), empty);
    ErrandRecord detour;
    detour.day = day;
    detour.start = at(day, 9.0).absolute_seconds();
    detour.distance = 14.0;
    detour.shortest = 12.0;
    evaluation.on_errand(detour);
    if (day == 2) evaluation.on_motion({at(day, 9.05).absolute_seconds(), 0.1, {6.2, 2.2}, 0.18, {}, 0.0});
    evaluation.on_day_end(day_stats(day));
  }
  const std::vector<HarmEvaluation> harms = evaluation.harms();
  ASSERT_EQ(harms.size(), 1u);
  const HarmEvaluation& crate = harms[0];
  EXPECT_EQ(crate.name, "crate");
  EXPECT_EQ(crate.days_present, 1);
  EXPECT_EQ(crate.hurt, 1);
  EXPECT_FALSE(crate.days_until_avoided);
  EXPECT_EQ(crate.gone_day, 1);
  EXPECT_EQ(crate.days_until_reused, 1);
  EXPECT_DOUBLE_EQ(crate.detour_after_gone, 2.0);
  EXPECT_EQ(evaluation.days()[0].hurt, 2);
}

// From the dock, the room's floor is reachable and the cells beyond its walls are not.
TEST(ReachableCells, AreTheFloorAroundTheDock) {
  const RunConfig run = room();
  const std::vector<bool> reachable = reachable_cells(run, {1.0, 2.0});
  EXPECT_TRUE(reachable[static_cast<std::size_t>(run.grid.linear(*run.grid.cell_of({4.0, 2.0})))]);
  EXPECT_FALSE(reachable[static_cast<std::size_t>(run.grid.linear(*run.grid.cell_of({8.5, 2.0})))]);
}

}  // namespace
}  // namespace groundhog::mission
