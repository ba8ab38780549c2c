// trajectory.csv (outputs.trajectory): the robot's pose once a simulated second.
#include <cmath>
#include <filesystem>
#include <string>

#include <Eigen/Core>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "app/cli_support.h"
#include "support/output_files.h"

namespace {

using groundhog::testing::groundhog;
using groundhog::testing::read_csv;
using groundhog::testing::Result;
using groundhog::testing::scratch;
using ::testing::HasSubstr;

namespace fs = std::filesystem;
const fs::path kCorridor = fs::path(GROUNDHOG_SOURCE_DIR) / "scenarios" / "corridor.yaml";

double seconds(const std::string& clock) {
  return std::stoi(clock.substr(0, 2)) * 3600.0 + std::stoi(clock.substr(3, 2)) * 60.0 +
         std::stoi(clock.substr(6, 2));
}

TEST(Trajectory, APoseEverySecondTheRobotDrivesNoFartherThanItCan) {
  const fs::path dir = scratch("trajectory_rows");
  const Result r = groundhog("run " + kCorridor.string() + " --quiet --set outputs.trajectory=true --out " +
                             (dir / "run").string());
  ASSERT_EQ(r.code, 0) << r.err;
  const auto rows = read_csv(dir / "run" / "trajectory.csv");
  ASSERT_GT(rows.size(), 10u);
  for (std::size_t k = 1; k < rows.size(); ++k) {
    const double dt = seconds(rows[k].at("clock")) - seconds(rows[k - 1].at("clock"));
    EXPECT_GE(dt, 1.0) << k;
    const double dx = std::stod(rows[k].at("x")) - std::stod(rows[k - 1].at("x"));
    const double dy = std::stod(rows[k].at("y")) - std::stod(rows[k - 1].at("y"));
    if (dt == 1.0) {
      EXPECT_LE(std::hypot(dx, dy), 0.7 * (1.0 + 1.0 / 60.0) + 1e-3) << k;  // max_speed 0.7 m/s
    }
    EXPECT_LE(std::abs(std::stod(rows[k].at("heading_deg"))), 180.0);
  }
}

// docs/outputs.md: while the robot waits at its dock and the run skips ahead, no row is written and the clock
// jumps: in the office's day, between errands, from the last row at the dock to the next.
TEST(Trajectory, TheClockJumpsWhileTheRobotWaitsAtItsDock) {
  const fs::path dir = scratch("trajectory_dock");
  const Result r =
      groundhog("run " + (kCorridor.parent_path() / "office_week.yaml").string() +
                " --quiet --days 1 --set outputs.trajectory=true --set pictures.vmaps=none --out " +
                (dir / "run").string());
  ASSERT_EQ(r.code, 0) << r.err;
  const auto rows = read_csv(dir / "run" / "trajectory.csv");
  const Eigen::Vector2d dock(3.0, 12.5);  // office_week's places.dock
  const auto at = [&](std::size_t k) {
    return Eigen::Vector2d(std::stod(rows[k].at("x")), std::stod(rows[k].at("y")));
  };
  int jumps = 0;
  for (std::size_t k = 1; k < rows.size(); ++k) {
    if (seconds(rows[k].at("clock")) - seconds(rows[k - 1].at("clock")) <= 1.0) continue;
    ++jumps;
    EXPECT_LT((at(k - 1) - dock).norm(), 0.5) << rows[k - 1].at("clock");
    EXPECT_LT((at(k) - dock).norm(), 0.5) << rows[k].at("clock");
  }
  EXPECT_GE(jumps, 30);  // 40 errands a quarter of an hour apart, most of them done well within it
}

TEST(Trajectory, IsNotWrittenUnlessAskedFor) {
  const fs::path dir = scratch("trajectory_off");
  ASSERT_EQ(groundhog("run " + kCorridor.string() + " --quiet --out " + (dir / "run").string()).code, 0);
  EXPECT_FALSE(fs::exists(dir / "run" / "trajectory.csv"));
  const Result bad = groundhog("run " + kCorridor.string() + " --quiet --set outputs.trajectory=3 --out " +
                               (dir / "bad").string());
  EXPECT_EQ(bad.code, 2);
  EXPECT_THAT(bad.err, HasSubstr("outputs.trajectory"));
}

}  // namespace
