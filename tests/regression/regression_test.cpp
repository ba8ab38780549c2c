// The thesis's experiments and the office week, run through the groundhog command, checked against what
// they must show (docs/experiments.md), with the corridor's memory and updates pinned by golden copies.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <optional>
#include <sstream>
#include <string>
#include <unistd.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <groundhog/conditioning/learning_model.h>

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

// The days of two runs, read; their folders go when the test has passed.
struct TwoRuns {
  RemovedIfPassed first_dir;
  RemovedIfPassed second_dir;
  std::vector<Row> first;
  std::vector<Row> second;
};

TwoRuns days_of(const fs::path& first, const fs::path& second) {
  return {{first}, {second}, read_csv(first / "days.csv"), read_csv(second / "days.csv")};
}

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

struct Cell {
  int x = 0;
  int y = 0;
  friend bool operator==(const Cell&, const Cell&) = default;
};

// The cell (0.4 m, origin (0, 0)) of a point of Table 5.2.
Cell cell_of(double x, double y) {
  return {static_cast<int>(std::floor(x / 0.4)), static_cast<int>(std::floor(y / 0.4))};
}

Cell cell_of(const Row& u) { return {std::stoi(u.at("cell_x")), std::stoi(u.at("cell_y"))}; }

bool within_one(const Cell& a, const Cell& b) { return std::abs(a.x - b.x) <= 1 && std::abs(a.y - b.y) <= 1; }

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

// Table 5.2 step by step: the thesis's cell and bumper, and what the corridor does here, first hit of each
// step's leg. Where the two differ the difference is known and explained in docs/experiments.md; a change
// of either shows here.
struct Step {
  int step;                  // the thesis's step; its leg is (step + 1) / 2
  double x, y;               // the thesis's cell centre
  const char* bumper;        // the thesis's bumper
  std::optional<Cell> cell;  // here; empty: no hit in the leg
  const char* here_bumper;   // here; "" when there is no hit
  int hits;                  // hits here in the leg
};
const Step kTable52[] = {
    {1, 1.40, 1.80, "hit_left", Cell{4, 5}, "hit_front", 4},
    {3, 1.80, 2.20, "hit_right", std::nullopt, "", 0},
    {5, 2.60, 1.80, "hit_right", Cell{5, 5}, "hit_right", 1},
    {7, 2.60, 2.20, "hit_left", Cell{6, 6}, "hit_left", 2},
    {9, 2.20, 1.80, "hit_front", Cell{4, 5}, "hit_front", 2},
};

// What docs/experiments.md claims of the match: cells exact, cells within one, bumpers as the table.
constexpr int kClaimedExact = 0;
constexpr int kClaimedWithinOne = 4;
constexpr int kClaimedBumpers = 3;

TEST_F(Corridor, EachStepOfTable52AsDocumented) {
  const auto updates = read_csv(*out_ / "updates.csv");
  const auto legs = read_csv(*out_ / "errands.csv");
  ASSERT_EQ(legs.size(), 6u);
  for (const Step& s : kTable52) {
    SCOPED_TRACE("step " + std::to_string(s.step));
    const std::vector<Row> hits = hits_in_leg(updates, legs, static_cast<std::size_t>(s.step + 1) / 2);
    EXPECT_EQ(static_cast<int>(hits.size()), s.hits);
    if (!s.cell) continue;
    ASSERT_FALSE(hits.empty());
    EXPECT_EQ(cell_of(hits.front()), *s.cell);
    EXPECT_EQ(hits.front().at("event"), s.here_bumper);
  }
}

// How a corridor run's first hit of each step matches Table 5.2.
struct Match {
  int exact = 0;
  int within_one = 0;
  int bumpers = 0;
  int hits = 0;  // in the whole route
};

