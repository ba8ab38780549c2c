// Every model beyond the thesis's rule runs the shipped scenarios through the binary and writes the usual
// files: the same bytes twice, and a memory the next run continues from.
#include <algorithm>
#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "groundhog_process.h"

namespace groundhog::reliability {
namespace {

namespace fs = std::filesystem;

struct ModelRun {
  const char* model;
  const char* scenario;
};

// So that a failing case names its model and scenario, not its bytes.
void PrintTo(const ModelRun& run, std::ostream* out) { *out << run.model << " on " << run.scenario; }

class ModelsRun : public ::testing::TestWithParam<ModelRun> {
 protected:
  // The scenario's own days unless `extra` says otherwise.
  Result run(const fs::path& out, std::vector<std::string> extra = {}) const {
    std::vector<std::string> args = {
        "run",       scenario_path(GetParam().scenario).string(),       "--quiet",
        "--set",     std::string("learning.model=") + GetParam().model, "--out",
        out.string()};
    args.insert(args.end(), extra.begin(), extra.end());
    return run_groundhog(args);
  }
};

std::size_t lines(const std::string& text) {
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

// The scenario's whole run ends well and writes what a thesis run writes, its memory in the model's own
// format; run again, it writes the same bytes.
TEST_P(ModelsRun, WritesTheUsualFilesRepeatably) {
  const fs::path dir =
      scratch(std::string(GetParam().model) + "_" + fs::path(GetParam().scenario).stem().string());
  const Result first = run(dir / "first");
  ASSERT_EQ(first.code, 0) << first.err;
  for (const char* file :
       {"updates.csv", "events.csv", "days.csv", "errands.csv", "memory.txt", "summary.json"})
    EXPECT_TRUE(fs::is_regular_file(dir / "first" / file)) << file;
  EXPECT_TRUE(fs::is_directory(dir / "first" / "vmaps"));
  EXPECT_GT(lines(slurp(dir / "first" / "updates.csv")), 1u) << "nothing was learned";
  EXPECT_THAT(slurp(dir / "first" / "memory.txt"),
              ::testing::HasSubstr(std::string("\ngroundhog-model ") + GetParam().model + " 1\n"));
  const nlohmann::json summary = nlohmann::json::parse(slurp(dir / "first" / "summary.json"));
  EXPECT_EQ(summary.at("learning_model"), GetParam().model);
  EXPECT_FALSE(summary.at("interrupted").get<bool>());
  EXPECT_EQ(summary.at("days"), summary.at("days_requested"));

  const Result second = run(dir / "second");
  ASSERT_EQ(second.code, 0) << second.err;
  for (const char* file : {"updates.csv", "days.csv", "memory.txt"}) {
    SCOPED_TRACE(file);
    EXPECT_EQ(first_difference(slurp(dir / "first" / file), slurp(dir / "second" / file)), "");
  }
}

// The memory a day's run saves is one the next day's run continues from.
TEST_P(ModelsRun, ContinuesFromItsSavedMemory) {
  const fs::path dir = scratch(std::string(GetParam().model) + "_continue");
  const Result first = run(dir / "first", {"--days", "1", "--memory-out", (dir / "memory.txt").string()});
  ASSERT_EQ(first.code, 0) << first.err;
  const Result next = run(dir / "next", {"--days", "1", "--memory-in", (dir / "memory.txt").string()});
  EXPECT_EQ(next.code, 0) << next.err;
}

INSTANTIATE_TEST_SUITE_P(Scenarios, ModelsRun,
                         ::testing::Values(ModelRun{"rw_compound", "corridor.yaml"},
                                           ModelRun{"pearce_hall", "corridor.yaml"},
                                           ModelRun{"rw_compound", "office_week.yaml"},
                                           ModelRun{"pearce_hall", "office_week.yaml"}),
                         [](const ::testing::TestParamInfo<ModelRun>& param) {
                           return std::string(param.param.model) + "_" +
                                  fs::path(param.param.scenario).stem().string();
                         });

}  // namespace
}  // namespace groundhog::reliability
