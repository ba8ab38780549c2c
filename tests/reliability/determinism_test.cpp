// Same scenario, seed and build: the same bytes. Runs of the binary repeated, runs on threads side by side in
// one process, and a long physics run pinned by a golden hash.
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include <groundhog/io/memory_file.h>
#include <groundhog/io/model_file.h>
#include <groundhog/mission/weekday_runner.h>
#include <groundhog/scenario/scenario.h>
#include <groundhog/sim/simulation.h>

#include "groundhog_process.h"

namespace groundhog::reliability {
namespace {

namespace fs = std::filesystem;

// The outputs that must not change from run to run (summary.json holds the wall time, so it does).
const char* const kRepeatableOutputs[] = {"updates.csv", "events.csv", "days.csv", "errands.csv",
                                          "memory.txt"};

// Runs the scenario twice into two folders and compares the repeatable outputs byte for byte.
void expect_repeatable(const std::string& scenario, const std::vector<std::string>& extra) {
  const fs::path dir = scratch(fs::path(scenario).stem().string());
  for (const char* name : {"first", "second"}) {
    std::vector<std::string> args = {"run", scenario_path(scenario).string(), "--quiet", "--out",
                                     (dir / name).string()};
    args.insert(args.end(), extra.begin(), extra.end());
    const Result r = run_groundhog(args);
    ASSERT_EQ(r.code, 0) << r.err;
  }
  for (const char* file : kRepeatableOutputs) {
    SCOPED_TRACE(file);
    const std::string first = slurp(dir / "first" / file);
    const std::string second = slurp(dir / "second" / file);
    EXPECT_FALSE(first.empty());
    EXPECT_EQ(first_difference(first, second), "");
  }
  // Something was learned, so that the comparison is not of empty files.
  const std::string updates = slurp(dir / "first" / "updates.csv");
  EXPECT_GT(std::count(updates.begin(), updates.end(), '\n'), 1);
}

// The thesis's Experiment 1 over three weekdays, run twice, writes the same files.
TEST(Determinism, Experiment1RunsRepeatByteForByte) {
  expect_repeatable("experiment1.yaml", {"--days", "3"});
}

// A day of the office week (crowds, a replayed recording, a box on its calendar), run twice, writes the same
// files.
TEST(Determinism, OfficeDayRepeatsByteForByte) { expect_repeatable("office_week.yaml", {"--days", "1"}); }

// The memory a run ends with, as its saved text.
std::string run_alone(const mission::RunConfig& config) {
  mission::WeekdayRunner runner(config);
  runner.run();
  return io::format_model(runner.model());
}

// Two runners on two threads at the same time learn what one learns alone: they share no state.
TEST(Determinism, RunnersOnTwoThreadsLearnWhatOneLearnsAlone) {
  const scenario::Scenario s =
      scenario::load_scenario(scenario_path("office_week.yaml"), {scenario::parse_override("run.days=1")});
  const mission::RunConfig config = s.run;
  const std::string alone = run_alone(config);
  ASSERT_NE(io::parse_memory(alone, "alone").cell_count(), 0u);

  std::string on_thread[2];
  {
    std::jthread a([&] { on_thread[0] = run_alone(config); });
    std::jthread b([&] { on_thread[1] = run_alone(config); });
  }
  EXPECT_EQ(first_difference(alone, on_thread[0]), "");
  EXPECT_EQ(first_difference(alone, on_thread[1]), "");
}

// ---------------------------------------------------------------------------------------------------------
// The golden hash of a long physics run.

// FNV-1a over 64-bit words.
class Hash {
 public:
  void add(std::uint64_t word) {
    for (int byte = 0; byte < 8; ++byte) {
      value_ ^= (word >> (8 * byte)) & 0xFF;
      value_ *= 0x100000001B3ull;
    }
  }
  void add(double x) { add(std::bit_cast<std::uint64_t>(x)); }
  std::uint64_t value() const { return value_; }

