// Every learning model through the binary, as a user chooses it with --set learning.model=NAME: each runs
// each shipped scenario and writes the same files; what it learned can be saved and continued.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <groundhog/conditioning/learning_model.h>

#include "groundhog_process.h"

namespace groundhog::reliability {
namespace {

namespace fs = std::filesystem;
using conditioning::ModelKind;

const char* const kScenarioFiles[] = {"corridor.yaml", "experiment1.yaml", "office_week.yaml",
                                      "gdc_week.yaml"};
const char* const kRunFiles[] = {"updates.csv",
                                 "events.csv",
                                 "errands.csv",
                                 "days.csv",
                                 "summary.json",
                                 "memory.txt",
                                 "resolved_scenario.yaml",
                                 "days.png"};

std::vector<std::string> one_day(const std::string& scenario, ModelKind model, const fs::path& out) {
  return {"run",
          scenario_path(scenario).string(),
          "--quiet",
          "--days",
          "1",
          "--set",
          "learning.model=" + std::string(conditioning::model_name(model)),
          "--set",
          "pictures.vmaps=none",
          "--out",
          out.string()};
}

class EveryModel : public ::testing::TestWithParam<ModelKind> {};

TEST_P(EveryModel, RunsEveryShippedScenarioWritingTheUsualFiles) {
  const fs::path dir = scratch("every_model_" + std::string(conditioning::model_name(GetParam())));
  for (const char* scenario : kScenarioFiles) {
    SCOPED_TRACE(scenario);
    const fs::path out = dir / fs::path(scenario).stem();
    const Result r = run_groundhog(one_day(scenario, GetParam(), out));
    ASSERT_EQ(r.code, 0) << r.err;
    for (const char* file : kRunFiles) EXPECT_TRUE(fs::is_regular_file(out / file)) << file;
  }
  // The summary and the memory name any model but the thesis's (which `none` carries through).
  const std::string name(conditioning::model_name(GetParam()));
  const nlohmann::json summary = nlohmann::json::parse(slurp(dir / "office_week" / "summary.json"));
  const std::string memory = slurp(dir / "office_week" / "memory.txt");
  if (GetParam() == ModelKind::kRescorlaWagner) {
    EXPECT_FALSE(summary.contains("learning_model"));
  } else {
    EXPECT_EQ(summary.at("learning_model"), name);
  }
  const bool thesis_file = GetParam() == ModelKind::kRescorlaWagner || GetParam() == ModelKind::kNone;
  EXPECT_THAT(memory, ::testing::StartsWith(thesis_file ? "# groundhog conditioning memory"
                                                        : "# groundhog learning model: " + name));
}

// A day's memory continued by the next day's run of the same model.
TEST_P(EveryModel, ContinuesWhatItLearned) {
  const fs::path dir = scratch("continue_" + std::string(conditioning::model_name(GetParam())));
  Result r = run_groundhog(one_day("office_week.yaml", GetParam(), dir / "monday"));
  ASSERT_EQ(r.code, 0) << r.err;
  std::vector<std::string> next = one_day("office_week.yaml", GetParam(), dir / "tuesday");
  next.insert(next.end(), {"--memory-in", (dir / "monday" / "memory.txt").string(), "--set",
                           "run.start.weekday=Tue", "--set", "run.start.day=2"});
  r = run_groundhog(next);
  EXPECT_EQ(r.code, 0) << r.err;
}

// `groundhog render` draws any model's memory over its scenario, whatever model the scenario names.
TEST_P(EveryModel, ItsMemoryIsDrawnWithoutNamingTheModel) {
  const fs::path dir = scratch("render_" + std::string(conditioning::model_name(GetParam())));
  Result r = run_groundhog(one_day("office_week.yaml", GetParam(), dir / "run"));
  ASSERT_EQ(r.code, 0) << r.err;
  r = run_groundhog({"render", (dir / "run" / "memory.txt").string(), "--scenario",
                     scenario_path("office_week.yaml").string(), "--hour", "12", "--out",
                     (dir / "maps").string()});
  EXPECT_EQ(r.code, 0) << r.err;
}

// A model whose map holds V at every hour (the oracle: the stair edge) draws, unasked, only the hours in
// which the robot moved or was hurt: office_week's working hours, 08 to 17, not the evening at the dock.
TEST(ModelPictures, OnlyTheHoursTheRobotWorked) {
  const fs::path dir = scratch("model_pictures");
  const Result r = run_groundhog({"run", scenario_path("office_week.yaml").string(), "--quiet", "--days", "1",
                                  "--set", "learning.model=oracle", "--out", (dir / "run").string()});
  ASSERT_EQ(r.code, 0) << r.err;
  std::vector<std::string> drawn;
  for (const auto& entry : fs::directory_iterator(dir / "run" / "vmaps"))
    drawn.push_back(entry.path().filename());
  std::sort(drawn.begin(), drawn.end());
  std::vector<std::string> expected;
  for (int hour = 8; hour <= 17; ++hour) {
    char name[32];
    std::snprintf(name, sizeof name, "day1_Mon_h%02d.png", hour);
    expected.push_back(name);
  }
  EXPECT_EQ(drawn, expected);
}

// docs/models.md: an hour's V-map is drawn at the day's end from what the model learned by then. Experiment 1
// starts at 14:00 with nothing learned, so its 14:00 map held no V when the hour began; the foot hit in
// trial 2 puts V there, and the map of that hour is drawn.
TEST(ModelPictures, DrawnAtTheDaysEndFromWhatWasLearned) {
  const fs::path dir = scratch("model_pictures_end");
  const Result r = run_groundhog(
      {"run", scenario_path("experiment1.yaml").string(), "--quiet", "--out", (dir / "run").string()});
  ASSERT_EQ(r.code, 0) << r.err;
  std::vector<std::string> drawn;
  for (const auto& entry : fs::directory_iterator(dir / "run" / "vmaps"))
    drawn.push_back(entry.path().filename());
  EXPECT_EQ(drawn, std::vector<std::string>{"day1_Mon_h14.png"});
}

INSTANTIATE_TEST_SUITE_P(Models, EveryModel, ::testing::ValuesIn(conditioning::kAllModelKinds),
                         [](const auto& param_info) {
                           return std::string(conditioning::model_name(param_info.param));
                         });

}  // namespace
}  // namespace groundhog::reliability