Match match_table52(const fs::path& out) {
  const auto updates = read_csv(out / "updates.csv");
  const auto legs = read_csv(out / "errands.csv");
  Match m;
  for (const Row& leg : legs) m.hits += std::stoi(leg.at("bumps"));
  for (const Step& s : kTable52) {
    const std::vector<Row> hits = hits_in_leg(updates, legs, static_cast<std::size_t>(s.step + 1) / 2);
    if (hits.empty()) continue;
    const Cell thesis = cell_of(s.x, s.y);
    m.exact += cell_of(hits.front()) == thesis ? 1 : 0;
    m.within_one += within_one(cell_of(hits.front()), thesis) ? 1 : 0;
    m.bumpers += hits.front().at("event") == s.bumper ? 1 : 0;
  }
  std::printf("Table 5.2: %d of 5 cells exact, %d within one cell, %d of 5 bumpers; %d hits\n", m.exact,
              m.within_one, m.bumpers, m.hits);
  return m;
}

// The match counts, reported, and no fewer than the docs claim.
TEST_F(Corridor, MatchesTable52AsOftenAsClaimed) {
  const Match m = match_table52(*out_);
  RecordProperty("exact", m.exact);
  RecordProperty("within_one", m.within_one);
  RecordProperty("bumpers", m.bumpers);
  EXPECT_GE(m.exact, kClaimedExact);
  EXPECT_GE(m.within_one, kClaimedWithinOne);
  EXPECT_GE(m.bumpers, kClaimedBumpers);
  EXPECT_EQ(m.hits, 9);
}

// Placing events from the pose when sensed (the option) matches as often, with twice the hits.
TEST(CorridorSensedPose, MatchesAsOftenWithMoreHits) {
  const fs::path out = run("corridor.yaml", "corridor_sensed", "--set conditioning.event_pose=sensed");
  const RemovedIfPassed cleanup{out};
  const Match m = match_table52(out);
  EXPECT_EQ(m.exact, 0);
  EXPECT_EQ(m.within_one, 4);
  EXPECT_EQ(m.bumpers, 3);
  EXPECT_EQ(m.hits, 18);
}

// Fig 5.9: a cell met twice (30, then 51, two stored entries) falls to 24.99 on the next pass, one decrease
// per stored entry in one tick, 51 x 0.7 x 0.7, and to 12.25 on the pass after. Here the cell is step 1's,
// and the first pass comes as the robot goes round the box in the same leg (docs/experiments.md).
TEST_F(Corridor, TwiceHitCellFallsTo2499InOnePass) {
  const auto updates = read_csv(*out_ / "updates.csv");
  const auto legs = read_csv(*out_ / "errands.csv");
  const std::vector<Row> hits = hits_in_leg(updates, legs, 1);
  const auto twice = std::find_if(hits.begin(), hits.end(), [](const Row& u) {
    return std::abs(std::stod(u.at("v_after")) - 51.0) < 1e-4;
  });
  ASSERT_NE(twice, hits.end());
  const Cell cell = cell_of(*twice);
  std::vector<Row> after;
  for (const Row& u : updates) {
    if (u.at("kind") == "decrease" && cell_of(u) == cell &&
        seconds(u.at("clock")) > seconds(twice->at("clock")))
      after.push_back(u);
  }
  ASSERT_GE(after.size(), 4u);
  EXPECT_EQ(after[0].at("clock"), after[1].at("clock"));  // one pass
  EXPECT_NEAR(std::stod(after[0].at("v_after")), 35.7, 1e-4);
  EXPECT_NEAR(std::stod(after[1].at("v_after")), 24.99, 1e-4);
  EXPECT_LE(seconds(after[0].at("clock")), seconds(legs.at(0).at("end")));  // still in steps 1-2
  EXPECT_EQ(after[2].at("clock"), after[3].at("clock"));                    // the next pass
  EXPECT_NEAR(std::stod(after[3].at("v_after")), 12.2451, 1e-4);
}

// The corridor's final memory and every update are exactly the golden ones (tools/update-goldens.sh).
TEST_F(Corridor, MatchesTheGoldens) {
  EXPECT_EQ(slurp(*out_ / "memory.txt"), slurp(kGolden / "corridor" / "memory.txt"));
  EXPECT_EQ(slurp(*out_ / "updates.csv"), slurp(kGolden / "corridor" / "updates.csv"));
}

// Every increase of a shipped scenario re-derives from its own row: eq. 4.2 from robot_x, robot_y,
// robot_theta_deg (the tick's pose) gives event_x, event_y, and that point's cell is the row's.
class EveryIncrease : public ::testing::TestWithParam<const char*> {};

