// `groundhog compare` as a user runs it: every combination run once, tabulated, resumed, bad files refused.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "app/cli_support.h"
#include "support/output_files.h"

namespace {

using groundhog::testing::groundhog;
using groundhog::testing::read_csv;
using groundhog::testing::Result;
using groundhog::testing::scratch;
using groundhog::testing::slurp;
using ::testing::HasSubstr;
using ::testing::Not;

namespace fs = std::filesystem;
const fs::path kScenarios = fs::path(GROUNDHOG_SOURCE_DIR) / "scenarios";

// A comparison of one scenario, two models and some seeds, one simulated day each, no pictures.
fs::path write_comparison(const fs::path& dir, const std::string& scenario, const std::string& seeds,
                          const std::string& second_model = "none",
                          const std::string& first_model = "rescorla_wagner") {
  const fs::path file = dir / "quick.yaml";
  std::ofstream(file) << "scenarios: [" << (kScenarios / scenario).string() << "]\n"
                      << "models: [" << first_model << ", " << second_model << "]\n"
                      << "seeds: " << seeds << "\n"
                      << "set: [run.days=1, pictures.vmaps=none, pictures.learning_curve=false]\n";
  return file;
}

// The corridor has nothing random in it: every seed gives the same run, which the table and a warning say.
TEST(Compare, RunsEveryCombinationOnceAndSaysWhichSeedsChangedNothing) {
  const fs::path dir = scratch("compare_all");
  const fs::path file = write_comparison(dir, "corridor.yaml", "[1, 2]");
  const Result r = groundhog("compare " + file.string() + " -j 2 --out " + (dir / "out").string());
  ASSERT_EQ(r.code, 0) << r.err;
  const auto runs = read_csv(dir / "out" / "compare.csv");
  ASSERT_EQ(runs.size(), 4u);
  for (const auto& run : runs) {
    EXPECT_EQ(run.at("finished"), "true");
    EXPECT_TRUE(fs::exists(dir / "out" / run.at("folder") / "days.csv")) << run.at("folder");
  }
  EXPECT_EQ(runs[0].at("fingerprint"), runs[1].at("fingerprint"));
  EXPECT_THAT(r.err, HasSubstr("corridor / rescorla_wagner: 2 seeds gave 1 distinct run"));
  for (const auto& row : read_csv(dir / "out" / "table.csv")) {
    EXPECT_THAT(row.at("n"), ::testing::AnyOf("0", "2")) << row.at("metric");  // 0: nobody near
    EXPECT_EQ(row.at("distinct"), "1") << row.at("metric");
  }
  for (const char* written : {"table.md", "manifest.csv", "hurt_per_day_corridor.png",
                              "bumps_dangers_per_day_corridor.png", "brier_per_day_corridor.png"})
    EXPECT_TRUE(fs::exists(dir / "out" / written)) << written;
}

// The table's mean and interval are those of the runs' values: t with n - 1 = 2 degrees of freedom.
// report.html: table.md's tables and plots as a page, and every run linked to its own report.
TEST(Compare, WritesAPageLinkingEveryRunsReport) {
  const fs::path dir = scratch("compare_page");
  const fs::path file = write_comparison(dir, "corridor.yaml", "[1]");
  const Result r = groundhog("compare " + file.string() + " --out " + (dir / "out").string());
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string page = slurp(dir / "out" / "report.html");
  EXPECT_THAT(page, HasSubstr("<h2>Headline</h2>"));
  EXPECT_THAT(page, HasSubstr("<img alt=\"hurt per day\" src=\"hurt_per_day_corridor.png\">"));
  for (const auto& run : read_csv(dir / "out" / "compare.csv")) {
    const std::string link = run.at("folder") + "/report.html";
    EXPECT_THAT(page, HasSubstr("href=\"" + link + "\"")) << link;
    EXPECT_TRUE(fs::exists(dir / "out" / link)) << link;
  }
}

TEST(Compare, TabulatesTheMeanAndTIntervalOfTheRuns) {
  const fs::path dir = scratch("compare_table");
  const fs::path file = write_comparison(dir, "office_week.yaml", "[1, 2, 3]", "decay");
  const Result r = groundhog("compare " + file.string() + " --quiet --out " + (dir / "out").string());
  ASSERT_EQ(r.code, 0) << r.err;
  std::vector<double> hurt;
  for (const auto& run : read_csv(dir / "out" / "compare.csv"))
    if (run.at("model") == "rescorla_wagner") hurt.push_back(std::stod(run.at("hurt")));
  ASSERT_EQ(hurt.size(), 3u);
  const double mean = (hurt[0] + hurt[1] + hurt[2]) / 3.0;
  double ss = 0.0;
  for (double h : hurt) ss += (h - mean) * (h - mean);
  const double half_width = 4.302652729911275 * std::sqrt(ss / 2.0) / std::sqrt(3.0);
  bool found = false;
  for (const auto& row : read_csv(dir / "out" / "table.csv")) {
    if (row.at("model") != "rescorla_wagner" || row.at("metric") != "hurt") continue;
    found = true;
    EXPECT_EQ(row.at("n"), "3");
    EXPECT_NEAR(std::stod(row.at("mean")), mean, 1e-9);
    EXPECT_NEAR(std::stod(row.at("half_width")), half_width, 1e-6);
  }
  EXPECT_TRUE(found);
  // decay is tested against the baseline on the same seeds.
  for (const auto& row : read_csv(dir / "out" / "table.csv")) {
    if (row.at("model") == "decay" && row.at("metric") == "hurt") {
      EXPECT_EQ(row.at("baseline"), "rescorla_wagner");
      EXPECT_FALSE(row.at("wilcoxon_p").empty());
    }
  }
}

// Whatever the tuning, the oracle is hurt no more than a robot that learns nothing, on the same seeds.
TEST(Compare, TheOracleIsHurtNoMoreThanNone) {
  const fs::path dir = scratch("compare_oracle");
  const fs::path file = write_comparison(dir, "office_week.yaml", "[1, 2, 3]", "none", "oracle");
  const Result r = groundhog("compare " + file.string() + " --quiet --out " + (dir / "out").string());
  ASSERT_EQ(r.code, 0) << r.err;
  std::map<std::string, double> hurt;
  int rows = 0;
  for (const auto& row : read_csv(dir / "out" / "table.csv")) {
    ++rows;
    EXPECT_EQ(row.at("scenario"), "office_week");
    if (row.at("metric") == "hurt") hurt[row.at("model")] = std::stod(row.at("mean"));
  }
  EXPECT_EQ(rows % 2, 0);  // each metric once for each of the two models
  ASSERT_EQ(hurt.size(), 2u);
  EXPECT_LE(hurt["oracle"], hurt["none"]);
}

// Run again, a comparison does only what is missing: a run whose folder lost its summary, and the runs of a
// model whose settings changed.
TEST(Compare, ResumesDoingOnlyWhatIsMissing) {
  const fs::path dir = scratch("compare_resume");
  const fs::path file = write_comparison(dir, "corridor.yaml", "[1, 2]");
  const std::string command = "compare " + file.string() + " --out " + (dir / "out").string();
  ASSERT_EQ(groundhog(command).code, 0);
  const Result again = groundhog(command);
  ASSERT_EQ(again.code, 0) << again.err;
  EXPECT_THAT(again.err, HasSubstr("4 finished before"));
  EXPECT_THAT(again.err, Not(HasSubstr("seed 1: done")));

  fs::remove(dir / "out" / "runs" / "corridor" / "none" / "seed-2" / "summary.json");
  const Result one = groundhog(command);
  ASSERT_EQ(one.code, 0) << one.err;
  EXPECT_THAT(one.err, HasSubstr("3 finished before"));
  EXPECT_THAT(one.err, HasSubstr("corridor none seed 2: done"));

  const fs::path changed = write_comparison(dir, "corridor.yaml", "[1, 2]", "decay");
  const Result other = groundhog("compare " + changed.string() + " --out " + (dir / "out").string());
  ASSERT_EQ(other.code, 0) << other.err;
  EXPECT_THAT(other.err, HasSubstr("2 finished before"));
}

// A bad comparison file is refused with its file, line and key, exit 2, before anything is written.
TEST(Compare, RefusesABadFileNamingItsLine) {
  const fs::path dir = scratch("compare_bad");
  const fs::path file = dir / "bad.yaml";
  std::ofstream(file) << "scenarios: [" << (kScenarios / "corridor.yaml").string() << "]\n"
                      << "models:\n  - rescorla_wagner\n  - {model: hopfield}\nseeds: [1]\n";
  const Result r = groundhog("compare " + file.string() + " --out " + (dir / "out").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr(file.string() + ":4:"));
  EXPECT_THAT(r.err, HasSubstr("unknown learning model 'hopfield'"));
  EXPECT_FALSE(fs::exists(dir / "out"));
}

// Two scenarios of one name would share their runs' folders: the second is refused at its line.
TEST(Compare, RefusesTwoScenariosOfOneName) {
  const fs::path dir = scratch("compare_twice");
  const fs::path file = dir / "twice.yaml";
  const std::string corridor = (kScenarios / "corridor.yaml").string();
  std::ofstream(file) << "scenarios:\n  - " << corridor << "\n  - {file: " << corridor
                      << ", set: [run.days=2]}\nmodels: [rescorla_wagner]\nseeds: [1]\n";
  const Result r = groundhog("compare " + file.string() + " --out " + (dir / "out").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr(file.string() + ":3:5: scenarios[1]: a second scenario named 'corridor'"));
  EXPECT_FALSE(fs::exists(dir / "out"));
}

// A scenario key a run would refuse is refused before any run starts.
TEST(Compare, RefusesABadOverrideBeforeRunning) {
  const fs::path dir = scratch("compare_bad_set");
  const fs::path file = dir / "bad.yaml";
  std::ofstream(file) << "scenarios: [" << (kScenarios / "corridor.yaml").string() << "]\n"
                      << "models: [rescorla_wagner]\nseeds: [1, 2]\nset: [run.days=0]\n";
  const Result r = groundhog("compare " + file.string() + " --out " + (dir / "out").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("run.days"));
  EXPECT_FALSE(fs::exists(dir / "out"));
}

}  // namespace

