#include <algorithm>
#include <filesystem>

#include <gtest/gtest.h>

#include <groundhog/mission/calendar_truth.h>
#include <groundhog/scenario/scenario.h>

namespace groundhog::mission {
namespace {

namespace fs = std::filesystem;
const fs::path kScenarios = fs::path(GROUNDHOG_SOURCE_DIR) / "scenarios";

bool holds(const std::vector<conditioning::CellIndex>& cells, const conditioning::Grid& grid, double x,
           double y) {
  return std::find(cells.begin(), cells.end(), *grid.cell_of({x, y})) != cells.end();
}

WeekTime at(std::int64_t day, Weekday weekday, double hour) { return {day, weekday, hour * kSecondsPerHour}; }

class OfficeTruth : public ::testing::Test {
 protected:
  OfficeTruth()
      : run_(scenario::load_scenario(kScenarios / "office_week.yaml").run), truth_(calendar_truth(run_)) {}
  const mission::RunConfig run_;
  const conditioning::GroundTruth truth_;
};

// The stair edge is a hazard at every hour, the lunch crowd's aisle only between 12:00 and 13:00.
TEST_F(OfficeTruth, TheLunchAisleHoldsHarmAtNoonAndTheStairEdgeAlways) {
  const conditioning::Grid& g = run_.grid;
  EXPECT_TRUE(holds(truth_.cells_in_hour(at(0, Weekday::kMonday, 12.5)), g, 18.0, 4.35));
  EXPECT_FALSE(holds(truth_.cells_in_hour(at(0, Weekday::kMonday, 10.5)), g, 18.0, 4.35));
  for (double hour : {8.0, 12.0, 17.0})
    EXPECT_TRUE(holds(truth_.cells_in_hour(at(0, Weekday::kMonday, hour)), g, 10.5, 13.7)) << hour;
}

// A crowd nobody walks on a weekday (its rate 0 there) holds no harm that day.
TEST(CalendarTruth, ACrowdHoldsHarmOnlyOnTheWeekdaysItComes) {
  mission::RunConfig run = scenario::load_scenario(kScenarios / "office_week.yaml").run;
  ASSERT_FALSE(run.sim.world.crowd_flows.empty());
  for (sim::CrowdFlowConfig& flow : run.sim.world.crowd_flows) flow.spawn_rate[4] = 0.0;  // Friday
  const conditioning::GroundTruth truth = calendar_truth(run);
  EXPECT_TRUE(holds(truth.cells_in_hour(at(3, Weekday::kThursday, 12.5)), run.grid, 18.0, 4.35));
  EXPECT_FALSE(holds(truth.cells_in_hour(at(4, Weekday::kFriday, 12.5)), run.grid, 18.0, 4.35));
}

// The delivery box stands in the workshop's door on Tuesday and Thursday mornings only.
TEST_F(OfficeTruth, TheDeliveryBoxIsThereOnItsMornings) {
  const conditioning::Grid& g = run_.grid;
  EXPECT_TRUE(holds(truth_.cells_in_hour(at(1, Weekday::kTuesday, 9.0)), g, 23.75, 13.4));
  EXPECT_FALSE(holds(truth_.cells_in_hour(at(2, Weekday::kWednesday, 9.0)), g, 23.75, 13.4));
  EXPECT_FALSE(holds(truth_.cells_in_hour(at(1, Weekday::kTuesday, 12.0)), g, 23.75, 13.4));
}

// Only the oracle reads the truth.
TEST_F(OfficeTruth, OnlyTheOracleIsGivenIt) {
  EXPECT_EQ(model_truth(run_), nullptr);
  mission::RunConfig oracle = run_;
  oracle.learning.model = conditioning::ModelKind::kOracle;
  ASSERT_NE(model_truth(oracle), nullptr);
  EXPECT_EQ(model_truth(oracle)->regions().size(), truth_.regions().size());
}

// A run's world by hand: a 4 m square grid, a spill (a hazard) on calendar day 3 from 09:00 to 10:00 and a
// box that stands in the first week only.
mission::RunConfig spill_and_box() {
  mission::RunConfig run;
  run.grid = conditioning::Grid({0.0, 0.0}, 0.4, 10, 10);
  sim::HazardConfig spill{"spill", {{0.5, 0.5}, {0.7, 0.5}, {0.7, 0.7}, {0.5, 0.7}}, {}};
  spill.window.first_day = 3;
  spill.window.last_day = 3;
  spill.window.from = 9 * kSecondsPerHour;
  spill.window.to = 10 * kSecondsPerHour;
  run.sim.world.hazards.push_back(spill);
  sim::BoxConfig box;
  box.size = {0.2, 0.2};
  box.placements = {Pose2(3.0, 3.0, 0.0)};
  box.window.weeks = {1};
  run.sim.world.boxes.push_back(box);
  return run;
}

// A hazard's window reaches the truth: the spill holds harm in its hour of its day, and at no other.
TEST(CalendarTruth, AHazardHoldsHarmInItsWindowOnly) {
  const mission::RunConfig run = spill_and_box();
  const conditioning::GroundTruth truth = calendar_truth(run);
  EXPECT_TRUE(holds(truth.cells_in_hour(at(2, Weekday::kWednesday, 9.5)), run.grid, 0.6, 0.6));
  EXPECT_FALSE(holds(truth.cells_in_hour(at(2, Weekday::kWednesday, 10.5)), run.grid, 0.6, 0.6));
  EXPECT_FALSE(holds(truth.cells_in_hour(at(7, Weekday::kWednesday, 9.5)), run.grid, 0.6, 0.6));
}

// A box's weeks reach the truth: there in week 1, gone in week 2.
TEST(CalendarTruth, ABoxHoldsHarmInItsWeeksOnly) {
  const mission::RunConfig run = spill_and_box();
  const conditioning::GroundTruth truth = calendar_truth(run);
  EXPECT_TRUE(holds(truth.cells_in_hour(at(4, Weekday::kFriday, 12.0)), run.grid, 3.0, 3.0));
  EXPECT_FALSE(holds(truth.cells_in_hour(at(5, Weekday::kMonday, 12.0)), run.grid, 3.0, 3.0));
}

// The changing schedule of tests/data/scenarios/changing_weeks.yaml, as the truth has it: lunch at 12:00 in
// weeks 1 and 2 and at 13:00 from week 3 (day 11, 0-based 10); the delivery box on the first two weeks'
// Tuesdays only; the spill on its one Wednesday morning.
TEST(CalendarTruth, FollowsAScheduleThatChangesOverTheWeeks) {
  const RunConfig run =
      scenario::load_scenario(fs::path(GROUNDHOG_TEST_DATA_DIR) / "scenarios" / "changing_weeks.yaml").run;
  const conditioning::GroundTruth truth = calendar_truth(run);
  const conditioning::Grid& g = run.grid;
  const auto harm = [&](std::int64_t day, double hour, double x, double y) {
    const WeekTime t = run.calendar().at(WorkCalendar::start_of_day(day) + hour * kSecondsPerHour);
    return holds(truth.cells_in_hour(t), g, x, y);
  };
  EXPECT_TRUE(harm(0, 12.5, 5.0, 4.0));
  EXPECT_FALSE(harm(0, 13.5, 5.0, 4.0));
  EXPECT_TRUE(harm(9, 12.5, 5.0, 4.0));
  EXPECT_FALSE(harm(10, 12.5, 5.0, 4.0));
  EXPECT_TRUE(harm(10, 13.5, 5.0, 4.0));
  EXPECT_TRUE(harm(1, 9.0, 8.0, 5.5));    // week 1's Tuesday
  EXPECT_TRUE(harm(8, 9.0, 8.0, 5.5));    // week 2's Thursday
  EXPECT_FALSE(harm(11, 9.0, 8.0, 5.5));  // week 3's Tuesday
  EXPECT_TRUE(harm(2, 9.5, 4.5, 1.5));
  EXPECT_FALSE(harm(2, 11.5, 4.5, 1.5));
  EXPECT_FALSE(harm(7, 9.5, 4.5, 1.5));  // the next Wednesday
}

}  // namespace
}  // namespace groundhog::mission