 private:
  std::uint64_t value_ = 0xCBF29CE484222325ull;
};

// A 10 m x 8 m room with a pillar, a box that stands in the middle, and people crossing it all day: the
// robot bumps into all of them, and its reflexes, depth camera and odometry all take part.
sim::SimulationConfig golden_world() {
  sim::SimulationConfig config;
  config.world.walls = {{{0, 0}, {10, 0}}, {{10, 0}, {10, 8}}, {{10, 8}, {0, 8}}, {{0, 8}, {0, 0}}};
  config.world.obstacles.push_back({{{6.0, 5.0}, {7.0, 5.0}, {7.0, 6.0}, {6.0, 6.0}}});
  sim::BoxConfig box;
  box.name = "box";
  box.size = {0.6, 0.4};
  box.placements = {Pose2(5.0, 3.0, 0.3)};
  config.world.boxes.push_back(box);
  sim::CrowdFlowConfig crowd;
  crowd.route = {{0.5, 4.0}, {9.5, 4.0}, {9.5, 7.0}};
  crowd.spawn_rate.fill(0.05);
  config.world.crowd_flows.push_back(crowd);
  config.world.hazards.push_back({"hole", {{8.0, 1.0}, {9.0, 1.0}, {9.0, 2.0}, {8.0, 2.0}}, {}});
  config.robot.start = Pose2(1.0, 1.0, 0.0);
  config.robot.odometry.translation = 0.02;
  config.robot.odometry.rotation = 0.02;
  config.reflexes.turn_angle = deg_to_rad(45.0);  // the hash's world turns after a bump, as it always has
  return config;
}

// The command at a step: a fixed schedule of drives and turns, each held for five seconds.
sim::DriveCommand command_at(int step) {
  const sim::DriveCommand schedule[] = {{0.5, 0.0}, {0.3, 0.8},  {0.6, -0.4}, {-0.2, 0.0},
                                        {0.4, 1.5}, {0.0, -2.0}, {0.7, 0.1},  {0.2, -0.9}};
  return schedule[(step / 300) % std::size(schedule)];
}

// The golden hash below, and how to refresh it: a change that moves the physics on purpose (a new Box2D, a
// new sensor model) changes it; run
//   GROUNDHOG_PRINT_GOLDEN_HASH=1 build/tests/reliability_test --gtest_filter='Determinism.Golden*'
// which prints the new value (it never changes the test), check that the change is meant, and paste it here.
constexpr std::uint64_t kGoldenHash = 0x8d0a3b315b9a3dadull;
constexpr int kGoldenSteps = 100'000;  // 27.8 simulated minutes at 60 Hz

// 100 000 steps of the robot in the golden world hash to the stored value: any silent drift (a compiler
// flag, a library, a change of the physics) shows.
TEST(Determinism, GoldenPhysicsHash) {
  sim::Simulation simulation(golden_world(), 42, WorkCalendar(), 12 * kSecondsPerHour);
  Hash hash;
  int events = 0;
  for (int step = 0; step < kGoldenSteps; ++step) {
    simulation.step(command_at(step));
    const Pose2 truth = simulation.true_pose();
    hash.add(truth.x());
    hash.add(truth.y());
    hash.add(truth.theta);
    hash.add(simulation.pose().x());
    hash.add(simulation.pose().y());
    for (const conditioning::Event& event : simulation.events()) {
      hash.add(static_cast<std::uint64_t>(event.type));
      ++events;
    }
    if (step % 60 == 0) {
      for (const sim::PersonState& person : simulation.world().people()) {
        hash.add(person.id);
        hash.add(person.p_W.x());
        hash.add(person.p_W.y());
      }
    }
  }
  ASSERT_TRUE(simulation.true_pose().p_W.allFinite());
  EXPECT_GT(events, 10) << "the run should bump, approach and be approached";
  if (std::getenv("GROUNDHOG_PRINT_GOLDEN_HASH") != nullptr) {
    std::cout << "kGoldenHash = 0x" << std::hex << hash.value() << std::dec << "ull (" << events
              << " events)\n";
  }
  EXPECT_EQ(hash.value(), kGoldenHash) << "the physics drifted; see kGoldenHash for how to refresh it";
}

}  // namespace
}  // namespace groundhog::reliability
