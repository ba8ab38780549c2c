#include <algorithm>
#include <filesystem>
#include <map>
#include <tuple>

#include <gtest/gtest.h>

#include <groundhog/conditioning/rescorla_wagner_model.h>
#include <groundhog/mission/weekday_runner.h>
#include <groundhog/scenario/scenario.h>

namespace groundhog::mission {
namespace {

namespace fs = std::filesystem;
using conditioning::EventType;

const fs::path kScenarios = fs::path(GROUNDHOG_SOURCE_DIR) / "scenarios";

// Keeps what a run reports.
class Recorder : public RunObserver {
 public:
  void on_update(const conditioning::Update& u) override { updates.push_back(u); }
  void on_event(const PlacedEvent& e) override { events.push_back(e); }
  void on_errand(const ErrandRecord& r) override { errands.push_back(r); }
  void on_progress(double t, const DayStats&) override {
    if (runner != nullptr) track.emplace_back(t, runner->simulation().true_pose().p_W);
  }
  const WeekdayRunner* runner = nullptr;
  std::vector<std::pair<double, Eigen::Vector2d>> track;  // the robot's position every simulated second
  std::vector<conditioning::Update> updates;
  std::vector<PlacedEvent> events;
  std::vector<ErrandRecord> errands;
};

// A scenario's run, skipping ahead where nothing can reach the robot or stepping through.
Recorder run_skipping(const scenario::Scenario& s, bool skip) {
  scenario::Scenario copy = s;
  copy.run.skip_idle = skip;
  WeekdayRunner runner(copy.run);
  Recorder recorder;
  runner.set_observer(&recorder);
  runner.run();
  return recorder;
}

// Experiment 1 (5.2.1): trial 1 goes straight to the goal; in trial 2 the obstacle on the path is hit, the
// robot backs off, plans again and arrives; trial 3's path leaves out the cell of the trial-2 hit.
TEST(WeekdayRunner, Experiment1) {
  const scenario::Scenario s = scenario::load_scenario(kScenarios / "experiment1.yaml");
  WeekdayRunner runner(s.run);
  Recorder recorder;
  recorder.runner = &runner;
  runner.set_observer(&recorder);
  ASSERT_EQ(runner.run(), RunStatus::kDone);
  ASSERT_EQ(recorder.errands.size(), 5u);
  for (const ErrandRecord& r : recorder.errands) EXPECT_EQ(r.status, ErrandStatus::kDone) << r.place;

  const ErrandRecord& trial1 = recorder.errands[0];
  const ErrandRecord& trial2 = recorder.errands[2];
  const ErrandRecord& trial3 = recorder.errands[4];
  EXPECT_EQ(trial1.bumps, 0);
  EXPECT_LT(trial1.distance, trial1.shortest * 1.1);  // straight
  EXPECT_GE(trial2.bumps, 1);
  EXPECT_GE(trial2.replans, 1);
  EXPECT_EQ(trial3.bumps, 0);

  // The cells V rose in by a hit during trial 2 are not entered in trial 3.
  std::vector<conditioning::CellIndex> hit_cells;
  for (const conditioning::Update& u : recorder.updates) {
    const double t = WorkCalendar::start_of_day(u.time.day) + u.time.second_of_day;
    const bool hit =
        u.event == EventType::kHitLeft || u.event == EventType::kHitFront || u.event == EventType::kHitRight;
    if (u.kind == conditioning::UpdateKind::kIncrease && hit && t >= trial2.start && t <= trial2.end) {
      hit_cells.push_back(u.cell);
    }
  }
  ASSERT_FALSE(hit_cells.empty());
  int seconds_in_trial3 = 0;
  for (const auto& [t, p] : recorder.track) {
    if (t < trial3.start || t > trial3.end) continue;
    ++seconds_in_trial3;
    const auto cell = s.run.grid.cell_of(p);
    for (const conditioning::CellIndex& hit : hit_cells) EXPECT_FALSE(cell == hit) << "at t = " << t;
  }
  EXPECT_GT(seconds_in_trial3, 3);
}

// The same run with skipping and with stepping through every wait gives the same updates. The route starts
// at 22:58 so that it spans an hour change and the wait to midnight stays short enough to step through.
TEST(WeekdayRunner, SkippingAheadMatchesSteppingThrough) {
  const scenario::Scenario s = scenario::load_scenario(
      kScenarios / "experiment1.yaml", {scenario::parse_override("run.start.time=\"22:55\""),
                                        scenario::parse_override("missions.route.start=\"22:58\"")});
  const std::vector<conditioning::Update> skipped = run_skipping(s, true).updates;
  const std::vector<conditioning::Update> stepped = run_skipping(s, false).updates;
  ASSERT_FALSE(skipped.empty());
  ASSERT_EQ(skipped.size(), stepped.size());
  for (std::size_t i = 0; i < skipped.size(); ++i) {
    SCOPED_TRACE(i);
    EXPECT_EQ(skipped[i].kind, stepped[i].kind);
    EXPECT_EQ(skipped[i].cell, stepped[i].cell);
    EXPECT_EQ(skipped[i].time.day, stepped[i].time.day);
    EXPECT_EQ(skipped[i].time.second_of_day, stepped[i].time.second_of_day);
    EXPECT_EQ(skipped[i].v_after, stepped[i].v_after);
  }
}

// A spill under the waiting robot from 09:10 to 09:15 drops its wheels then: the dock watch steps through
// the spill's window instead of skipping it, so that skipping and stepping through see the same dangers.
TEST(WeekdayRunner, ASpillUnderTheWaitingRobotIsMetWhenSkipping) {
  const scenario::Scenario s = scenario::parse_scenario(R"(
run: {days: 1, start: {time: "08:50"}}
robot: {start: [1, 1, 0]}
world:
  walls: [[[0, 0], [6, 0]], [[6, 0], [6, 6]], [[6, 6], [0, 6]], [[0, 6], [0, 0]]]
  hazards: [{name: spill, polygon: [[0.6, 0.6], [1.4, 0.6], [1.4, 1.4], [0.6, 1.4]],
             window: {first_day: 1, last_day: 1, from: "09:10", to: "09:15"}}]
places: {goal: [5, 5]}
missions: {errands: [{to: goal, at: ["09:30"]}]}
)",
                                                        kScenarios / "spill.yaml");
  const auto dangers = [&](bool skip) {
    const Recorder recorder = run_skipping(s, skip);
    std::vector<double> times;
    for (const PlacedEvent& e : recorder.events) {
      if (e.event.type == EventType::kDanger) times.push_back(e.event.time.absolute_seconds());
    }
    return times;
  };
  const std::vector<double> skipped = dangers(true);
  ASSERT_FALSE(skipped.empty());
  EXPECT_GE(skipped.front(), 9 * kSecondsPerHour + 600.0);
  EXPECT_LT(skipped.front(), 9 * kSecondsPerHour + 900.0);
  EXPECT_EQ(skipped, dangers(false));
}

// The thesis's driver keeps out of a remembered cell of the hour when a way round it exists: with V in the
// cell where the corridor's first leg met the box, the same leg does not meet it there again.
TEST(WeekdayRunner, ThesisDriverKeepsOutOfRememberedCells) {
  scenario::Scenario s = scenario::load_scenario(kScenarios / "corridor.yaml");
  ASSERT_EQ(s.run.missions.route_driver, RouteDriver::kThesis);
  s.run.missions.route.resize(1);  // steps 1-2
  const auto first_leg = [&](const conditioning::Memory* memory) {
    WeekdayRunner runner(s.run, memory != nullptr ? std::make_unique<conditioning::RescorlaWagnerModel>(
                                                        s.run.conditioning, *memory)
                                                  : nullptr);
    Recorder recorder;
    recorder.runner = &runner;
    runner.set_observer(&recorder);
    runner.run();
    return recorder;
  };
  const Recorder fresh = first_leg(nullptr);
  ASSERT_FALSE(fresh.updates.empty());
  const conditioning::CellIndex hit = fresh.updates.front().cell;
  conditioning::Memory memory(s.run.grid, s.run.conditioning.keying);
  memory.store(memory.layer_of(Weekday::kMonday, 10), hit, conditioning::CellState(30.0));
  const Recorder remembered = first_leg(&memory);
  for (const conditioning::Update& u : remembered.updates)
    EXPECT_FALSE(u.kind == conditioning::UpdateKind::kIncrease && u.cell == hit);
  EXPECT_EQ(remembered.errands.at(0).status, ErrandStatus::kDone);
}

// With conditioning off nothing is learned, but events are still sensed.
TEST(WeekdayRunner, BaselineLearnsNothing) {
  const scenario::Scenario s = scenario::load_scenario(
      kScenarios / "experiment1.yaml", {scenario::parse_override("conditioning.enabled=false")});
  WeekdayRunner runner(s.run);
  Recorder recorder;
  runner.set_observer(&recorder);
  runner.run();
  EXPECT_TRUE(recorder.updates.empty());
  EXPECT_EQ(runner.model().stored_count(), 0u);
  EXPECT_FALSE(recorder.events.empty());
  EXPECT_GE(runner.totals().bumps, 2);  // trial 3 bumps again: nothing was learned
}

// Each day starts afresh: experiment 1's route ends at its goal, but Tuesday starts with the robot on its
// start pose, and its box at its first placement (none), so Tuesday's first trial drives the whole way to the
// goal and meets nothing. Also when the days begin at midnight, where Monday's end is Tuesday's start.
TEST(WeekdayRunner, EachDayStartsOnTheStartPose) {
  for (const double start_of_day : {14.0 * kSecondsPerHour, 0.0}) {
    SCOPED_TRACE(start_of_day);
    RunConfig config = (scenario::load_scenario(kScenarios / "experiment1.yaml")).run;
    config.days = 2;
    config.start_time = start_of_day;
    WeekdayRunner runner(config);
    Recorder recorder;
    runner.set_observer(&recorder);
    ASSERT_EQ(runner.run(), RunStatus::kDone);
    ASSERT_EQ(recorder.errands.size(), 10u);
    const ErrandRecord& monday_last = recorder.errands[4];
    const ErrandRecord& tuesday_first = recorder.errands[5];
    EXPECT_EQ(monday_last.place, "goal");
    EXPECT_EQ(tuesday_first.place, "goal");
    EXPECT_GT(tuesday_first.distance, 3.0);  // from the start pose (3.47 m straight), not from the goal
    EXPECT_EQ(tuesday_first.bumps, 0);
  }
}

// A goal inside a wall is an errand that ends with no path, and the robot is still home afterwards.
TEST(WeekdayRunner, UnreachableGoalIsAStatus) {
  scenario::Scenario s = scenario::load_scenario(kScenarios / "experiment1.yaml");
  s.run.missions.route.clear();
  s.run.missions.errand_timeout = 20.0;
  s.run.missions.errands.push_back({"wall", Pose2(0.0, 1.6, 0.0), 14.5 * kSecondsPerHour});
  WeekdayRunner runner(s.run);
  Recorder recorder;
  runner.set_observer(&recorder);
  runner.run();
  ASSERT_EQ(recorder.errands.size(), 1u);
  EXPECT_EQ(recorder.errands[0].status, ErrandStatus::kNoPath);
  EXPECT_LT((runner.simulation().true_pose().p_W - s.run.missions.dock.p_W).norm(), 0.3);
}

// A day ends at midnight: the errand under way ends day_ended there, one still due is not begun, both are
// the day's; the next day begins on time, its errands at their hours.
TEST(WeekdayRunner, ADayEndsAtMidnight) {
  scenario::Scenario s = scenario::load_scenario(kScenarios / "experiment1.yaml");
  s.run.days = 2;
  s.run.missions.route.clear();
  const Pose2 goal = s.places.at("goal");
  s.run.missions.errands = {{"goal", goal, kSecondsPerDay - 10.0}, {"goal", goal, kSecondsPerDay - 5.0}};
  ASSERT_FALSE(mission::find_problem(s.run)) << mission::find_problem(s.run).message();
  WeekdayRunner runner(s.run);
  Recorder recorder;
  runner.set_observer(&recorder);
  ASSERT_EQ(runner.run(), RunStatus::kDone);
  ASSERT_EQ(recorder.errands.size(), 4u);
  for (std::int64_t day = 0; day < 2; ++day) {
    SCOPED_TRACE(day);
    const double midnight = WorkCalendar::start_of_day(day);
    const ErrandRecord& under_way = recorder.errands[static_cast<std::size_t>(2 * day)];
    const ErrandRecord& due = recorder.errands[static_cast<std::size_t>(2 * day + 1)];
    EXPECT_EQ(under_way.day, day);
    EXPECT_EQ(under_way.start, midnight + kSecondsPerDay - 10.0);
    EXPECT_EQ(under_way.status, ErrandStatus::kDayEnded);
    EXPECT_GE(under_way.end, midnight + kSecondsPerDay);
    EXPECT_LT(under_way.end, midnight + kSecondsPerDay + 0.1);  // within a physics step of midnight
    EXPECT_EQ(due.day, day);
    EXPECT_EQ(due.status, ErrandStatus::kDayEnded);
    EXPECT_EQ(due.start, due.end);
    EXPECT_EQ(due.distance, 0.0);
    EXPECT_EQ(runner.days()[static_cast<std::size_t>(day)].errands, 2);
    EXPECT_EQ(runner.days()[static_cast<std::size_t>(day)].timeouts, 2);
  }
}

// A stop request ends the run at the next second, with what was done so far.
TEST(WeekdayRunner, StopsWhenAsked) {
  const scenario::Scenario s = scenario::load_scenario(kScenarios / "experiment1.yaml");
  WeekdayRunner runner(s.run);
  std::atomic<bool> stop{true};
  EXPECT_EQ(runner.run(&stop), RunStatus::kInterrupted);
  EXPECT_TRUE(runner.days().empty());
}

// A leg that runs out of time says why: a robot that can only crawl, 0.6 m a minute, is stuck when its
// stuck distance is 1 m; one given too little time while it drives on is timed out.
TEST(WeekdayRunner, TimeOutsSayWhy) {
  for (const auto& [speed, timeout, expected] :
       {std::tuple{0.01, 200.0, ErrandStatus::kStuck}, std::tuple{0.7, 5.0, ErrandStatus::kTimedOut}}) {
    SCOPED_TRACE(errand_status_name(expected));
    scenario::Scenario s = scenario::load_scenario(kScenarios / "experiment1.yaml");
    s.run.sim.robot.drive.max_speed = speed;
    s.run.follower.max_speed = speed;
    s.run.missions.errand_timeout = timeout;
    s.run.missions.stuck_distance = 1.0;
    ASSERT_FALSE(mission::find_problem(s.run)) << mission::find_problem(s.run).message();
    WeekdayRunner runner(s.run);
    Recorder recorder;
    runner.set_observer(&recorder);
    ASSERT_EQ(runner.run(), RunStatus::kDone);
    ASSERT_FALSE(recorder.errands.empty());
    EXPECT_EQ(recorder.errands.front().status, expected);
  }
}

// A memoryless robot in experiment 1 replans the same line into the box after every back-off until the
// time-out: hurt again and again in one place. Given up when hurt repeatedly, the leg stops at its fifth
// bump in that cell and the robot heads on.
TEST(WeekdayRunner, GivesUpATripHurtRepeatedly) {
  for (const bool give_up : {false, true}) {
    SCOPED_TRACE(give_up);
    scenario::Scenario s = scenario::load_scenario(kScenarios / "experiment1.yaml");
    s.run.learning.model = conditioning::ModelKind::kNone;
    s.run.missions.give_up_when_hurt = give_up;
    WeekdayRunner runner(s.run);
    Recorder recorder;
    runner.set_observer(&recorder);
    ASSERT_EQ(runner.run(), RunStatus::kDone);
    ASSERT_EQ(recorder.errands.size(), 5u);
    const ErrandRecord& trial2 = recorder.errands[2];
    EXPECT_EQ(trial2.status, ErrandStatus::kHurtRepeatedly);
    if (give_up) {
      EXPECT_EQ(trial2.bumps, 5);
      EXPECT_LT(trial2.end - trial2.start, 60.0);
    } else {
      EXPECT_GT(trial2.bumps, 100);
      EXPECT_NEAR(trial2.end - trial2.start, s.run.missions.errand_timeout, 0.02);
    }
  }
}

// docs/outputs.md: a route leg's shortest way is one way, to where it goes: experiment 1's legs run 3.6 m
// between its two places, there or back, and not there and back.
TEST(WeekdayRunner, RouteLegShortestIsOneWay) {
  const scenario::Scenario s = scenario::load_scenario(kScenarios / "experiment1.yaml");
  WeekdayRunner runner(s.run);
  Recorder recorder;
  runner.set_observer(&recorder);
  ASSERT_EQ(runner.run(), RunStatus::kDone);
  ASSERT_EQ(recorder.errands.size(), 5u);
  for (const ErrandRecord& leg : recorder.errands) {
    EXPECT_GE(leg.shortest, 3.6 - 0.15) << leg.place;  // from where the last leg stopped, within 0.15 m
    EXPECT_LE(leg.shortest, 3.6 * 1.1) << leg.place;
  }
}

// An errand's shortest way is the static map's, whatever the errand before it bumped into: in experiment 1
// with bump marks of 0.3 m, the way back after trial 2's bump is as short as the way back after trial 1's.
TEST(WeekdayRunner, ShortestIgnoresAnEarlierTripsBumpMarks) {
  scenario::Scenario s = scenario::load_scenario(kScenarios / "experiment1.yaml");
  s.run.learning.model = conditioning::ModelKind::kNone;
  s.run.planner.bump_radius = 0.3;
  WeekdayRunner runner(s.run);
  Recorder recorder;
  runner.set_observer(&recorder);
  ASSERT_EQ(runner.run(), RunStatus::kDone);
  ASSERT_EQ(recorder.errands.size(), 5u);
  ASSERT_GE(recorder.errands[2].bumps, 1);  // trial 2 meets the foot
  EXPECT_NEAR(recorder.errands[3].shortest, recorder.errands[1].shortest, 0.15);
}

// The most events of one kind placed in one conditioning cell.
int most_in_one_cell(const std::vector<PlacedEvent>& events) {
  std::map<std::pair<EventType, std::pair<int, int>>, int> count;
  int most = 0;
  for (const PlacedEvent& e : events) {
    if (!e.placed.cell) continue;
    most = std::max(most, ++count[{e.event.type, {e.placed.cell->x, e.placed.cell->y}}]);
  }
  return most;
}

// A slanted approach to a stair strip beside a lane (tests/data/scenarios/stair_lane.yaml), with no memory
// to learn from: the wheel drops, the back-off lifts it, the same line is planned again and it drops again,
// a hundred times and more in one cell until the time-out. Given up when hurt repeatedly, the errand stops at
// the fifth drop in that cell and the robot is carried home.
TEST(WeekdayRunner, NoWheelDropLivelockBesideAStairStrip) {
  for (const bool give_up : {false, true}) {
    SCOPED_TRACE(give_up);
    RunConfig config =
        scenario::load_scenario(fs::path(GROUNDHOG_TEST_DATA_DIR) / "scenarios" / "stair_lane.yaml").run;
    config.learning.model = conditioning::ModelKind::kNone;
    config.missions.give_up_when_hurt = give_up;
    WeekdayRunner runner(config);
    Recorder recorder;
    runner.set_observer(&recorder);
    ASSERT_EQ(runner.run(), RunStatus::kDone);
    ASSERT_EQ(recorder.errands.size(), 1u);
    EXPECT_EQ(recorder.errands[0].status, ErrandStatus::kHurtRepeatedly);
    if (give_up) {
      EXPECT_EQ(most_in_one_cell(recorder.events), 5);
      EXPECT_LT(recorder.errands[0].end - recorder.errands[0].start, 120.0);
    } else {
      EXPECT_GT(most_in_one_cell(recorder.events), 100);
      EXPECT_NEAR(recorder.errands[0].end - recorder.errands[0].start, config.missions.errand_timeout, 30.0);
    }
  }
}

// Counts the depth events of a run, and those raised with no person and no box within the camera's reach
// of the robot (plus what either may have moved in the second before the tick that reads the event).
class DepthEventWitness : public RunObserver {
 public:
  DepthEventWitness(const WeekdayRunner& runner, double reach) : runner_(runner), reach_(reach) {}
  void on_event(const PlacedEvent& e) override {
    if (e.event.type != EventType::kApproach && e.event.type != EventType::kApproached) return;
    ++depth_events;
    const sim::World& world = runner_.simulation().world();
    const Eigen::Vector2d robot = runner_.simulation().true_pose().p_W;
    bool near = false;
    for (const sim::PersonState& p : world.people())
      near = near || (p.p_W - robot).norm() < reach_ + p.radius;
    for (const sim::BoxState& b : world.boxes())
      near = near || (b.pose.p_W - robot).norm() < reach_ + 0.5 * b.size.norm();
    if (!near) ++unexplained;
  }
  int depth_events = 0;
  int unexplained = 0;

