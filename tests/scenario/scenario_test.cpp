#include <array>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <groundhog/core/input_error.h>
#include <groundhog/scenario/scenario.h>

#include "support/expected_error.h"

namespace groundhog::scenario {
namespace {

namespace fs = std::filesystem;

const fs::path kScenarios = fs::path(GROUNDHOG_SOURCE_DIR) / "scenarios";
const fs::path kInvalid = fs::path(GROUNDHOG_TEST_DATA_DIR) / "invalid";

// Every shipped scenario loads.
TEST(Scenario, ShippedScenariosLoad) {
  int count = 0;
  for (const auto& entry : fs::directory_iterator(kScenarios)) {
    if (entry.path().extension() != ".yaml") continue;
    SCOPED_TRACE(entry.path().filename().string());
    EXPECT_NO_THROW(load_scenario(entry.path()));
    ++count;
  }
  EXPECT_GE(count, 3);
}

// docs/scenarios.md has a row for every key the reader takes: each section is given an unknown key, and every
// key its message lists as known must appear in the docs, alone or dotted ("`start.weekday`").
TEST(Scenario, DocsNameEveryKey) {
  std::ifstream in(fs::path(GROUNDHOG_SOURCE_DIR) / "docs" / "scenarios.md");
  std::stringstream docs;
  docs << in.rdbuf();
  const std::string text = docs.str();
  // Every section once, each with the marker where the unknown key goes in.
  const std::string base = R"(
name: probe #top
run: {days: 1, start: {weekday: Mon #run.start
  } #run
  }
world:
  walls: [[[0, 0], [4, 0]]]
  boxes: [{pose: [1, 1], window: {from: "09:00" #window
    } #box
    }]
  hazards: [{polygon: [[2, 2], [3, 2], [3, 3]] #hazard
    }]
  crowds: [{route: [[0, 1], [4, 1]] #crowd
    }]
  replays: [{file: ../crowds/valid_tabs.txt, region: {min: [-9, -9], max: [9, 9] #region
    } #replay
    }]
  #world
robot: {start: [0.5, 0.5], bumpers: {side_limit_deg: 90 #bumpers
  }, odometry_noise: {translation: 0 #odometry
  } #robot
  }
sensors: {depth: {rays: 31 #depth
  } #sensors
  }
interpreter: {rearm_time: 2 #interpreter
  }
reflexes: {timeout: 5 #reflexes
  }
places: {dock: [0.5, 0.5], goal: [3, 3]}
missions:
  errands: [{to: goal, at: ["09:00"] #errand
    }]
  route: {steps: [{to: goal #step
    }] #route
    }
  #missions
planner: {resolution: 0.1 #planner
  }
follower: {lookahead: 0.4 #follower
  }
conditioning:
  grid: {cell_size: 0.4 #grid
    }
  #conditioning
learning: {model: rescorla_wagner, rescorla_wagner: {refractory_s: 0 #rescorla_wagner
  } #learning
  }
pictures: {time_lapse: {day: 1 #time_lapse
  } #pictures
  }
)";
  const fs::path file = kInvalid / "probe.yaml";
  int sections = 0;
  for (std::size_t at = base.find('#'); at != std::string::npos; at = base.find('#', at + 1)) {
    const std::size_t end = base.find('\n', at);
    const std::string section = base.substr(at + 1, end - at - 1);
    SCOPED_TRACE(section);
    std::string probe = base;
    // The top level and block mappings take a key on a line of its own; flow mappings after a comma.
    const bool block =
        section == "top" || section == "world" || section == "missions" || section == "conditioning";
    probe.replace(
        at, end - at,
        block ? "\n" + std::string(section == "top" ? "" : "  ") + "zz_unknown: 1" : ", zz_unknown: 1");
    try {
      parse_scenario(probe, file);
      ADD_FAILURE() << "the unknown key was taken";
    } catch (const InputError& e) {
      const std::string message = e.what();
      ASSERT_THAT(message, ::testing::HasSubstr("zz_unknown: unknown key (known keys: "));
      const std::size_t open = message.find("(known keys: ") + 13;
      std::stringstream keys(message.substr(open, message.find(')', open) - open));
      for (std::string key; std::getline(keys, key, ',');) {
        key.erase(0, key.find_first_not_of(' '));
        const bool named = text.find("`" + key + "`") != std::string::npos ||
                           text.find("`" + key + ".") != std::string::npos ||
                           text.find("." + key + "`") != std::string::npos;
        EXPECT_TRUE(named) << "docs/scenarios.md has no row for " << key;
      }
    }
    ++sections;
  }
  EXPECT_GE(sections, 25);
}

// world.unknown_space names what a map's unknown cells are; anything else is refused by name.
TEST(Scenario, ReadsUnknownSpace) {
  const std::string text = "robot: {start: [0, 0]}\nworld: {unknown_space: planner_only}\n";
  EXPECT_EQ(parse_scenario(text, "u.yaml").run.sim.world.unknown_space, sim::UnknownSpace::kPlannerOnly);
  EXPECT_EQ(parse_scenario("robot: {start: [0, 0]}\n", "u.yaml").run.sim.world.unknown_space,
            sim::UnknownSpace::kSolid);
  EXPECT_THAT([] { parse_scenario("robot: {start: [0, 0]}\nworld: {unknown_space: grey}\n", "u.yaml"); },
              ::testing::ThrowsMessage<InputError>(
                  ::testing::HasSubstr("u.yaml:2:24: world.unknown_space: must be")));
}

// pictures.view is the world rectangle the V-maps show; without it they show everything.
TEST(Scenario, ReadsThePicturesView) {
  const std::string text = "robot: {start: [0, 0]}\npictures: {view: {min: [-2, 1], max: [5, 4.5]}}\n";
  const Scenario s = parse_scenario(text, "v.yaml");
  ASSERT_TRUE(s.pictures.view.has_value());
  EXPECT_EQ(s.pictures.view->min(), Eigen::Vector2d(-2, 1));
  EXPECT_EQ(s.pictures.view->max(), Eigen::Vector2d(5, 4.5));
  EXPECT_FALSE(parse_scenario("robot: {start: [0, 0]}\n", "v.yaml").pictures.view.has_value());
}

// The corridor reads as written: the thesis's grid, the box's three placements, the start in degrees.
TEST(Scenario, CorridorReadsAsWritten) {
  const Scenario s = load_scenario(kScenarios / "corridor.yaml");
  EXPECT_EQ(s.name, "corridor");
  EXPECT_EQ(s.run.start_weekday, Weekday::kMonday);
  EXPECT_DOUBLE_EQ(s.run.start_time, 10 * kSecondsPerHour);
  EXPECT_EQ(s.run.grid.origin(), Eigen::Vector2d(0, 0));
  EXPECT_DOUBLE_EQ(s.run.grid.cell_size(), 0.4);
  ASSERT_EQ(s.run.sim.world.boxes.size(), 1u);
  const sim::BoxConfig& box = s.run.sim.world.boxes[0];
  ASSERT_EQ(box.placements.size(), 3u);
  EXPECT_DOUBLE_EQ(box.placements[1]->x(), 2.47);
  EXPECT_EQ(box.advance_on, "back_at_start");
  EXPECT_DOUBLE_EQ(s.run.sim.robot.start.theta, deg_to_rad(90.0));
  EXPECT_EQ(s.places.count("left_goal"), 1u);
  EXPECT_TRUE(s.run.learns());
  ASSERT_EQ(s.run.missions.route.size(), 6u);
  EXPECT_EQ(s.run.missions.route_driver, mission::RouteDriver::kThesis);
}

// The office week uses the depot map, its crowds, the replayed recording and the hazard.
TEST(Scenario, OfficeWeekHasItsWorld) {
  const Scenario s = load_scenario(kScenarios / "office_week.yaml");
  ASSERT_NE(s.run.sim.world.map, nullptr);
  EXPECT_EQ(s.run.sim.world.map->width(), 604);
  EXPECT_EQ(s.run.sim.world.crowd_flows.size(), 1u);
  EXPECT_NEAR(s.run.sim.world.crowd_flows[0].spawn_rate[4], 0.5, 1e-12);  // 30 a minute
  ASSERT_EQ(s.run.sim.world.crowd_replays.size(), 1u);
  EXPECT_EQ(s.run.sim.world.crowd_replays[0].tracks.size(), 148u);
  EXPECT_EQ(s.run.sim.world.hazards.size(), 1u);
  EXPECT_EQ(s.run.days, 5);
  EXPECT_EQ(s.run.seed, 7u);
}

// Keys left out take the thesis's defaults.
TEST(Scenario, DefaultsAreTheThesis) {
  const Scenario s = parse_scenario("robot: {start: [1, 1]}\n", "inline.yaml");
  EXPECT_EQ(s.name, "inline");
  EXPECT_DOUBLE_EQ(s.run.conditioning.beta_of(conditioning::EventType::kDanger), 0.4);
  EXPECT_DOUBLE_EQ(s.run.conditioning.event_distance, 0.25);
  EXPECT_DOUBLE_EQ(s.run.grid.cell_size(), 0.4);
  EXPECT_DOUBLE_EQ(s.run.sim.robot.radius, 0.18);
  EXPECT_DOUBLE_EQ(s.run.sim.time_step, 1.0 / 60.0);
}

// An override replaces a key by its dotted path, creating the mappings it needs.
TEST(Scenario, OverridesReplaceKeys) {
  const Scenario s =
      load_scenario(kScenarios / "corridor.yaml",
                    {parse_override("conditioning.enabled=false"), parse_override("run.days=3"),
                     parse_override("conditioning.beta.hit_left=0.5")});
  EXPECT_FALSE(s.run.learns());
  EXPECT_EQ(s.run.days, 3);
  EXPECT_DOUBLE_EQ(s.run.conditioning.beta_of(conditioning::EventType::kHitLeft), 0.5);
}

// An override is checked like the file itself.
// An override may name a section the file leaves out: it is made.
TEST(Scenario, OverrideMakesAMissingSection) {
  const Scenario s =
      load_scenario(kScenarios / "office_week.yaml", {parse_override("conditioning.beta.danger=0.5")});
  EXPECT_DOUBLE_EQ(s.run.conditioning.beta_of(conditioning::EventType::kDanger), 0.5);
}

// A comparison or sweep file given where a scenario goes says what it is and where it goes.
TEST(Scenario, AComparisonFileSaysItIsNoScenario) {
  EXPECT_THAT(
      [] { load_scenario(kScenarios / "bench" / "example.yaml"); },
      ::testing::ThrowsMessage<InputError>(::testing::HasSubstr(
          "example.yaml:1:1: missing required key 'robot': this is a comparison or sweep file (it lists "
          "`scenarios`), not a scenario; give it to `groundhog compare` or `groundhog sweep`")));
}

// docs/scenarios.md: a seed runs from 0 to 2^63 - 1.
TEST(Scenario, SeedRunsTo2To63Minus1) {
  const Scenario s =
      load_scenario(kScenarios / "corridor.yaml", {parse_override("seed=9223372036854775807")});
  EXPECT_EQ(s.run.seed, 9223372036854775807u);
  for (const char* seed : {"seed=9223372036854775808", "seed=-1"}) {
    EXPECT_THAT(
        [&] { load_scenario(kScenarios / "corridor.yaml", {parse_override(seed)}); },
        ::testing::ThrowsMessage<InputError>(::testing::HasSubstr("seed: must be in 0..9223372036854775807")))
        << seed;
  }
}

// An override under a key that holds a value, not a mapping, is refused naming the override and that key.
TEST(Scenario, OverrideUnderAValueIsRefused) {
  EXPECT_THAT([] { load_scenario(kScenarios / "corridor.yaml", {parse_override("seed.x=1")}); },
              ::testing::ThrowsMessage<InputError>(::testing::StartsWith(
                  "--set seed.x=1: seed: is '1' in " + (kScenarios / "corridor.yaml").string() +
                  ", not a mapping, so it has no key 'x'")));
}

// A value an override gives that is wrong is told at the override, naming the key, not at a line of the
// file it never was in.
TEST(Scenario, OverrideProblemNamesTheOverride) {
  EXPECT_THAT(
      [] { load_scenario(kScenarios / "corridor.yaml", {parse_override("conditioning.beta.danger=abc")}); },
      ::testing::ThrowsMessage<InputError>(::testing::StrEq(
          "--set conditioning.beta.danger=abc: conditioning.beta.danger: must be a number, not 'abc'")));
}

// A problem a module's check finds in an overridden value is told at the override too.
TEST(Scenario, OverrideOutOfRangeNamesTheOverride) {
  EXPECT_THAT([] { load_scenario(kScenarios / "corridor.yaml", {parse_override("robot.radius=7")}); },
              ::testing::ThrowsMessage<InputError>(
                  ::testing::StrEq("--set robot.radius=7: robot.radius: must be in [0.05, 2], not 7")));
}

// An unknown key an override brings, and the mappings it made for it, are told at the override.
TEST(Scenario, OverrideUnknownKeyNamesTheOverride) {
  EXPECT_THAT([] { load_scenario(kScenarios / "corridor.yaml", {parse_override("sensors.dept.rays=3")}); },
              ::testing::ThrowsMessage<InputError>(::testing::StrEq(
                  "--set sensors.dept.rays=3: sensors.dept: unknown key (known keys: depth)")));
}

// Beside its message, the error names the override at fault and the key, so that a sweep file can tell
// it at the line that gave the override, and an unknown key apart from a bad value.
TEST(Scenario, OverrideErrorSaysWhichOverride) {
  const auto given = [](const std::vector<Override>& overrides) -> InputError::Given {
    try {
      load_scenario(kScenarios / "corridor.yaml", overrides);
    } catch (const InputError& e) {
      if (e.given() != nullptr) return *e.given();
      ADD_FAILURE() << "no override named: " << e.what();
      return {};
    }
    ADD_FAILURE() << "not refused";
    return {};
  };
  const InputError::Given unknown = given({parse_override("seed=3"), parse_override("sensors.dept.rays=3")});
  EXPECT_EQ(unknown.by, "--set sensors.dept.rays=3");
  EXPECT_EQ(unknown.path, "sensors.dept");
  EXPECT_TRUE(unknown.unknown_key);
  const InputError::Given value = given({parse_override("robot.radius=7")});
  EXPECT_EQ(value.by, "--set robot.radius=7");
  EXPECT_EQ(value.path, "robot.radius");
  EXPECT_FALSE(value.unknown_key);
  const InputError::Given syntax = given({parse_override("seed=[1")});
  EXPECT_EQ(syntax.by, "--set seed=[1");
  EXPECT_EQ(syntax.path, "seed");
  EXPECT_FALSE(syntax.unknown_key);
}

// Each day of a run begins at run.start.time: an errand or a route due before it would never run, and is
// refused at the time that says so.
TEST(Scenario, RefusesWhatIsDueBeforeTheDayBegins) {
  EXPECT_THAT(
      [] { load_scenario(kScenarios / "office_week.yaml", {parse_override("run.start.time=12:00")}); },
      ::testing::ThrowsMessage<InputError>(::testing::HasSubstr(
          "missions.errands[0].from: the errand to reception at 08:00 is before each day of the run "
          "begins (run.start.time 12:00): it would never run")));
  EXPECT_THAT(
      [] {
        load_scenario(kScenarios / "corridor.yaml",
                      {parse_override("missions.errands=[{to: left_goal, at: [\"11:00\", \"09:30\"]}]")});
      },
      ::testing::ThrowsMessage<InputError>(::testing::HasSubstr(
          "missions.errands[0].at[1]: the errand to left_goal at 09:30 is before each day of the run begins "
          "(run.start.time 10:00)")));
  EXPECT_THAT(
      [] { load_scenario(kScenarios / "corridor.yaml", {parse_override("missions.route.start=09:00")}); },
      ::testing::ThrowsMessage<InputError>(::testing::StrEq(
          "--set missions.route.start=09:00: missions.route.start: the route's start 09:00 is before "
          "each day of the run begins (run.start.time 10:00): it would never run")));
}

// A route without a start of its own starts when each day begins.
TEST(Scenario, ARouteStartsWhenTheDayBeginsUnlessGivenAStart) {
  const std::string text =
      "run: {start: {time: \"09:15\"}}\n"
      "robot: {start: [0.5, 0.5, 0]}\n"
      "world: {walls: [[[0, 0], [3, 0]], [[3, 0], [3, 3]], [[3, 3], [0, 3]], [[0, 3], [0, 0]]]}\n"
      "places: {goal: [2.0, 2.0, 0]}\n"
      "missions: {route: {steps: [{to: goal}]}}\n";
  EXPECT_EQ(parse_scenario(text, "r.yaml", {}).run.missions.route_start, 9.25 * 3600.0);
  EXPECT_EQ(
      parse_scenario(text, "r.yaml", {parse_override("missions.route.start=10:00")}).run.missions.route_start,
      10.0 * 3600.0);
}

// A place, or the robot's start, off the planner's grid is one no trip can reach: refused, with the grid's
// extent.
TEST(Scenario, RefusesAPlaceOffThePlannersGrid) {
  const auto refused = [](const std::string& pose) {
    try {
      load_scenario(kScenarios / "corridor.yaml", {parse_override("conditioning.grid.size=[10, 10]"),
                                                   parse_override(pose + "=[100, 100, 0]")});
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(
      refused("places.start"),
      "--set places.start=[100, 100, 0]: places.start: lies off the planner's grid (x 0 to 4 m, y 0 to 4 m, "
      "over the conditioning grid and any map), where no path reaches");
  EXPECT_EQ(
      refused("robot.start"),
      "--set robot.start=[100, 100, 0]: robot.start: lies off the planner's grid (x 0 to 4 m, y 0 to 4 m, "
      "over the conditioning grid and any map), where no path reaches");
}

// An override cannot pick a list's item: told so, with how to give the whole list.
TEST(Scenario, AnOverrideOfAListsItemSaysToGiveTheList) {
  EXPECT_THAT(
      [] {
        load_scenario(kScenarios / "corridor.yaml", {parse_override("missions.route.steps[0].to=start")});
      },
      ::testing::ThrowsMessage<InputError>(
          ::testing::StrEq("--set missions.route.steps[0].to=start: missions.route.steps[0].to: a key path "
                           "cannot pick an item "
                           "of a list: give the whole list, as missions.route.steps=[...]")));
}

// A whole number too large for its field is told with the field's own range, not a machine word's.
TEST(Scenario, AWholeNumberTooLargeIsToldWithItsKeysRange) {
  for (const std::string days : {"2147483648", "99999999999999999999", "-99999999999999999999"}) {
    EXPECT_THAT([&] { load_scenario(kScenarios / "corridor.yaml", {parse_override("run.days=" + days)}); },
                ::testing::ThrowsMessage<InputError>(::testing::StrEq(
                    "--set run.days=" + days + ": run.days: must be in 1..100000, not " + days)));
  }
  // run.start.day counts from 1, as the file does.
  for (const std::string day : {"200000", "99999999999999999999"}) {
    EXPECT_THAT(
        [&] { load_scenario(kScenarios / "corridor.yaml", {parse_override("run.start.day=" + day)}); },
        ::testing::ThrowsMessage<InputError>(::testing::StrEq(
            "--set run.start.day=" + day + ": run.start.day: must be in 1..100000, not " + day)));
  }
}

// An override's own syntax error names it.
TEST(Scenario, OverrideSyntaxErrorNamesTheOverride) {
  EXPECT_THAT([] { load_scenario(kScenarios / "corridor.yaml", {parse_override("seed=[1")}); },
              ::testing::ThrowsMessage<InputError>(
                  ::testing::StartsWith("--set seed=[1: seed: YAML syntax error in the value: ")));
  EXPECT_THAT([] { load_scenario(kScenarios / "corridor.yaml", {parse_override("run..days=1")}); },
              ::testing::ThrowsMessage<InputError>(
                  ::testing::StrEq("--set run..days=1: run..days: an empty key in the path")));
}

// Two overrides may make the same missing levels: the second finds what the first made.
TEST(Scenario, OverridesShareTheLevelsTheyMake) {
  const Scenario s =
      load_scenario(kScenarios / "office_week.yaml", {parse_override("conditioning.beta.danger=0.5"),
                                                      parse_override("conditioning.beta.hit_left=0.2"),
                                                      parse_override("pictures.time_lapse.day=1")});
  EXPECT_DOUBLE_EQ(s.run.conditioning.beta_of(conditioning::EventType::kDanger), 0.5);
  EXPECT_DOUBLE_EQ(s.run.conditioning.beta_of(conditioning::EventType::kHitLeft), 0.2);
  EXPECT_EQ(s.pictures.time_lapse_day, 1);
}

// A file that is not a mapping is refused as such before any override looks into it.
TEST(Scenario, OverrideOnANonMappingFileIsRefused) {
  EXPECT_THAT([] { parse_scenario("- a\n- b\n", "l.yaml", {parse_override("seed.x=1")}); },
              ::testing::ThrowsMessage<InputError>(
                  ::testing::StartsWith("l.yaml:1:1: a scenario must be a mapping")));
  EXPECT_THAT([] { parse_scenario("just text\n", "l.yaml", {parse_override("seed=1")}); },
              ::testing::ThrowsMessage<InputError>(
                  ::testing::StartsWith("l.yaml:1:1: a scenario must be a mapping")));
}

// A scenario file larger than kMaxScenarioBytes is refused before it is read.
TEST(Scenario, TooLargeFileIsRefused) {
  const fs::path file = fs::path(::testing::TempDir()) / ("large_" + std::to_string(::getpid()) + ".yaml");
  {
    std::ofstream out(file);
    out << "robot: {start: [0, 0]}\n";
    const std::string comment = "# " + std::string(98, 'x') + "\n";
    for (std::size_t written = 0; written <= kMaxScenarioBytes; written += comment.size()) out << comment;
  }
  EXPECT_THAT(
      [&] { load_scenario(file); },
      ::testing::ThrowsMessage<InputError>(::testing::StrEq(
          file.string() + ": the file is 1.0 MB; a scenario is at most 1.0 MB (its maps and recordings "
                          "are files of their own)")));
  fs::remove(file);
}

// More walls than a world may have are refused at the list, well before they could take the memory.
TEST(Scenario, TooManyWallsAreRefused) {
  std::string text = "robot: {start: [0.5, 0.5]}\nworld:\n  walls:\n";
  for (int i = 0; i <= 10'000; ++i)
    text += "    - [[1, " + std::to_string(i) + "], [2, " + std::to_string(i) + "]]\n";
  EXPECT_THAT([&] { parse_scenario(text, "w.yaml"); },
              ::testing::ThrowsMessage<InputError>(
                  ::testing::StrEq("w.yaml:4:5: world.walls: must have 0 to 10000 items, not 10001")));
}

// A name is one folder name: plain names pass, with dots, dashes and underscores.
TEST(Scenario, PlainNamesAreTaken) {
  EXPECT_EQ(parse_scenario("name: office_week-2.v1\nrobot: {start: [0, 0]}\n", "n.yaml").name,
            "office_week-2.v1");
  EXPECT_THAT([] { parse_scenario("name: ..\nrobot: {start: [0, 0]}\n", "n.yaml"); },
              ::testing::ThrowsMessage<InputError>(
                  ::testing::StartsWith("n.yaml:1:7: name: must be one folder name")));
  EXPECT_THAT([] { parse_scenario("name: a b\nrobot: {start: [0, 0]}\n", "n.yaml"); },
              ::testing::ThrowsMessage<InputError>(
                  ::testing::StartsWith("n.yaml:1:7: name: must be one folder name")));
}

// The start is checked against the map as loaded: the depot's free floor is taken, its wall refused.
TEST(Scenario, StartOnTheMapsWallIsRefused) {
  const fs::path depot = fs::path(GROUNDHOG_SOURCE_DIR) / "assets" / "maps" / "depot.yaml";
  const std::string world = "world: {map: " + depot.string() + "}\n";
  EXPECT_NO_THROW(parse_scenario("robot: {start: [3.0, 12.0, 0]}\n" + world, "m.yaml"));
  EXPECT_THAT([&] { parse_scenario("robot: {start: [1.425, 0.125, 0]}\n" + world, "m.yaml"); },
              ::testing::ThrowsMessage<InputError>(
                  ::testing::StrEq("m.yaml:1:16: robot.start: lies on an occupied cell of the map")));
}

// planner.reuse_plan is off unless a scenario turns it on.
TEST(Scenario, ReadsReusePlan) {
  EXPECT_FALSE(load_scenario(kScenarios / "office_week.yaml").run.planner.reuse_plan);
  EXPECT_TRUE(load_scenario(kScenarios / "office_week.yaml", {parse_override("planner.reuse_plan=true")})
                  .run.planner.reuse_plan);
}

// The resolved text loads back to the same scenario: overrides applied, file paths absolute.
TEST(Scenario, ResolvedTextLoadsBackTheSame) {
  const Scenario s = load_scenario(kScenarios / "office_week.yaml", {parse_override("planner.v_weight=5")});
  EXPECT_THAT(s.resolved, ::testing::StartsWith(
                              "# office_week.yaml as this run read it, with --set planner.v_weight=5\n"));
  const fs::path elsewhere =
      fs::path(::testing::TempDir()) / ("resolved_" + std::to_string(::getpid()) + ".yaml");
  std::ofstream(elsewhere) << s.resolved;
  const Scenario again = load_scenario(elsewhere);
  fs::remove(elsewhere);
  EXPECT_EQ(again.resolved.substr(again.resolved.find('\n')), s.resolved.substr(s.resolved.find('\n')));
  EXPECT_DOUBLE_EQ(again.run.planner.v_weight, 5.0);
  ASSERT_TRUE(again.run.sim.world.map);
  EXPECT_EQ(again.run.sim.world.map->width(), s.run.sim.world.map->width());
  ASSERT_EQ(again.run.sim.world.crowd_replays.size(), 1u);
  EXPECT_EQ(again.run.sim.world.crowd_replays[0].tracks.size(),
            s.run.sim.world.crowd_replays[0].tracks.size());
}

TEST(Scenario, OverridesAreChecked) {
  EXPECT_THROW(load_scenario(kScenarios / "corridor.yaml", {parse_override("conditioning.enabeld=false")}),
               InputError);
  EXPECT_THROW(load_scenario(kScenarios / "corridor.yaml", {parse_override("run.days=-1")}), InputError);
  EXPECT_THROW(parse_override("no_equals_sign"), InputError);
}

// A window's weeks and first and last days are read as written, in any window, a hazard's too.
TEST(Scenario, ReadsWindowDateRanges) {
  const Scenario s = parse_scenario(R"(
robot: {start: [1, 1]}
world:
  boxes: [{pose: [3, 3], window: {weeks: [1, 2], days: [Tue, Thu], from: "08:00", to: "12:00"}}]
  hazards: [{name: spill, polygon: [[2, 2], [3, 2], [3, 3]], window: {first_day: 3, last_day: 3, to: "11:00"}}]
  crowds: [{route: [[0, 1], [4, 1]], window: {weeks: [3]}}]
)",
                                    "inline.yaml");
  const sim::WorldConfig& w = s.run.sim.world;
  EXPECT_EQ(w.boxes[0].window.weeks, (std::vector<int>{1, 2}));
  EXPECT_EQ(w.boxes[0].window.first_day, 1);
  EXPECT_EQ(w.hazards[0].window.first_day, 3);
  EXPECT_EQ(w.hazards[0].window.last_day, 3);
  EXPECT_DOUBLE_EQ(w.hazards[0].window.to, 11 * kSecondsPerHour);
  EXPECT_EQ(w.crowd_flows[0].window.weeks, (std::vector<int>{3}));
}

// A run that starts on Wednesday, calendar day 8, is in week 2 of its calendar (days 1 and 6 were Mondays):
// a window of weeks [2] is open on its first day, one of weeks [1] is not.
TEST(Scenario, WeeksCountFromCalendarDayOneWhateverTheRunsStart) {
  const Scenario s = parse_scenario(R"(
run: {start: {weekday: Wed, day: 8}}
robot: {start: [1, 1]}
world:
  boxes: [{pose: [3, 3], window: {weeks: [2]}}, {pose: [3, 3], window: {weeks: [1]}}]
)",
                                    "inline.yaml");
  const WeekTime start = s.run.calendar().at(s.run.start());
  EXPECT_EQ(start.day, 7);
  EXPECT_EQ(start.weekday, Weekday::kWednesday);
  EXPECT_TRUE(s.run.sim.world.boxes[0].window.active(start));
  EXPECT_FALSE(s.run.sim.world.boxes[1].window.active(start));
}

// per_minute takes one number for every weekday, or a mapping of weekdays, those left out at 0.
TEST(Scenario, ReadsPerWeekdayCrowdRates) {
  const Scenario one = parse_scenario(
      "robot: {start: [1, 1]}\nworld: {crowds: [{route: [[0, 1], [4, 1]], "
      "per_minute: 12}]}\n",
      "inline.yaml");
  EXPECT_EQ(one.run.sim.world.crowd_flows[0].spawn_rate,
            (std::array<double, kWeekdayCount>{0.2, 0.2, 0.2, 0.2, 0.2}));
  const Scenario each = parse_scenario(
      "robot: {start: [1, 1]}\nworld: {crowds: [{route: [[0, 1], [4, 1]], "
      "per_minute: {Mon: 6, Wed: 30, Fri: 0}}]}\n",
      "inline.yaml");
  EXPECT_EQ(each.run.sim.world.crowd_flows[0].spawn_rate,
            (std::array<double, kWeekdayCount>{0.1, 0.0, 0.5, 0.0, 0.0}));
}

// Every file in tests/data/invalid is refused with the message its first line gives.
TEST(Scenario, RefusesEachInvalidFileWithItsMessage) {
  int count = 0;
  for (const auto& entry : fs::directory_iterator(kInvalid)) {
    if (entry.path().extension() != ".yaml") continue;
    SCOPED_TRACE(entry.path().filename().string());
    const std::optional<std::string> expected = groundhog::testing::expected_error(entry.path());
    ASSERT_TRUE(expected) << "the file must name its expected error";
    try {
      load_scenario(entry.path());
      ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()), *expected);
    }
    ++count;
  }
  EXPECT_GE(count, 15);
}

