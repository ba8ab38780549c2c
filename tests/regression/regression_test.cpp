// The thesis's experiments and the office week, run through the groundhog command, checked against what
// they must show (docs/experiments.md), with the corridor's memory and updates pinned by golden copies.
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <unistd.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "support/output_files.h"

namespace {

using groundhog::testing::read_csv;
using groundhog::testing::slurp;

namespace fs = std::filesystem;

const fs::path kScenarios = fs::path(GROUNDHOG_SOURCE_DIR) / "scenarios";
const fs::path kGolden = fs::path(GROUNDHOG_SOURCE_DIR) / "tests" / "golden";

using Row = groundhog::testing::CsvRow;

// Runs a scenario into a fresh folder of this process and returns it: the tests of one suite run in
// processes of their own, side by side.
fs::path run(const std::string& scenario, const std::string& name, const std::string& args = "") {
  const fs::path out =
      fs::path(::testing::TempDir()) / ("groundhog_regression_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(out);
  const std::string command = std::string(GROUNDHOG_BINARY) + " run " + (kScenarios / scenario).string() +
                              " --quiet --out " + out.string() + " " + args + " </dev/null";
  EXPECT_EQ(std::system(command.c_str()), 0) << command;
  return out;
}

// Removes a run's folder at the end of a test that passed; a failed test's outputs stay to be looked at.
struct RemovedIfPassed {
  fs::path dir;
  ~RemovedIfPassed() {
    if (!::testing::Test::HasFailure()) fs::remove_all(dir);
  }
};

int seconds(const std::string& clock) {
  return std::stoi(clock.substr(0, 2)) * 3600 + std::stoi(clock.substr(3, 2)) * 60 +
         std::stoi(clock.substr(6, 2));
}

// The increases of a leg of the route (1-based, as errands.csv lists them), by the thesis's bumper events.
std::vector<Row> hits_in_leg(const std::vector<Row>& updates, const std::vector<Row>& legs, std::size_t leg) {
  const int from = seconds(legs.at(leg - 1).at("start"));
  const int to = seconds(legs.at(leg - 1).at("end"));
  std::vector<Row> hits;
  for (const Row& u : updates) {
    const int t = seconds(u.at("clock"));
    if (u.at("kind") == "increase" && u.at("event").starts_with("hit_") && t >= from && t <= to)
      hits.push_back(u);
  }
  return hits;
}

// The cell (0.4 m, origin (0, 0)) of a point of Table 5.2.
std::pair<int, int> cell_of(double x, double y) {
  return {static_cast<int>(std::floor(x / 0.4)), static_cast<int>(std::floor(y / 0.4))};
}

bool within_one_cell(const Row& u, double x, double y) {
  const auto [cx, cy] = cell_of(x, y);
  return std::abs(std::stoi(u.at("cell_x")) - cx) <= 1 && std::abs(std::stoi(u.at("cell_y")) - cy) <= 1;
}

class Corridor : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { out_ = new fs::path(run("corridor.yaml", "corridor")); }
  static void TearDownTestSuite() {
    fs::remove_all(*out_);
    delete out_;
  }
  static fs::path* out_;
};
fs::path* Corridor::out_ = nullptr;

// Table 5.2, trials 1 and 2: V rises within one cell of each listed centre, with the bumper the table
// names where the geometry allows (steps 5 and 7 meet the box's corner with the front bumper; see
// docs/experiments.md).
TEST_F(Corridor, RisesWhereTable52Says) {
  const auto updates = read_csv(*out_ / "updates.csv");
  const auto legs = read_csv(*out_ / "errands.csv");
  ASSERT_EQ(legs.size(), 6u);
  const struct {
    std::size_t leg;  // leg 1 is steps 1-2, leg 2 steps 3-4, ...
    double x, y;
    const char* bumper;
  } table[] = {{1, 1.40, 1.80, "hit_left"},
               {2, 1.80, 2.20, "hit_right"},
               {3, 2.60, 1.80, nullptr},
               {4, 2.60, 2.20, nullptr}};
  for (const auto& entry : table) {
    SCOPED_TRACE("leg " + std::to_string(entry.leg));
    const std::vector<Row> hits = hits_in_leg(updates, legs, entry.leg);
    bool found = false;
    for (const Row& u : hits) {
      found = found || (within_one_cell(u, entry.x, entry.y) &&
                        (entry.bumper == nullptr || u.at("event") == entry.bumper));
    }
    EXPECT_TRUE(found) << hits.size() << " hits in the leg";
  }
}

// Fig 5.9: step 3 hits one cell twice with the right bumper (30, then 51), and the first pass through it
// afterwards lowers V once per stored entry, to 51 x 0.7 x 0.7 = 24.99.
TEST_F(Corridor, StepThreeCellRisesTo51AndFallsTo2499) {
  const auto updates = read_csv(*out_ / "updates.csv");
  const auto legs = read_csv(*out_ / "errands.csv");
  const std::vector<Row> hits = hits_in_leg(updates, legs, 2);
  ASSERT_EQ(hits.size(), 2u);
  const std::string cx = hits[0].at("cell_x");
  const std::string cy = hits[0].at("cell_y");
  for (const Row& hit : hits) {
    EXPECT_EQ(hit.at("event"), "hit_right");
    EXPECT_EQ(hit.at("cell_x"), cx);
    EXPECT_EQ(hit.at("cell_y"), cy);
  }
  EXPECT_NEAR(std::stod(hits[1].at("v_after")), 51.0, 1e-4);
  std::vector<Row> after;
  for (const Row& u : updates) {
    if (u.at("kind") != "increase" && u.at("cell_x") == cx && u.at("cell_y") == cy) after.push_back(u);
  }
  ASSERT_GE(after.size(), 2u);
  EXPECT_EQ(after[0].at("clock"), after[1].at("clock"));  // one pass
  EXPECT_NEAR(std::stod(after[0].at("v_after")), 35.7, 1e-4);
  EXPECT_NEAR(std::stod(after[1].at("v_after")), 24.99, 1e-4);
}

// The corridor's final memory and every update are exactly the golden ones (tools/update-goldens.sh).
TEST_F(Corridor, MatchesTheGoldens) {
  EXPECT_EQ(slurp(*out_ / "memory.txt"), slurp(kGolden / "corridor" / "memory.txt"));
  EXPECT_EQ(slurp(*out_ / "updates.csv"), slurp(kGolden / "corridor" / "updates.csv"));
}

// Experiment 1: trial 1 meets nothing, trial 2 hits the foot and still arrives, trial 3 does not hit it.
TEST(Experiment1, ThreeTrials) {
  const fs::path out = run("experiment1.yaml", "experiment1");
  const RemovedIfPassed cleanup{out};
  const auto legs = read_csv(out / "errands.csv");
  ASSERT_EQ(legs.size(), 5u);
  for (const Row& leg : legs) EXPECT_EQ(leg.at("status"), "done");
  EXPECT_EQ(legs[0].at("bumps"), "0");
  EXPECT_GE(std::stoi(legs[2].at("bumps")), 1);
  EXPECT_EQ(legs[4].at("bumps"), "0");
}

// The office week: the lunch crowd, the arrival and the box are learned by the hour; without conditioning
// they are met every day.
TEST(OfficeWeek, LearnsWhereAndWhen) {
  const fs::path learned = run("office_week.yaml", "office");
  const fs::path baseline = run("office_week.yaml", "office_baseline", "--set conditioning.enabled=false");
  const RemovedIfPassed cleanup{learned};
  const RemovedIfPassed cleanup_baseline{baseline};
  const auto days = read_csv(learned / "days.csv");
  const auto base = read_csv(baseline / "days.csv");
  ASSERT_EQ(days.size(), 5u);
  ASSERT_EQ(base.size(), 5u);
  const int monday = std::stoi(days.front().at("bumps"));
  const int friday = std::stoi(days.back().at("bumps"));
  EXPECT_GE(monday, 5);
  EXPECT_LE(friday, 0.3 * monday);
  EXPECT_GE(std::stoi(base.back().at("bumps")), 0.7 * std::stoi(base.front().at("bumps")));

  // The noon layer holds the lunch aisle; the 10:00 layer does not.
  const auto in_aisle = [](const Row& u) {
    const double x = (std::stoi(u.at("cell_x")) + 0.5) * 0.4;
    const double y = (std::stoi(u.at("cell_y")) + 0.5) * 0.4;
    return x > 12.0 && x < 24.5 && y > 3.5 && y < 6.5;
  };
  int noon = 0;
  int ten = 0;
  for (const Row& u : read_csv(learned / "updates.csv")) {
    if (u.at("kind") != "increase" || !in_aisle(u)) continue;
    const int hour = std::stoi(u.at("hour"));
    if (hour == 12) ++noon;
    if (hour == 10) ++ten;
  }
  EXPECT_GT(noon, 0);
  EXPECT_EQ(ten, 0);
}

// The office week's delivery box, in the workshop's door: the cells where the box was met fade on the days it
// is absent. For each hour layer of the morning, V of those cells is lower at the end of Wednesday
// than at the end of Tuesday, and lower at the end of Friday than at the end of Thursday.
TEST(OfficeWeek, TuesdayBoxFadesWhenAbsent) {
  const fs::path out = run("office_week.yaml", "office_box");
  const RemovedIfPassed cleanup{out};
  const auto updates = read_csv(out / "updates.csv");
  // The grid's origin and cell size, from the memory's "grid X Y SIZE COLS ROWS" line.
  std::istringstream memory(slurp(out / "memory.txt"));
  std::string line;
  double ox = 0.0, oy = 0.0, size = 0.0;
  while (std::getline(memory, line)) {
    if (line.starts_with("grid ")) std::istringstream(line.substr(5)) >> ox >> oy >> size;
  }
  ASSERT_GT(size, 0.0);
  const auto in_door = [&](const Row& u) {
    const double x = ox + (std::stoi(u.at("cell_x")) + 0.5) * size;
    const double y = oy + (std::stoi(u.at("cell_y")) + 0.5) * size;
    return std::abs(x - 23.75) < 0.8 && std::abs(y - 13.4) < 0.8;  // the box's door
  };
  // (layer, cell) -> V at the end of each weekday, for the cells the box was hit in on Tuesday morning.
  std::map<std::string, std::map<std::string, double>> v_by_day;
  for (const Row& u : updates) {
    const int hour = std::stoi(u.at("hour"));
    if (hour < 8 || hour > 11 || !in_door(u)) continue;
    const std::string key = u.at("hour") + ":" + u.at("cell_x") + "," + u.at("cell_y");
    if (u.at("weekday") == "Tue" && u.at("kind") == "increase") v_by_day[key];
    if (v_by_day.count(key) != 0) v_by_day[key][u.at("weekday")] = std::stod(u.at("v_after"));
  }
  ASSERT_GE(v_by_day.size(), 4u);  // one cell in each of the hours 8 to 11 at least
  for (auto& [key, v] : v_by_day) {
    SCOPED_TRACE(key);
    const double tue = v.at("Tue");
    const double wed = v.count("Wed") != 0 ? v.at("Wed") : tue;
    const double thu = v.count("Thu") != 0 ? v.at("Thu") : wed;
    const double fri = v.count("Fri") != 0 ? v.at("Fri") : thu;
    EXPECT_GT(tue, 0.0);
    EXPECT_LT(wed, tue);
    EXPECT_LT(fri, thu);
  }
}

}  // namespace