TEST_P(EveryIncrease, RederivesFromItsOwnColumns) {
  const fs::path out = run(GetParam(), std::string("rederive_") + fs::path(GetParam()).stem().string());
  const RemovedIfPassed cleanup{out};
  const groundhog::testing::GridLine grid = groundhog::testing::read_grid_line(out / "memory.txt");
  ASSERT_GT(grid.cell_size, 0.0);
  const std::map<std::string, double> angle = {{"hit_left", 45.0}, {"hit_right", -45.0}};
  int increases = 0;
  for (const Row& u : read_csv(out / "updates.csv")) {
    if (u.at("kind") != "increase") continue;
    ++increases;
    SCOPED_TRACE(u.at("weekday") + " " + u.at("clock") + " " + u.at("event"));
    const double theta =
        (std::stod(u.at("robot_theta_deg")) + (angle.count(u.at("event")) ? angle.at(u.at("event")) : 0.0)) *
        std::numbers::pi / 180.0;
    const double x = std::stod(u.at("event_x"));
    const double y = std::stod(u.at("event_y"));
    EXPECT_NEAR(x, std::stod(u.at("robot_x")) + 0.25 * std::cos(theta), 1e-9);
    EXPECT_NEAR(y, std::stod(u.at("robot_y")) + 0.25 * std::sin(theta), 1e-9);
    EXPECT_EQ(std::stoi(u.at("cell_x")), static_cast<int>(std::floor((x - grid.origin_x) / grid.cell_size)));
    EXPECT_EQ(std::stoi(u.at("cell_y")), static_cast<int>(std::floor((y - grid.origin_y) / grid.cell_size)));
  }
  EXPECT_GT(increases, 0);
}

INSTANTIATE_TEST_SUITE_P(ShippedScenarios, EveryIncrease,
                         ::testing::Values("corridor.yaml", "experiment1.yaml", "office_week.yaml",
                                           "gdc_week.yaml"),
                         [](const auto& param_info) { return fs::path(param_info.param).stem().string(); });

// Experiment 1: trial 1 meets nothing, trial 2 hits the foot and still arrives, trial 3 does not hit it.
// With the thesis's rule the body clips the foot from the cells beside the remembered one, seven hits in
// trial 2; with the cost spread over the robot's radius (an option), one.
TEST(Experiment1, ThreeTrials) {
  const fs::path out = run("experiment1.yaml", "experiment1");
  const RemovedIfPassed cleanup{out};
  const auto legs = read_csv(out / "errands.csv");
  ASSERT_EQ(legs.size(), 5u);
  for (const Row& leg : legs) EXPECT_EQ(leg.at("status"), "done");
  EXPECT_EQ(legs[0].at("bumps"), "0");
  EXPECT_EQ(legs[2].at("bumps"), "7");
  EXPECT_EQ(legs[4].at("bumps"), "0");
}

TEST(Experiment1, SpreadCostMeetsTheFootOnce) {
  const fs::path out = run("experiment1.yaml", "experiment1_spread", "--set planner.spread_learned=true");
  const RemovedIfPassed cleanup{out};
  const auto legs = read_csv(out / "errands.csv");
  ASSERT_EQ(legs.size(), 5u);
  EXPECT_EQ(legs[2].at("bumps"), "1");
  EXPECT_EQ(legs[4].at("bumps"), "0");
}

// What a command prints on its standard output.
std::string printed_by(const std::string& command) {
  std::FILE* pipe = ::popen((command + " </dev/null").c_str(), "r");
  EXPECT_NE(pipe, nullptr);
  if (pipe == nullptr) return "";
  std::string printed;
  char buffer[4096];
  while (std::fgets(buffer, sizeof buffer, pipe) != nullptr) printed += buffer;
  EXPECT_EQ(::pclose(pipe), 0) << command;
  return printed;
}

