// The groundhog command as a user runs it: exit codes, messages, and the files a run writes.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <numbers>
#include <set>
#include <sstream>
#include <string_view>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <groundhog/io/text_format.h>

#include "app/cli_support.h"
#include "support/output_files.h"

namespace {

using groundhog::testing::groundhog;
using groundhog::testing::png_width;
using groundhog::testing::read_csv;
using groundhog::testing::Result;
using groundhog::testing::scratch;
using groundhog::testing::slurp;

namespace fs = std::filesystem;
using ::testing::HasSubstr;

const fs::path kScenarios = fs::path(GROUNDHOG_SOURCE_DIR) / "scenarios";

// --version prints the version and succeeds.
TEST(Cli, PrintsItsVersion) {
  const Result r = groundhog("--version");
  EXPECT_EQ(r.code, 0);
  EXPECT_THAT(r.out, HasSubstr("groundhog 0."));
}

// No command, or an unknown option, is a usage error: exit 2.
TEST(Cli, UsageErrorsExitTwo) {
  EXPECT_EQ(groundhog("").code, 2);
  EXPECT_EQ(groundhog("run " + (kScenarios / "corridor.yaml").string() + " --no-such-option").code, 2);
  EXPECT_EQ(groundhog("run " + (kScenarios / "corridor.yaml").string() + " --days 0").code, 2);
}

// A scenario that does not exist: exit 2, the file named.
TEST(Cli, MissingScenarioExitsTwo) {
  const Result r = groundhog("run no/such/scenario.yaml");
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("no/such/scenario.yaml: cannot open"));
}

// A bad --set key or value is checked like the file: exit 2, the key named, nothing written.
TEST(Cli, BadOverridesExitTwoAndWriteNothing) {
  const fs::path out = scratch("bad_set") / "out";
  const std::string scenario = (kScenarios / "corridor.yaml").string();
  Result r = groundhog("run " + scenario + " --out " + out.string() + " --set conditioning.enabeld=false");
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("conditioning.enabeld: unknown key"));
  r = groundhog("run " + scenario + " --out " + out.string() + " --set conditioning.enabled=maybe");
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("conditioning.enabled: must be true or false"));
  r = groundhog("run " + scenario + " --out " + out.string() + " --set no_equals_sign");
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("expected KEY=VALUE"));
  EXPECT_FALSE(fs::exists(out));
}

// validate accepts the shipped scenarios and refuses a broken one with exit 2.
TEST(Cli, ValidateChecksFiles) {
  const Result ok = groundhog("validate " + (kScenarios / "corridor.yaml").string() + " " +
                              (kScenarios / "office_week.yaml").string() + " " +
                              (kScenarios / "experiment1.yaml").string());
  EXPECT_EQ(ok.code, 0) << ok.err;
  // The office week's map, as the depot's image holds it.
  EXPECT_THAT(ok.out, HasSubstr("  map: 604 x 307 px of 0.05 m (30.2 x 15.35 m from (0, 0)): 96.8 % free, "
                                "3.2 % occupied, 0.0 % unknown, solid as 1322 rectangles\n"));
  // The Cartographer room, as assets/README.md gives its cells.
  const Result room = groundhog(
      "validate " + (fs::path(GROUNDHOG_TEST_DATA_DIR) / "scenarios" / "ekumen_errands.yaml").string());
  EXPECT_EQ(room.code, 0) << room.err;
  EXPECT_THAT(room.out, HasSubstr("36.3 % free, 4.4 % occupied, 59.3 % unknown"));
  const Result bad =
      groundhog("validate " + (fs::path(GROUNDHOG_TEST_DATA_DIR) / "invalid" / "unknown_key.yaml").string());
  EXPECT_EQ(bad.code, 2);
  EXPECT_THAT(bad.err, HasSubstr("unknown_key.yaml:4:1: robt: unknown key"));
}

// A corrupt memory given to --memory-in: exit 2, nothing written.
TEST(Cli, CorruptMemoryExitsTwoAndWritesNothing) {
  const fs::path dir = scratch("corrupt_memory");
  std::ofstream(dir / "memory.txt") << "groundhog-memory 1\ngrid 0 0 0.4 10 10\n";
  const Result r = groundhog("run " + (kScenarios / "corridor.yaml").string() + " --out " +
                             (dir / "out").string() + " --memory-in " + (dir / "memory.txt").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("memory.txt:2: truncated"));
  EXPECT_FALSE(fs::exists(dir / "out"));
}

