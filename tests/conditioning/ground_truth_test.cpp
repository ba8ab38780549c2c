#include <vector>

#include <gtest/gtest.h>

#include <groundhog/conditioning/ground_truth.h>
#include <groundhog/conditioning/oracle_model.h>

namespace groundhog::conditioning {
namespace {

const Grid kGrid({0.0, 0.0}, 0.4, 10, 10);

HarmRegion square(double lo, double hi) {
  HarmRegion r;
  r.name = "box";
  r.points = {{lo, lo}, {hi, lo}, {hi, hi}, {lo, hi}};
  return r;
}

// A region inside one cell: that cell alone for a point robot; a robot of 0.18 m radius reaches it from
// the eight around too (0.1 m from their sides, 0.141 m from their corners).
TEST(GroundTruth, ACellHoldsHarmWithinTheRobotsRadius) {
  EXPECT_EQ(GroundTruth(kGrid, {square(0.5, 0.7)}, 0.0).cells(0, Weekday::kMonday, 0.0, kSecondsPerDay),
            (std::vector<CellIndex>{{1, 1}}));
  EXPECT_EQ(
      GroundTruth(kGrid, {square(0.5, 0.7)}, 0.18).cells(0, Weekday::kMonday, 0.0, kSecondsPerDay).size(),
      9u);
  EXPECT_EQ(
      GroundTruth(kGrid, {square(0.5, 0.7)}, 0.05).cells(0, Weekday::kMonday, 0.0, kSecondsPerDay).size(),
      1u);
}

// An open path grown by 0.1 m along y = 1.0 from x = 0.2 to 1.8: the five cells of row 2 it runs through.
TEST(GroundTruth, APathIsTheCellsAlongIt) {
  HarmRegion path;
  path.points = {{0.2, 1.0}, {1.8, 1.0}};
  path.closed = false;
  path.radius = 0.1;
  EXPECT_EQ(GroundTruth(kGrid, {path}, 0.0).cells(0, Weekday::kMonday, 0.0, kSecondsPerDay),
            (std::vector<CellIndex>{{0, 2}, {1, 2}, {2, 2}, {3, 2}, {4, 2}}));
}

// A region open on Mondays from 12:00 to 13:00 holds harm in Monday's noon hour only.
TEST(GroundTruth, HarmIsInTheRegionsWindow) {
  HarmRegion lunch = square(0.5, 0.7);
  lunch.window.weekdays = {true, false, false, false, false};
  lunch.window.from = 12.0 * kSecondsPerHour;
  lunch.window.to = 13.0 * kSecondsPerHour;
  const GroundTruth truth(kGrid, {lunch}, 0.0);
  EXPECT_EQ(truth.cells_in_hour({0, Weekday::kMonday, 12.5 * kSecondsPerHour}).size(), 1u);
  EXPECT_TRUE(truth.cells_in_hour({0, Weekday::kMonday, 11.99 * kSecondsPerHour}).empty());
  EXPECT_TRUE(truth.cells_in_hour({1, Weekday::kTuesday, 12.5 * kSecondsPerHour}).empty());
  EXPECT_TRUE(truth.cells_in_hour({0, Weekday::kMonday, 13.0 * kSecondsPerHour}).empty());
}

// Two regions over one cell list it once, in row-major order.
TEST(GroundTruth, CellsAreListedOnceInRowMajorOrder) {
  const GroundTruth truth(kGrid, {square(2.1, 2.3), square(0.5, 0.7), square(0.55, 0.65)}, 0.0);
  EXPECT_EQ(truth.cells(4, Weekday::kFriday, 0.0, kSecondsPerDay), (std::vector<CellIndex>{{1, 1}, {5, 5}}));
}

// The oracle costs lambda_present where the truth of the hour puts harm, for that weekday, and learns
// nothing.
TEST(OracleModel, CostsLambdaWhereTheTruthPutsHarm) {
  HarmRegion lunch = square(0.5, 0.7);
  lunch.window.from = 12.0 * kSecondsPerHour;
  lunch.window.to = 13.0 * kSecondsPerHour;
  const OracleModel oracle(std::make_shared<const GroundTruth>(kGrid, std::vector<HarmRegion>{lunch}, 0.0),
                           100.0);
  const CostMap noon = oracle.cost_map({2, Weekday::kWednesday, 12 * kSecondsPerHour});
  ASSERT_EQ(noon.cells.size(), 1u);
  EXPECT_EQ(noon.cells[0].cell, (CellIndex{1, 1}));
  EXPECT_EQ(noon.cells[0].v, 100.0);
  EXPECT_EQ(noon.weekday, Weekday::kWednesday);
  EXPECT_TRUE(oracle.cost_map({2, Weekday::kWednesday, 10 * kSecondsPerHour}).empty());
  EXPECT_EQ(oracle.stored_count(), 0u);
}

// A region open in weeks [2] holds harm in the second week only: on a calendar starting on a Monday,
// days 5..9.
TEST(GroundTruth, HarmIsInTheRegionsWeeks) {
  HarmRegion second_week = square(0.5, 0.7);
  second_week.window.weeks = {2};
  const GroundTruth truth(kGrid, {second_week}, 0.0);
  EXPECT_TRUE(truth.cells_in_hour({0, Weekday::kMonday, 9 * kSecondsPerHour}).empty());
  EXPECT_EQ(truth.cells_in_hour({5, Weekday::kMonday, 9 * kSecondsPerHour}).size(), 1u);
  EXPECT_EQ(truth.cells_in_hour({9, Weekday::kFriday, 9 * kSecondsPerHour}).size(), 1u);
  EXPECT_TRUE(truth.cells_in_hour({10, Weekday::kMonday, 9 * kSecondsPerHour}).empty());
}

// The cells of a span of a day are those of the regions open on that calendar day: first_day and last_day
// count days from 1.
TEST(GroundTruth, CellsAreThoseOfTheCalendarDay) {
  HarmRegion spill = square(0.5, 0.7);
  spill.window.first_day = 3;
  spill.window.last_day = 3;
  const GroundTruth truth(kGrid, {spill}, 0.0);
  EXPECT_TRUE(truth.cells(1, Weekday::kTuesday, 0.0, kSecondsPerDay).empty());
  EXPECT_EQ(truth.cells(2, Weekday::kWednesday, 0.0, kSecondsPerDay), (std::vector<CellIndex>{{1, 1}}));
  EXPECT_TRUE(truth.cells(3, Weekday::kThursday, 0.0, kSecondsPerDay).empty());
}

}  // namespace
}  // namespace groundhog::conditioning