 private:
  const WeekdayRunner& runner_;
  double reach_;  // [m]
};

// gdc_week's Tuesday on a real SLAM map, learning off: the pallet in the morning, the arrival, the lunch
// crowd. A margin of 1.5 m: a person walks about that far in the second before the tick.
RunConfig gdc_tuesday() {
  RunConfig config = scenario::load_scenario(kScenarios / "gdc_week.yaml").run;
  config.start_weekday = Weekday::kTuesday;
  config.days = 1;
  config.learning.model = conditioning::ModelKind::kNone;
  return config;
}

// What a day's depth events came to, as DepthEventWitness counts them.
struct DepthDay {
  int depth_events = 0;
  int unexplained = 0;
  DayStats totals;
};

DepthDay witness_day(const RunConfig& config) {
  WeekdayRunner runner(config);
  DepthEventWitness witness(runner, config.sim.robot.depth.max_range + 1.5);
  runner.set_observer(&witness);
  EXPECT_EQ(runner.run(), RunStatus::kDone);
  return {witness.depth_events, witness.unexplained, runner.totals()};
}

// With ignore_mapped, "I approach something" and "something approaches me" come only where a person or
// a box is within the camera's reach.
TEST(WeekdayRunner, DepthEventsOnARealMapOnlyNearPeopleOrBoxes) {
  const DepthDay day = witness_day(gdc_tuesday());
  EXPECT_GT(day.depth_events, 0);
  EXPECT_EQ(day.unexplained, 0);
}

// The office week's Monday and Tuesday, on the depot's map: its "something approaches me" events come only
// where a person or the delivery box is within reach.
TEST(WeekdayRunner, DepthEventsOnTheDepotOnlyNearPeopleOrBoxes) {
  RunConfig config = scenario::load_scenario(kScenarios / "office_week.yaml").run;
  config.days = 2;
  const DepthDay days = witness_day(config);
  EXPECT_GT(days.depth_events, 0);
  EXPECT_EQ(days.unexplained, 0);
}

// gdc_week's Tuesday with nobody and nothing in the world but the map.
RunConfig gdc_tuesday_empty(bool ignore_mapped) {
  RunConfig config = gdc_tuesday();
  config.sim.world.boxes.clear();
  config.sim.world.crowd_flows.clear();
  config.sim.world.crowd_replays.clear();
  config.sim.interpreter.ignore_mapped = ignore_mapped;
  return config;
}

// With nobody there: no depth event at all, and every errand done.
TEST(WeekdayRunner, DepthEventsOnARealMapNoneWithNobodyThere) {
  const DepthDay day = witness_day(gdc_tuesday_empty(true));
  EXPECT_EQ(day.depth_events, 0);
  EXPECT_EQ(day.totals.errands_ok, day.totals.errands);
}

// By the thesis's rule, any return counts: the map's speckle and the robot's own motion past it raise
// hundreds of depth events on the same empty day (docs/experiments.md).
TEST(WeekdayRunner, DepthEventsOnARealMapByTheThesissRuleComeFromTheMap) {
  EXPECT_GE(witness_day(gdc_tuesday_empty(false)).unexplained, 100);
}

}  // namespace
}  // namespace groundhog::mission