// render redraws a saved memory over its scenario, and refuses a corrupt one with exit 2, drawing nothing.
TEST(Cli, RenderDrawsAMemoryAndRefusesACorruptOne) {
  const fs::path dir = scratch("render");
  const std::string scenario = (kScenarios / "corridor.yaml").string();
  ASSERT_EQ(groundhog("run " + scenario + " --quiet --out " + (dir / "run").string()).code, 0);
  const Result ok = groundhog("render " + (dir / "run" / "memory.txt").string() + " --scenario " + scenario +
                              " --out " + (dir / "pictures").string());
  EXPECT_EQ(ok.code, 0) << ok.err;
  EXPECT_TRUE(fs::exists(dir / "pictures" / "vmap_h10.png"));
  std::ofstream(dir / "corrupt.txt")
      << "groundhog-memory 1\ngrid 0 0 0.4 10 10\nkeying hour_of_day\nlayer 10\n"
         "cell 3 5 150 hit_left\nend 1\n";
  const Result bad = groundhog("render " + (dir / "corrupt.txt").string() + " --scenario " + scenario +
                               " --out " + (dir / "none").string());
  EXPECT_EQ(bad.code, 2);
  EXPECT_THAT(bad.err, HasSubstr("corrupt.txt:5: V must be in 0..100, not 150"));
  EXPECT_FALSE(fs::exists(dir / "none"));
}

// render into a folder it cannot create is bad input: exit 2, --out named.
TEST(Cli, RenderRefusesAnOutFolderItCannotCreate) {
  const fs::path dir = scratch("render_out");
  const std::string scenario = (kScenarios / "corridor.yaml").string();
  ASSERT_EQ(groundhog("run " + scenario + " --quiet --out " + (dir / "run").string()).code, 0);
  std::ofstream(dir / "file") << "x";
  const Result r = groundhog("render " + (dir / "run" / "memory.txt").string() + " --scenario " + scenario +
                             " --out " + (dir / "file" / "pictures").string());
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_THAT(r.err,
              HasSubstr("--out " + (dir / "file" / "pictures").string() + ": cannot create the folder"));
}

// `groundhog render` draws the scenario's pictures.view: a 2 m square of the corridor comes out narrower
// than the whole corridor at the same largest scale.
TEST(Cli, RenderDrawsTheScenariosView) {
  const fs::path dir = scratch("render_view");
  const fs::path scenario = kScenarios / "corridor.yaml";
  ASSERT_EQ(groundhog("run " + scenario.string() + " --quiet --out " + (dir / "run").string()).code, 0);
  const fs::path viewed = dir / "viewed.yaml";
  std::ofstream(viewed) << slurp(scenario) << "\npictures: {view: {min: [0, 0], max: [2, 2]}}\n";
  const std::string memory = (dir / "run" / "memory.txt").string();
  ASSERT_EQ(groundhog("render " + memory + " --scenario " + scenario.string() + " --hour 10 --out " +
                      (dir / "whole").string())
                .code,
            0);
  ASSERT_EQ(groundhog("render " + memory + " --scenario " + viewed.string() + " --hour 10 --out " +
                      (dir / "view").string())
                .code,
            0);
  const std::uint32_t whole = png_width(dir / "whole" / "vmap_h10.png");
  const std::uint32_t view = png_width(dir / "view" / "vmap_h10.png");
  EXPECT_GT(view, 0u);
  EXPECT_LT(view, whole);
}

