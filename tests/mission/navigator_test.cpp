#include <filesystem>

#include <gtest/gtest.h>

#include <groundhog/conditioning/rescorla_wagner_model.h>
#include <groundhog/mission/navigator.h>
#include <groundhog/scenario/scenario.h>

namespace groundhog::mission {
namespace {

namespace fs = std::filesystem;
const fs::path kScenarios = fs::path(GROUNDHOG_SOURCE_DIR) / "scenarios";

// Experiment 1's room, at 14:00 on Monday: the start at (0.6, 1.8), the goal 3.6 m east.
RunConfig experiment1() { return (scenario::load_scenario(kScenarios / "experiment1.yaml")).run; }

// With nothing in the way the robot arrives, having driven about the distance to the goal.
TEST(Navigator, DrivesToAFreeGoal) {
  Navigator nav(experiment1());
  const Pose2 goal(4.2, 1.8, 0.0);
  EXPECT_EQ(nav.drive_to(goal, nav.time() + 60.0), DriveOutcome::kArrived);
  EXPECT_TRUE(nav.arrived());
  EXPECT_LT((nav.simulation().true_pose().p_W - goal.p_W).norm(), 0.2);
  EXPECT_NEAR(nav.today().distance, 3.5, 0.3);
  EXPECT_EQ(nav.today().bumps, 0);
}

// A goal it cannot reach in time is given up at the deadline.
TEST(Navigator, GivesUpAtTheDeadline) {
  Navigator nav(experiment1());
  const double deadline = nav.time() + 2.0;
  EXPECT_EQ(nav.drive_to(Pose2(4.2, 1.8, 0.0), deadline), DriveOutcome::kTimedOut);
  EXPECT_GE(nav.time(), deadline);
  EXPECT_LT(nav.time(), deadline + 0.1);
}

// A goal inside a wall has no path; the robot stays where it is.
TEST(Navigator, GoalInAWallHasNoPath) {
  Navigator nav(experiment1());
  EXPECT_FALSE(nav.plan_to(Pose2(-1.0, 1.8, 0.0)));
  EXPECT_EQ(nav.drive_to(Pose2(-1.0, 1.8, 0.0), nav.time() + 3.0), DriveOutcome::kNoPath);
  EXPECT_LT(nav.today().distance, 1e-3);
}

// Meeting the foot of trial 2 is counted, raises V where it was met and makes the planner plan again.
TEST(Navigator, ABumpIsLearnedAndReplannedAround) {
  RunConfig config = experiment1();
  config.sim.world.boxes.at(0).placements = {Pose2(2.6, 1.8, deg_to_rad(90.0))};  // the foot from the start
  Navigator nav(config);
  EXPECT_EQ(nav.drive_to(Pose2(4.2, 1.8, 0.0), nav.time() + 120.0), DriveOutcome::kArrived);
  EXPECT_GE(nav.today().bumps, 1);
  EXPECT_GE(nav.today().replans, 1);
  EXPECT_GE(nav.today().updates, 1);
  EXPECT_GT(conditioning::memory_of(nav.model()).cell_count(), 0u);
}

// Experiment 1's room with V = 30 in every cell of the 14:00 layer: the robot drives through remembered
// cells all the way, each lowered as it enters it. It starts half a minute past the hour, which is not a
// change of hour to plan for.
Navigator through_remembered_cells(double replan_hysteresis) {
  RunConfig config = experiment1();
  config.start_time += 30.0;
  config.missions.replan_hysteresis = replan_hysteresis;
  conditioning::Memory memory(config.grid, config.conditioning.keying);
  const int layer = memory.layer_of(Weekday::kMonday, 14);
  for (std::int64_t k = 0; k < config.grid.cell_count(); ++k) {
    memory.store(layer, config.grid.from_linear(k),
                 conditioning::CellState(30.0, {conditioning::EventType::kHitFront}));
  }
  return Navigator(
      config, std::make_unique<conditioning::RescorlaWagnerModel>(config.conditioning, std::move(memory)));
}

// Without hysteresis every fall of V on the path ahead plans again; with it, V falling never does.
TEST(Navigator, ReplanHysteresisKeepsAPathThatGotCheaper) {
  Navigator eager = through_remembered_cells(0.0);
  Navigator steady = through_remembered_cells(0.2);
  const Pose2 goal(4.2, 1.8, 0.0);
  EXPECT_EQ(eager.drive_to(goal, eager.time() + 60.0), DriveOutcome::kArrived);
  EXPECT_EQ(steady.drive_to(goal, steady.time() + 60.0), DriveOutcome::kArrived);
  EXPECT_GE(eager.today().updates, 5);
  EXPECT_GE(eager.today().replans, 3);
  EXPECT_EQ(steady.today().replans, 0);
  EXPECT_EQ(steady.today().updates, eager.today().updates);
}

// With hysteresis, V rising on the path ahead by more than it still plans again: a bump on the way.
TEST(Navigator, ReplanHysteresisStillReplansWhenThePathGetsDearer) {
  RunConfig config = experiment1();
  config.missions.replan_hysteresis = 0.2;
  config.sim.world.boxes.at(0).placements = {Pose2(2.6, 1.8, deg_to_rad(90.0))};
  Navigator nav(config);
  EXPECT_EQ(nav.drive_to(Pose2(4.2, 1.8, 0.0), nav.time() + 120.0), DriveOutcome::kArrived);
  EXPECT_GE(nav.today().bumps, 1);
  EXPECT_GE(nav.today().replans, 1);
}

// Skipping ahead runs the ticks at hour changes only: standing in a remembered cell from 14:00 to 16:00
// lowers it twice, once in the 15 layer and once in the 16 layer.
TEST(Navigator, SkippingTicksAtHourChanges) {
  RunConfig config = experiment1();
  conditioning::Memory memory(config.grid, config.conditioning.keying);
  const conditioning::CellIndex start_cell = *config.grid.cell_of(config.sim.robot.start.p_W);
  for (int hour : {14, 15, 16}) {
    memory.store(memory.layer_of(Weekday::kMonday, hour), start_cell,
                 conditioning::CellState(30.0, {conditioning::EventType::kHitFront}));
  }
  Navigator nav(config,
                std::make_unique<conditioning::RescorlaWagnerModel>(config.conditioning, std::move(memory)));
  nav.skip_to(16.0 * kSecondsPerHour);
  const conditioning::Memory& m = conditioning::memory_of(nav.model());
  EXPECT_DOUBLE_EQ(m.v(m.layer_of(Weekday::kMonday, 14), start_cell), 21.0);  // the first tick: entering
  EXPECT_DOUBLE_EQ(m.v(m.layer_of(Weekday::kMonday, 15), start_cell), 21.0);
  EXPECT_DOUBLE_EQ(m.v(m.layer_of(Weekday::kMonday, 16), start_cell), 21.0);
  EXPECT_EQ(nav.today().updates, 3);
}

}  // namespace
}  // namespace groundhog::mission
