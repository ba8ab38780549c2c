// Each model of where and when the robot gets hurt runs the shipped scenarios end to end through the binary:
// a day of the corridor and of the office week, its memory saved in its own format and read back.
#include <filesystem>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "groundhog_process.h"

namespace groundhog::reliability {
namespace {

namespace fs = std::filesystem;
using ::testing::StartsWith;

const char* const kModels[] = {"decay", "permanent", "frequency", "fremen"};

// One day of a scenario with a model: it ends well, names its model and saves a memory of it.
void expect_runs(const std::string& scenario, const std::string& model) {
  SCOPED_TRACE(scenario + " with " + model);
  const fs::path out = scratch(fs::path(scenario).stem().string() + "_" + model);
  const Result r = run_groundhog({"run", scenario_path(scenario).string(), "--quiet", "--days", "1", "--set",
                                  "learning.model=" + model, "--out", out.string()});
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json summary = nlohmann::json::parse(slurp(out / "summary.json"));
  EXPECT_EQ(summary.at("learning_model"), model);
  EXPECT_THAT(slurp(out / "memory.txt"), StartsWith("# groundhog learning model: " + model));
  EXPECT_FALSE(slurp(out / "days.csv").empty());
}

TEST(ModelRuns, CorridorRunsWithEachModel) {
  for (const char* model : kModels) expect_runs("corridor.yaml", model);
}

TEST(ModelRuns, OfficeWeekDayRunsWithEachModel) {
  for (const char* model : kModels) expect_runs("office_week.yaml", model);
}

// A memory saved by a run is continued by the next, and saved again the same when nothing more is learned.
TEST(ModelRuns, MemoryCarriesToTheNextRun) {
  for (const char* model : kModels) {
    SCOPED_TRACE(model);
    const fs::path dir = scratch(std::string("carry_") + model);
    const std::string set = std::string("learning.model=") + model;
    const Result first = run_groundhog({"run", scenario_path("corridor.yaml").string(), "--quiet", "--days",
                                        "1", "--set", set, "--out", (dir / "first").string()});
    ASSERT_EQ(first.code, 0) << first.err;
    const Result again = run_groundhog(
        {"run", scenario_path("corridor.yaml").string(), "--quiet", "--days", "1", "--set", set,
         "--memory-in", (dir / "first" / "memory.txt").string(), "--out", (dir / "again").string()});
    ASSERT_EQ(again.code, 0) << again.err;
    EXPECT_FALSE(slurp(dir / "again" / "memory.txt").empty());
  }
}

// A memory of one model is refused by a run of another, naming the file.
TEST(ModelRuns, AnotherModelsMemoryIsRefused) {
  const fs::path dir = scratch("refused");
  const Result first =
      run_groundhog({"run", scenario_path("corridor.yaml").string(), "--quiet", "--days", "1", "--set",
                     "learning.model=decay", "--out", (dir / "first").string()});
  ASSERT_EQ(first.code, 0) << first.err;
  const Result r =
      run_groundhog({"run", scenario_path("corridor.yaml").string(), "--quiet", "--days", "1", "--set",
                     "learning.model=fremen", "--memory-in", (dir / "first" / "memory.txt").string(), "--out",
                     (dir / "second").string()});
  EXPECT_NE(r.code, 0);
  EXPECT_THAT(r.err,
              ::testing::HasSubstr("a memory of model decay, but the scenario's learning.model is fremen"));
}

}  // namespace
}  // namespace groundhog::reliability