// docs/experiments.md: on the real floor, unknown space kept out of by the planner only leaves Box2D
// 16,489 rectangles of the map's solid cells; with unknown space solid, 24,150.
TEST(GdcMap, UnknownSpaceForThePlannerOnlyMakesFewerRectangles) {
  const std::string validate = std::string(GROUNDHOG_BINARY) + " validate ";
  EXPECT_THAT(printed_by(validate + (kScenarios / "gdc_week.yaml").string()),
              ::testing::HasSubstr("solid as 16489 rectangles"));
  const fs::path solid = fs::path(::testing::TempDir()) /
                         ("groundhog_regression_gdc_solid_" + std::to_string(::getpid()) + ".yaml");
  std::ofstream(solid) << "robot: {start: [-7.4, -8.5]}\nworld: {map: "
                       << (kScenarios.parent_path() / "assets" / "maps" / "utexas_gdc_3.yaml").string()
                       << ", unknown_space: solid}\n";
  EXPECT_THAT(printed_by(validate + solid.string()), ::testing::HasSubstr("solid as 24150 rectangles"));
  fs::remove(solid);
}

// The README's quick start shows what `groundhog run scenarios/office_week.yaml` prints first.
TEST(Readme, QuickStartLineIsTheOfficeWeeksOwn) {
  const fs::path out =
      fs::path(::testing::TempDir()) / ("groundhog_regression_readme_" + std::to_string(::getpid()));
  fs::remove_all(out);
  const std::string command = std::string(GROUNDHOG_BINARY) + " run " +
                              (kScenarios / "office_week.yaml").string() + " --out " + out.string() +
                              " </dev/null 2>/dev/null";
  std::FILE* pipe = ::popen(command.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string printed;
  char buffer[4096];
  while (std::fgets(buffer, sizeof buffer, pipe) != nullptr) printed += buffer;
  EXPECT_EQ(::pclose(pipe), 0);
  const RemovedIfPassed cleanup{out};
  const std::string first = printed.substr(0, printed.find('\n'));
  ASSERT_FALSE(first.empty());
  EXPECT_NE(slurp(fs::path(GROUNDHOG_SOURCE_DIR) / "README.md").find("\n" + first + "\n"), std::string::npos)
      << first;
}

// The most events of one kind placed in one conditioning cell during one errand of a run, from its
// errands.csv and events.csv.
int most_of_a_kind_in_a_cell(const fs::path& out) {
  const auto events = read_csv(out / "events.csv");
  int most = 0;
  for (const Row& errand : read_csv(out / "errands.csv")) {
    const int from = seconds(errand.at("start"));
    const int to = seconds(errand.at("end"));
    std::map<std::string, int> count;
    for (const Row& e : events) {
      const int t = seconds(e.at("clock"));
      if (e.at("day") != errand.at("day") || t < from || t > to) continue;
      most = std::max(most, ++count[e.at("event") + " " + e.at("cell_x") + "," + e.at("cell_y")]);
    }
  }
  return most;
}

// docs/experiments.md, real worlds: learning on, a kind of hurt falls from Monday to Friday and stays below
// the memoryless baseline's on Tuesday to Friday.
void expect_falls_below_baseline(const std::vector<Row>& days, const std::vector<Row>& base,
                                 const std::string& kind) {
  ASSERT_EQ(days.size(), 5u);
  ASSERT_EQ(base.size(), 5u);
  EXPECT_LT(std::stoi(days[4].at(kind)), std::stoi(days[0].at(kind))) << kind << ", Friday against Monday";
  for (std::size_t d = 1; d < 5; ++d) {
    EXPECT_LT(std::stoi(days[d].at(kind)), std::stoi(base[d].at(kind)))
        << kind << " on " << days[d].at("weekday") << ", against the baseline";
  }
}

// A week of a scenario with learning on and its memoryless baseline, for a seed.
class WeekAgainstBaseline : public ::testing::TestWithParam<int> {
 protected:
  virtual std::string scenario() const = 0;
  fs::path learned() const { return run_seed("learned", ""); }
  fs::path baseline() const { return run_seed("baseline", "--set conditioning.enabled=false"); }

  // The learned week's days first, the baseline's second.
  TwoRuns both_weeks() const { return days_of(learned(), baseline()); }

  // Each kind of hurt falls from Monday to Friday and stays below the baseline's on Tuesday to Friday.
  void expect_hurt_falls_below_baseline(std::initializer_list<const char*> kinds) const {
    const TwoRuns weeks = both_weeks();
    for (const char* kind : kinds) expect_falls_below_baseline(weeks.first, weeks.second, kind);
  }
  // No errand of the learned week meets one hurt more than five times in one cell; returns its days.
  std::vector<Row> expect_at_most_five_of_a_kind_in_a_cell() const {
    const fs::path out = learned();
    const RemovedIfPassed cleanup{out};
    EXPECT_LE(most_of_a_kind_in_a_cell(out), 5);
    return read_csv(out / "days.csv");
  }

 private:
  fs::path run_seed(const std::string& name, const std::string& args) const {
    const std::string seed = std::to_string(GetParam());
    const std::string stem = fs::path(scenario()).stem().string();
    return run(scenario(), stem + "_" + name + "_seed" + seed,
               "--seed " + seed + " --set pictures.vmaps=none --set pictures.learning_curve=false " + args);
  }
};

// docs/benchmarks.md: world.skip_free_steps (the default) leaves each shipped scenario's week as Box2D
// stepping every step makes it, to the byte: the days, errands, events, updates and memory.
TEST(FreeSteps, ShippedWeeksAreThoseOfStepsEveryStep) {
  for (const std::string name : {"corridor", "experiment1", "office_week", "gdc_week"}) {
    SCOPED_TRACE(name);
    const std::string quiet = "--set pictures.vmaps=none --set pictures.learning_curve=false ";
    const fs::path free = run(name + ".yaml", name + "_free", quiet);
    const fs::path exact = run(name + ".yaml", name + "_exact", quiet + "--set world.skip_free_steps=false");
    const RemovedIfPassed removed[] = {{exact}, {free}};
    for (const char* file : {"days.csv", "errands.csv", "events.csv", "updates.csv", "memory.txt"}) {
      EXPECT_EQ(slurp(exact / file), slurp(free / file)) << file;
    }
  }
}

// docs/benchmarks.md: office_week's Monday in runs (world.free_run_steps: 6) does what it does step by step
// within the margin stated there, on eight seeds: every errand done, the same wheel drops, and as many
// bumps within a third over the eight days (seed to seed, a Monday's bumps vary more than that either way).
TEST(FreeRuns, OfficeMondaysAreThoseOfSteps) {
  const std::string quiet = "--days 1 --set pictures.vmaps=none --set pictures.learning_curve=false ";
  int bumps_stepped = 0;
  int bumps_in_runs = 0;
  int other_distance = 0;
  for (int seed = 1; seed <= 8; ++seed) {
    SCOPED_TRACE(seed);
    const std::string args = quiet + "--seed " + std::to_string(seed);
    const TwoRuns runs =
        days_of(run("office_week.yaml", "monday_steps", args),
                run("office_week.yaml", "monday_runs", args + " --set world.free_run_steps=6"));
    const Row& stepped = runs.first.at(0);
    const Row& in_runs = runs.second.at(0);
    EXPECT_EQ(stepped.at("errands_ok"), stepped.at("errands"));
    EXPECT_EQ(in_runs.at("errands_ok"), stepped.at("errands_ok"));
    EXPECT_EQ(in_runs.at("dangers"), stepped.at("dangers"));
    bumps_stepped += std::stoi(stepped.at("bumps"));
    bumps_in_runs += std::stoi(in_runs.at("bumps"));
    other_distance += in_runs.at("distance_m") != stepped.at("distance_m") ? 1 : 0;
  }
  EXPECT_NEAR(bumps_in_runs, bumps_stepped, bumps_stepped / 3.0);
  EXPECT_GT(other_distance, 0) << "runs are not the same motion: the metres driven should differ";
}

// docs/models.md: on the office week's Monday the thesis's rule learns the stair edge afresh in every hour
// layer from 08 to 17 (10 wheel drops); rw_compound's place cue carries the first to every hour, so that it
// has at most a third of them.
TEST(Models, CompoundLearnsTheStairEdgeOnce) {
  const std::string args = "--days 1 --set pictures.vmaps=none --set pictures.learning_curve=false ";
  const TwoRuns runs =
      days_of(run("office_week.yaml", "monday_thesis", args),
              run("office_week.yaml", "monday_compound", args + "--set learning.model=rw_compound"));
  const int thesis = std::stoi(runs.first.at(0).at("dangers"));
  const int compound = std::stoi(runs.second.at(0).at("dangers"));
  EXPECT_EQ(thesis, 10);
  EXPECT_LE(3 * compound, thesis);
  EXPECT_EQ(runs.second.at(0).at("errands_ok"), runs.second.at(0).at("errands"));
}

// docs/models.md's table of the office week: each model's bumps and wheel drops a day, seed 7, as the
// week's days.csv has them. A change of what a model does changes the table, on purpose.
TEST(Models, OfficeWeekOfEachModelIsTheDocsTable) {
  const std::string docs = slurp(fs::path(GROUNDHOG_SOURCE_DIR) / "docs" / "models.md");
  const std::size_t section = docs.find("## On the office week");
  ASSERT_NE(section, std::string::npos);
  std::istringstream lines(docs.substr(section));
  int models = 0;
  for (std::string line; std::getline(lines, line);) {
    if (!line.starts_with("| `")) continue;
    const std::string model = line.substr(3, line.find('`', 3) - 3);
    SCOPED_TRACE(model);
    const fs::path out =
        run("office_week.yaml", "week_" + model,
            "--set pictures.vmaps=none --set pictures.learning_curve=false --set learning.model=" + model);
    const RemovedIfPassed removed{out};
    const std::vector<Row> days = read_csv(out / "days.csv");
    ASSERT_EQ(days.size(), 5u);
    std::istringstream cells(line);
    std::string cell;
    std::getline(cells, cell, '|');  // before the first bar
    std::getline(cells, cell, '|');  // the model
    for (const Row& day : days) {
      std::getline(cells, cell, '|');
      EXPECT_EQ(cell, " " + day.at("bumps") + " + " + day.at("dangers") + " ") << day.at("weekday");
    }
    ++models;
  }
  EXPECT_EQ(models, static_cast<int>(groundhog::conditioning::kAllModelKinds.size()));
}

// docs/scenarios.md: world.lazy_map_fixtures (only the map's rectangles near the robot as Box2D fixtures)
// leaves each shipped scenario's week as all fixtures make it, to the byte.
TEST(LazyMapFixtures, ShippedWeeksAreThoseWithAllFixtures) {
  for (const std::string name : {"corridor", "experiment1", "office_week", "gdc_week"}) {
    SCOPED_TRACE(name);
    const std::string quiet = "--set pictures.vmaps=none --set pictures.learning_curve=false ";
    const fs::path all = run(name + ".yaml", name + "_all_fixtures", quiet);
    const fs::path lazy =
        run(name + ".yaml", name + "_lazy_fixtures", quiet + "--set world.lazy_map_fixtures=true");
    const RemovedIfPassed removed[] = {{lazy}, {all}};
    for (const char* file : {"days.csv", "errands.csv", "events.csv", "updates.csv", "memory.txt"}) {
      EXPECT_EQ(slurp(all / file), slurp(lazy / file)) << file;
    }
  }
}

// docs/sensors.md: on the depot's map, with "I approach something" on and no learning, the shelves the map
// shows raise about 200 approaches a day; looking only at what the map does not explain, a handful.
TEST(OfficeWeekDepth, IgnoringTheMapLeavesAHandfulOfApproaches) {
  const std::string common =
      "--set interpreter.approach_events=true --set conditioning.enabled=false "
      "--set pictures.vmaps=none --set pictures.learning_curve=false ";
  const TwoRuns runs =
      days_of(run("office_week.yaml", "depth_all", common + "--set interpreter.ignore_mapped=false"),
              run("office_week.yaml", "depth_unmapped", common + "--set interpreter.ignore_mapped=true"));
  const std::vector<Row>& days_all = runs.first;
  const std::vector<Row>& days_unmapped = runs.second;
  ASSERT_EQ(days_all.size(), 5u);
  ASSERT_EQ(days_unmapped.size(), 5u);
  for (std::size_t d = 0; d < 5; ++d) {
    SCOPED_TRACE(d);
    EXPECT_GE(std::stoi(days_all[d].at("approaches")), 150);
    EXPECT_LE(std::stoi(days_unmapped[d].at("approaches")), 10);
  }
}

// docs/sensors.md: on a real SLAM map with nobody in it, a day of errands raises no depth event of either
// kind once the rules ignore what the map explains; by the thesis's rule the map itself raises dozens.
TEST(RealMapDepth, NobodyThereRaisesNoDepthEvent) {
  const std::string scenario =
      (fs::path(GROUNDHOG_TEST_DATA_DIR) / "scenarios" / "ekumen_errands.yaml").string();
  const TwoRuns runs = days_of(run(scenario, "ekumen_all"),
                               run(scenario, "ekumen_unmapped", "--set interpreter.ignore_mapped=true"));
  const std::vector<Row>& day_all = runs.first;
  const std::vector<Row>& day_unmapped = runs.second;
  ASSERT_EQ(day_all.size(), 1u);
  ASSERT_EQ(day_unmapped.size(), 1u);
  EXPECT_GE(std::stoi(day_all[0].at("approaches")) + std::stoi(day_all[0].at("approached")), 50);
  EXPECT_EQ(day_unmapped[0].at("approaches"), "0");
  EXPECT_EQ(day_unmapped[0].at("approached"), "0");
  EXPECT_EQ(day_unmapped[0].at("errands_ok"), day_unmapped[0].at("errands"));
}

// The office week over its own seed and three others: each meets what docs/experiments.md claims.
class OfficeWeek : public WeekAgainstBaseline {
 protected:
  std::string scenario() const override { return "office_week.yaml"; }
};

// The lunch crowd, the arrival and the box are learned by the hour: Friday has at most 30 % of Monday's
// bumps; without conditioning they are met every day, Friday at least 70 % of Monday.
TEST_P(OfficeWeek, BumpsFallOnlyWithConditioning) {
  const TwoRuns weeks = both_weeks();
  const std::vector<Row>& days = weeks.first;
  const std::vector<Row>& base = weeks.second;
  ASSERT_EQ(days.size(), 5u);
  ASSERT_EQ(base.size(), 5u);
  const int monday = std::stoi(days.front().at("bumps"));
  EXPECT_GE(monday, 5);
  EXPECT_LE(std::stoi(days.back().at("bumps")), 0.3 * monday);
  EXPECT_GE(std::stoi(base.back().at("bumps")), 0.7 * std::stoi(base.front().at("bumps")));
  // The stair edge is learned on Monday: no wheel drop afterwards.
  for (std::size_t d = 1; d < days.size(); ++d)
    EXPECT_EQ(days[d].at("dangers"), "0") << days[d].at("weekday");
}

// The noon layer holds the lunch aisle; the 10:00 layer does not.
TEST_P(OfficeWeek, NoonLayerHoldsTheLunchAisle) {
  const fs::path out = learned();
  const RemovedIfPassed cleanup{out};
  const groundhog::testing::GridLine grid = groundhog::testing::read_grid_line(out / "memory.txt");
  ASSERT_GT(grid.cell_size, 0.0);
  const auto in_aisle = [&](const Row& u) {
    const double x = grid.origin_x + (std::stoi(u.at("cell_x")) + 0.5) * grid.cell_size;
    const double y = grid.origin_y + (std::stoi(u.at("cell_y")) + 0.5) * grid.cell_size;
    return x > 12.0 && x < 24.5 && y > 3.5 && y < 6.5;
  };
  int noon = 0;
  int ten = 0;
  for (const Row& u : read_csv(out / "updates.csv")) {
    if (u.at("kind") != "increase" || !in_aisle(u)) continue;
    const int hour = std::stoi(u.at("hour"));
    if (hour == 12) ++noon;
    if (hour == 10) ++ten;
  }
  EXPECT_GT(noon, 0);
  EXPECT_EQ(ten, 0);
}

// The delivery box, in the workshop's door: the cells where it was met on Tuesday morning fade on the days
// it is absent. For each hour layer of the morning, V of those cells is lower at the end of Wednesday than
// at the end of Tuesday, and lower at the end of Friday than at the end of Thursday.
TEST_P(OfficeWeek, TuesdayBoxFadesWhenAbsent) {
  const fs::path out = learned();
  const RemovedIfPassed cleanup{out};
  const auto updates = read_csv(out / "updates.csv");
  const groundhog::testing::GridLine grid = groundhog::testing::read_grid_line(out / "memory.txt");
  ASSERT_GT(grid.cell_size, 0.0);
  const auto in_door = [&](const Row& u) {
    const double x = grid.origin_x + (std::stoi(u.at("cell_x")) + 0.5) * grid.cell_size;
    const double y = grid.origin_y + (std::stoi(u.at("cell_y")) + 0.5) * grid.cell_size;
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

// Real worlds (docs/experiments.md): bumps and wheel drops fall from Monday to Friday and stay below the
// memoryless week's on Tuesday to Friday.
TEST_P(OfficeWeek, HurtFallsBelowTheMemorylessWeek) {
  expect_hurt_falls_below_baseline({"bumps", "dangers"});
}

// No errand of the office week meets one hurt more than five times in one cell.
TEST_P(OfficeWeek, NoErrandHurtMoreThanFiveTimesInOneCell) { expect_at_most_five_of_a_kind_in_a_cell(); }

// docs/outputs.md: a day's driven length over the static map's shortest can come out a little under 1, the
// robot cutting the grid path's corners and stopping within the goal's tolerance; in the office week each
// day's lies within 0.95 to 1.05.
TEST_P(OfficeWeek, PathOverShortestStaysNearOne) {
  const fs::path out = learned();
  const RemovedIfPassed cleanup{out};
  const std::vector<Row> days = read_csv(out / "days.csv");
  ASSERT_EQ(days.size(), 5u);
  for (const Row& day : days) {
    const double ratio = std::stod(day.at("path_over_shortest"));
    EXPECT_GE(ratio, 0.95) << day.at("weekday");
    EXPECT_LE(ratio, 1.05) << day.at("weekday");
  }
}

// Real worlds (docs/experiments.md): gdc_week, a week on a real floor mapped by laser SLAM.
class GdcWeek : public WeekAgainstBaseline {
 protected:
  std::string scenario() const override { return "gdc_week.yaml"; }
};

// Bumps and wheel drops fall from Monday to Friday and stay below the memoryless week's on Tuesday to
// Friday.
TEST_P(GdcWeek, HurtFallsBelowTheMemorylessWeek) { expect_hurt_falls_below_baseline({"bumps", "dangers"}); }

// No errand meets one hurt more than five times in one cell, and every errand is done.
TEST_P(GdcWeek, NoErrandHurtMoreThanFiveTimesInOneCell) {
  for (const Row& day : expect_at_most_five_of_a_kind_in_a_cell())
    EXPECT_EQ(day.at("errands_ok"), day.at("errands")) << day.at("weekday");
}

INSTANTIATE_TEST_SUITE_P(Seeds, GdcWeek, ::testing::Values(11, 1, 4),
                         [](const auto& param_info) { return "seed" + std::to_string(param_info.param); });

// Real worlds: a small flat with a cat in its only door and drifting odometry (tests/data/scenarios).
class NoisyFlat : public WeekAgainstBaseline {
 protected:
  std::string scenario() const override {
    return (fs::path(GROUNDHOG_TEST_DATA_DIR) / "scenarios" / "flat_noisy.yaml").string();
  }
};

// Bumps fall from Monday to Friday and stay below the memoryless week's on Tuesday to Friday.
TEST_P(NoisyFlat, BumpsFallBelowTheMemorylessWeek) { expect_hurt_falls_below_baseline({"bumps"}); }

// No errand meets one hurt more than five times in one cell.
TEST_P(NoisyFlat, NoErrandHurtMoreThanFiveTimesInOneCell) { expect_at_most_five_of_a_kind_in_a_cell(); }

INSTANTIATE_TEST_SUITE_P(Seeds, NoisyFlat, ::testing::Values(1, 2, 3, 4),
                         [](const auto& param_info) { return "seed" + std::to_string(param_info.param); });

INSTANTIATE_TEST_SUITE_P(Seeds, OfficeWeek, ::testing::Values(7, 1, 2, 3),
                         [](const auto& param_info) { return "seed" + std::to_string(param_info.param); });

}  // namespace