// A day of the office: evaluation.csv counts the hurt days.csv counts (bumps, dangers, "approaches me"),
// scores every reachable cell in each hour of the errands, and finds the robot near people.
TEST(Cli, EvaluationCountsTheDaysHurtAndScoresEachWorkingHour) {
  const fs::path out = scratch("evaluated");
  const Result r = groundhog("run " + (kScenarios / "office_week.yaml").string() +
                             " --days 1 --quiet --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  const auto days = read_csv(out / "days.csv");
  const auto evaluated = read_csv(out / "evaluation.csv");
  ASSERT_EQ(evaluated.size(), 1u);
  ASSERT_EQ(days.size(), 1u);
  EXPECT_EQ(std::stoi(evaluated[0].at("hurt")), std::stoi(days[0].at("bumps")) +
                                                    std::stoi(days[0].at("dangers")) +
                                                    std::stoi(days[0].at("approached")));
  const nlohmann::json j = nlohmann::json::parse(slurp(out / "evaluation.json"));
  const auto hours = j["prediction"]["scored_hours"].get<std::vector<int>>();
  EXPECT_EQ(hours.front(), 8);  // errands from 08:00, the last at 17:45, each given 600 s
  EXPECT_EQ(hours.back(), 17);
  EXPECT_EQ(std::stoll(evaluated[0].at("scored_samples")),
            j["prediction"]["reachable_cells"].get<std::int64_t>() * static_cast<std::int64_t>(hours.size()));
  EXPECT_GT(std::stod(evaluated[0].at("within_1_2_s")), 0.0);  // the lunch crowd and the morning arrival
  EXPECT_FALSE(j["prediction"]["auc"].is_null());
  // The stair edge is there all day, every day: its one day is the run's.
  bool stair = false;
  for (const auto& row : read_csv(out / "harms.csv")) {
    if (row.at("name") != "stair edge") continue;
    stair = true;
    EXPECT_EQ(row.at("days_present"), "1");
    EXPECT_EQ(row.at("first_day"), "1");
    EXPECT_EQ(row.at("last_day"), "1");
    EXPECT_EQ(row.at("gone_day"), "");
    EXPECT_EQ(row.at("detour_after_gone_m"), "0.0");
  }
  EXPECT_TRUE(stair);
}

// The oracle's maps are the truth itself, scored perfect; none predicts no harm anywhere: chance, and a Brier
// score of the share of harmful samples.
TEST(Cli, TheOracleScoresPerfectAndNoneScoresChance) {
  std::map<std::string, nlohmann::json> prediction;
  for (const char* model : {"oracle", "none"}) {
    const fs::path out = scratch(std::string("scored_") + model);
    const Result r = groundhog("run " + (kScenarios / "office_week.yaml").string() +
                               " --days 1 --quiet --set learning.model=" + model + " --out " + out.string());
    ASSERT_EQ(r.code, 0) << r.err;
    prediction[model] = nlohmann::json::parse(slurp(out / "evaluation.json"))["prediction"];
  }
  EXPECT_EQ(prediction["oracle"]["brier"].get<double>(), 0.0);
  EXPECT_EQ(prediction["oracle"]["auc"].get<double>(), 1.0);
  const nlohmann::json& none = prediction["none"];
  EXPECT_EQ(none["auc"].get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(none["brier"].get<double>(),
                   none["harm_samples"].get<double>() / none["samples"].get<double>());
}

// A two-day run writes every output; every updates.csv row obeys Rescorla-Wagner, and every event lies where
// eq. 4.2 puts it from the robot's pose when it was sensed.
TEST(Cli, TwoDayRunObeysTheRule) {
  const fs::path out = scratch("two_days");
  const Result r =
      groundhog("run " + (kScenarios / "corridor.yaml").string() + " --days 2 --quiet --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* file :
       {"updates.csv", "events.csv", "days.csv", "errands.csv", "summary.json", "memory.txt",
        "resolved_scenario.yaml", "evaluation.csv", "harms.csv", "evaluation.json"}) {
    EXPECT_TRUE(fs::exists(out / file)) << file;
  }
  const auto days = read_csv(out / "days.csv");
  ASSERT_EQ(days.size(), 2u);
  EXPECT_EQ(days[0].at("weekday"), "Mon");
  EXPECT_EQ(days[1].at("weekday"), "Tue");

  const std::map<std::string, double> beta = {{"hit_left", 0.3}, {"hit_front", 0.3},  {"hit_right", 0.3},
                                              {"approach", 0.3}, {"approached", 0.3}, {"danger", 0.4}};
  const std::map<std::string, double> angle = {{"hit_left", 45.0}, {"hit_right", -45.0}};

  // updates.csv: each increase is beta (100 - V) at eq. 4.2's point from the row's own pose, in that point's
  // cell; each decrease is V beta; each erase forgets a cell below 10, once per cell and tick.
  const auto updates = read_csv(out / "updates.csv");
  ASSERT_GT(updates.size(), 10u);
  int increases = 0;
  std::set<std::string> increased;  // "tick event x y", to find each event of events.csv
  std::set<std::string> erased;
  for (const auto& row : updates) {
    SCOPED_TRACE(row.at("clock") + " " + row.at("kind") + " " + row.at("event"));
    const double before = std::stod(row.at("v_before"));
    const double after = std::stod(row.at("v_after"));
    if (row.at("kind") == "increase") {
      ++increases;
      const double b = beta.at(row.at("event"));
      EXPECT_NEAR(after, before + b * (100.0 - before), 2e-6);
      const double theta_deg = std::stod(row.at("robot_theta_deg")) +
                               (angle.count(row.at("event")) ? angle.at(row.at("event")) : 0.0);
      const double theta = theta_deg * std::numbers::pi / 180.0;
      const double x = std::stod(row.at("event_x"));
      const double y = std::stod(row.at("event_y"));
      EXPECT_NEAR(x, std::stod(row.at("robot_x")) + 0.25 * std::cos(theta), 1e-9);
      EXPECT_NEAR(y, std::stod(row.at("robot_y")) + 0.25 * std::sin(theta), 1e-9);
      EXPECT_EQ(std::stoi(row.at("cell_x")), static_cast<int>(std::floor(x / 0.4)));
      EXPECT_EQ(std::stoi(row.at("cell_y")), static_cast<int>(std::floor(y / 0.4)));
      // Sensed during the second the tick read, up to the tick itself: "10:00:05.250" for 10:00:06.
      const std::string sensed = row.at("sensed_clock");
      ASSERT_EQ(sensed.size(), 12u);
      EXPECT_LE(sensed, row.at("clock") + ".000");
      increased.insert(row.at("clock") + " " + row.at("event") + " " + groundhog::io::format_fixed(x, 4) +
                       " " + groundhog::io::format_fixed(y, 4));
    } else if (row.at("kind") == "decrease") {
      EXPECT_NEAR(after, before * (1.0 - beta.at(row.at("event"))), 2e-6);
      EXPECT_TRUE(row.at("event_x").empty());
      EXPECT_TRUE(row.at("sensed_clock").empty());
    } else {
      EXPECT_EQ(row.at("kind"), "erase");
      EXPECT_TRUE(row.at("event").empty());  // it forgets every entry of the cell and layer
      EXPECT_LT(before, 10.0);
      EXPECT_EQ(after, 0.0);
      const std::string key = row.at("clock") + " " + row.at("cell_x") + " " + row.at("cell_y");
      EXPECT_TRUE(erased.insert(key).second) << "a second erase row for " << key;
    }
  }
  EXPECT_GT(increases, 0);

  // events.csv: every event, read by the tick that placed it where updates.csv raised V.
  const auto events = read_csv(out / "events.csv");
  EXPECT_EQ(static_cast<int>(events.size()), increases);  // every event of the corridor lies on the grid
  for (const auto& row : events) {
    SCOPED_TRACE(row.at("clock") + " " + row.at("event"));
    EXPECT_EQ(increased.count(row.at("tick_clock") + " " + row.at("event") + " " + row.at("event_x") + " " +
                              row.at("event_y")),
              1u);
  }
}

// summary.json says what the map held: its size and cells by kind, which add up to the whole image.
TEST(Cli, SummaryDescribesTheMap) {
  const fs::path dir = scratch("map_summary");
  fs::create_directories(dir);
  const fs::path map = fs::path(GROUNDHOG_TEST_DATA_DIR) / "maps" / "grey_comments.yaml";
  std::ofstream(dir / "map.yaml") << "robot: {start: [-1.45, 2.05]}\nworld: {map: " << map.string() << "}\n";
  const Result r =
      groundhog("run " + (dir / "map.yaml").string() + " --quiet --out " + (dir / "out").string());
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string summary = slurp(dir / "out" / "summary.json");
  EXPECT_THAT(summary, HasSubstr("\"map\": {\n    \"width_px\": "));
  const auto field = [&](const std::string& name) {
    const std::size_t at = summary.find("\"" + name + "\": ");
    return at == std::string::npos ? -1L : std::stol(summary.substr(at + name.size() + 4));
  };
  EXPECT_GT(field("solid_rectangles"), 0);
  EXPECT_EQ(field("free_cells") + field("occupied_cells") + field("unknown_cells"),
            field("width_px") * field("height_px"));
}

// summary.json names the outputs' version, the build and the seed; resolved_scenario.yaml, run again, gives
// the same bytes.
TEST(Cli, ResolvedScenarioRunsTheSameRun) {
  const fs::path dir = scratch("resolved");
  const std::string scenario = (kScenarios / "corridor.yaml").string();
  ASSERT_EQ(groundhog("run " + scenario + " --quiet --seed 5 --set conditioning.beta.hit_front=0.5 --out " +
                      (dir / "a").string())
                .code,
            0);
  const std::string summary = slurp(dir / "a" / "summary.json");
  EXPECT_THAT(summary, testing::HasSubstr("\"outputs_version\": 4,"));
  EXPECT_THAT(summary, testing::ContainsRegex("\"commit\": \"[0-9a-f]+(\\+dirty)?\""));
  EXPECT_THAT(summary, testing::HasSubstr("\"seed\": 5,"));
  const Result r = groundhog("run " + (dir / "a" / "resolved_scenario.yaml").string() + " --quiet --out " +
                             (dir / "b").string());
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* file : {"updates.csv", "events.csv", "days.csv", "errands.csv", "memory.txt"})
    EXPECT_EQ(slurp(dir / "a" / file), slurp(dir / "b" / file)) << file;
}

// docs/outputs.md: besides its files, a run draws the day's V-maps into vmaps/, the learning curve days.png
// and, asked for one, the time-lapse of a day as day<D>.mp4.
TEST(Cli, PicturesGoWhereTheDocsSay) {
  const fs::path out = scratch("pictures_named") / "run";
  const Result r = groundhog("run " + (kScenarios / "corridor.yaml").string() +
                             " --quiet --days 1 --set pictures.time_lapse.day=1 --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::exists(out / "days.png"));
  // An OpenCV without an mp4 writer says so and writes no video (as TimeLapseWriter's test allows).
  if (r.err.find("no time-lapse") == std::string::npos) {
    EXPECT_TRUE(fs::exists(out / "day1.mp4")) << r.err;
  }
  ASSERT_TRUE(fs::is_directory(out / "vmaps"));
  int pictures = 0;
  for (const auto& entry : fs::directory_iterator(out / "vmaps")) {
    EXPECT_THAT(entry.path().filename().string(), testing::MatchesRegex("day1_Mon_h[0-9][0-9]\\.png"));
    ++pictures;
  }
  EXPECT_GT(pictures, 0);
}

// docs/outputs.md: two runs of a scenario, once by its absolute path and once by a relative one, write the
// same summary but for the timings, the peak memory and scenario_file, which is each path as given.
TEST(Cli, SummaryDiffersOnlyByTheScenarioPathGiven) {
  const fs::path dir = scratch("scenario_path");
  const fs::path absolute = kScenarios / "corridor.yaml";
  const fs::path relative = fs::relative(absolute, fs::current_path());
  ASSERT_TRUE(relative.is_relative());
  std::map<std::string, nlohmann::json> summaries;
  for (const fs::path& given : {absolute, relative}) {
    const fs::path out = dir / (given.is_absolute() ? "absolute" : "relative");
    const Result r = groundhog("run " + given.string() + " --quiet --days 1 --out " + out.string());
    ASSERT_EQ(r.code, 0) << r.err;
    nlohmann::json j = nlohmann::json::parse(slurp(out / "summary.json"));
    EXPECT_EQ(j["scenario_file"], given.string());
    for (const char* key : {"wall_time_s", "picture_time_s", "peak_memory_mib", "scenario_file"})
      j.erase(key);
    summaries[out.filename().string()] = j;
  }
  EXPECT_EQ(summaries["absolute"], summaries["relative"]);
}

// A run continued from its own memory starts from what it learned.
TEST(Cli, MemoryInContinuesLearning) {
  const fs::path dir = scratch("memory_chain");
  const std::string scenario = (kScenarios / "corridor.yaml").string();
  ASSERT_EQ(groundhog("run " + scenario + " --quiet --out " + (dir / "a").string() + " --memory-out " +
                      (dir / "first.txt").string())
                .code,
            0);
  EXPECT_EQ(slurp(dir / "first.txt"), slurp(dir / "a" / "memory.txt"));
  const Result r = groundhog("run " + scenario + " --quiet --out " + (dir / "b").string() + " --memory-in " +
                             (dir / "first.txt").string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(slurp(dir / "b" / "memory.txt"), slurp(dir / "first.txt"));
}

}  // namespace