namespace {

// docs/evaluation.md shows scenarios/bench/example.yaml as it is, and the file is a comparison that checks:
// the office's 3 models x 3 seeds and the real floor's 3 x its own 2, the variant's override after the
// model's.
TEST(Compare, TheDocsExampleIsAFileThatChecks) {
  const std::string example = slurp(kScenarios / "bench" / "example.yaml");
  EXPECT_THAT(slurp(fs::path(GROUNDHOG_SOURCE_DIR) / "docs" / "evaluation.md"),
              HasSubstr("```yaml\n" + example + "```"));
  const Result r = groundhog("compare " + (kScenarios / "bench" / "example.yaml").string() + " --dry-run");
  ASSERT_EQ(r.code, 0) << r.err;
  const fs::path listed = scratch("compare_dry") / "runs.csv";
  std::ofstream(listed) << r.out;
  const auto runs = read_csv(listed);
  ASSERT_EQ(runs.size(), 15u);
  EXPECT_EQ(runs[3].at("model"), "decay_1h");
  EXPECT_EQ(runs[3].at("overrides"), "pictures.vmaps=none learning.model=decay learning.decay.time_s=3600");
  EXPECT_EQ(runs[9].at("scenario"), "gdc_week");
  EXPECT_EQ(runs[10].at("seed"), "2");
  EXPECT_THAT(runs[9].at("overrides"), HasSubstr("run.days=15"));
}

}  // namespace