// The complete example in docs/scenarios.md is a valid scenario, and its robot has errands to run.
TEST(Scenario, DocumentedExampleIsValid) {
  std::ifstream in(fs::path(GROUNDHOG_SOURCE_DIR) / "docs" / "scenarios.md");
  std::stringstream doc;
  doc << in.rdbuf();
  const std::string text = doc.str();
  const std::size_t heading = text.find("## A complete example");
  ASSERT_NE(heading, std::string::npos);
  const std::size_t start = text.find("```yaml\n", heading) + 8;
  const std::size_t end = text.find("```", start);
  const Scenario s = parse_scenario(text.substr(start, end - start), kScenarios / "example.yaml");
  EXPECT_EQ(s.name, "example");
  EXPECT_EQ(s.run.conditioning.keying, conditioning::LayerKeying::kWeekdayHour);
  EXPECT_EQ(s.run.missions.errands.size(), 11u);
}

// A missing scenario file is an input error naming it.
TEST(Scenario, MissingFileIsAnInputError) {
  EXPECT_THAT(
      [] { load_scenario("no/such/scenario.yaml"); },
      ::testing::ThrowsMessage<InputError>(::testing::StartsWith("no/such/scenario.yaml: cannot open")));
}

}  // namespace
}  // namespace groundhog::scenario
