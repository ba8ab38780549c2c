// `groundhog sweep` and `groundhog aggregate` as a user runs them: a grid expanded into rows, rows run one
// by one or all at once with the same bytes, a stopped row run again and nothing else, scripts for Slurm.
#include <algorithm>
#include <chrono>
#include <csignal>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <set>
#include <spawn.h>
#include <string>
#include <sys/stat.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "app/cli_support.h"
#include "support/output_files.h"

extern char** environ;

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

// Models over a grid of two axes (2 x the days' points) and two seeds: 8 rows a model with one day value.
fs::path write_sweep(const fs::path& dir, const std::string& scenario = "corridor.yaml",
                     const std::string& days = "[1]", const std::string& extra = "",
                     const std::string& models = "[rescorla_wagner, decay]") {
  const fs::path file = dir / "sweep.yaml";
  std::ofstream(file) << "name: grid\n"
                      << "scenarios: [" << (kScenarios / scenario).string() << "]\n"
                      << "models: " << models << "\n"
                      << "grid:\n"
                      << "  - {key: conditioning.alpha, range: {from: 0.25, to: 0.5, step: 0.25}}\n"
                      << "  - {key: run.days, values: " << days << "}\n"
                      << "seeds: [1, 2]\n"
                      << "set: [pictures.vmaps=none, pictures.learning_curve=false]\n"
                      << extra;
  return file;
}

// A sweep file of the corridor: line 1 the scenario, line 2 the models, then `rest` (grid, seeds, set).
fs::path write_corridor_sweep(const fs::path& file, const std::string& models, const std::string& rest) {
  std::ofstream(file) << "scenarios: [" << (kScenarios / "corridor.yaml").string() << "]\n"
                      << "models: " << models << "\n"
                      << rest;
  return file;
}

std::string run_folder(const fs::path& out, std::size_t row) {
  return (out / read_csv(out / "manifest.csv").at(row).at("folder")).string();
}

// summary.json without what differs from one run to the next of the same row: timings and memory.
nlohmann::json summary_without_timings(const fs::path& folder) {
  nlohmann::json j = nlohmann::json::parse(slurp(folder / "summary.json"));
  for (const char* key : {"wall_time_s", "picture_time_s", "peak_memory_mib"}) j.erase(key);
  return j;
}

TEST(Sweep, ExpandsTheGridIntoRowsTheLastAxisFastest) {
  const fs::path dir = scratch("sweep_rows");
  const Result r = groundhog("sweep " + write_sweep(dir, "corridor.yaml", "[1, 2]").string() + " --dry-run");
  ASSERT_EQ(r.code, 0) << r.err;
  std::ofstream(dir / "manifest.csv") << r.out;
  const auto rows = read_csv(dir / "manifest.csv");
  ASSERT_EQ(rows.size(), 16u);
  EXPECT_EQ(rows[0].at("model"), "rescorla_wagner_alpha-0.25_days-1");
  EXPECT_EQ(rows[2].at("model"), "rescorla_wagner_alpha-0.25_days-2");
  EXPECT_EQ(rows[4].at("model"), "rescorla_wagner_alpha-0.5_days-1");
  EXPECT_EQ(rows[8].at("model"), "decay_alpha-0.25_days-1");
  EXPECT_EQ(rows[1].at("seed"), "2");
  EXPECT_THAT(rows[6].at("overrides"),
              HasSubstr("learning.model=rescorla_wagner conditioning.alpha=0.5 run.days=2"));
  for (std::size_t i = 0; i < rows.size(); ++i) EXPECT_EQ(rows[i].at("index"), std::to_string(i));
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(Sweep, ARangeHoldsItsEndAndShortNumbers) {
  const fs::path dir = scratch("sweep_range");
  const fs::path file = dir / "range.yaml";
  std::ofstream(file) << "scenarios: [" << (kScenarios / "corridor.yaml").string() << "]\n"
                      << "models: [rescorla_wagner]\n"
                      << "grid: [{key: conditioning.alpha, range: {from: 0.1, to: 0.3, step: 0.1}}]\n"
                      << "seeds: [1]\n";
  const Result r = groundhog("sweep " + file.string() + " --dry-run");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("conditioning.alpha=0.1\n"));
  EXPECT_THAT(r.out, HasSubstr("conditioning.alpha=0.2\n"));
  EXPECT_THAT(r.out, HasSubstr("conditioning.alpha=0.3\n"));
  EXPECT_THAT(r.out, Not(HasSubstr("0.30000")));
}

TEST(Sweep, RefusesABadGridNamingItsLineAndKey) {
  const fs::path dir = scratch("sweep_bad");
  const fs::path file = dir / "bad.yaml";
  std::ofstream(file) << "scenarios: [" << (kScenarios / "corridor.yaml").string() << "]\n"
                      << "models: [rescorla_wagner]\n"
                      << "grid:\n"
                      << "  - {key: conditioning.alpha, range: {from: 0.5, to: 0.1, step: 0.1}}\n"
                      << "seeds: [1]\n";
  const Result r = groundhog("sweep " + file.string() + " --local --out " + (dir / "out").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("bad.yaml:4:"));
  EXPECT_THAT(r.err, HasSubstr("grid[0].range.to"));
  EXPECT_FALSE(fs::exists(dir / "out"));
}

// A misspelt axis key is told at the key's line, not at its values'.
TEST(Sweep, RefusesAMisspeltGridKeyAtItsLine) {
  const fs::path dir = scratch("sweep_misspelt");
  const fs::path file = dir / "misspelt.yaml";
  // The sweep of one axis, its key on line 4 and its values on line 5.
  const auto sweep = [&](const std::string& key, const std::string& values) {
    write_corridor_sweep(file, "[rescorla_wagner]",
                         "grid:\n  - key: " + key + "\n    " + values + "\nseeds: [1]\n");
    const Result r = groundhog("sweep " + file.string() + " --local --out " + (dir / "out").string());
    EXPECT_EQ(r.code, 2);
    EXPECT_FALSE(fs::exists(dir / "out"));
    return r.err;
  };
  EXPECT_THAT(
      sweep("planner.v_weigth", "range: {from: 2, to: 8, step: 3}"),
      HasSubstr("misspelt.yaml:4:10: grid[0].key: --set planner.v_weigth=2: planner.v_weigth: unknown key"));
  // A mapping on the way misspelt is the key's too.
  EXPECT_THAT(sweep("planer.v_weight", "values: [1, 2]"),
              HasSubstr("misspelt.yaml:4:10: grid[0].key: --set planer.v_weight=1: planer: unknown key"));
  // A bad value is still told at the value.
  EXPECT_THAT(sweep("planner.v_weight", "values: [1, -2]"),
              HasSubstr("misspelt.yaml:5:17: grid[0].values[1]: --set planner.v_weight=-2"));
  // And so is a misspelt key within a value.
  EXPECT_THAT(
      sweep("planner", "values: [\"{v_weigth: 2}\"]"),
      HasSubstr("misspelt.yaml:5:14: grid[0].values[0]: --set planner={v_weigth: 2}: planner.v_weigth: "
                "unknown key"));
}

// The same override in two scenarios' `set`s is told at the set of the scenario that refuses it, naming
// that scenario.
TEST(Sweep, RefusesAnOverrideAtTheSetOfTheScenarioThatRefusesIt) {
  const fs::path dir = scratch("sweep_two_sets");
  const fs::path file = dir / "two.yaml";
  std::ofstream(file) << "scenarios:\n"
                      << "  - {file: " << (kScenarios / "corridor.yaml").string()
                      << ", set: [missions.route.start=10:00]}\n"
                      << "  - {file: " << (kScenarios / "experiment1.yaml").string()
                      << ", set: [missions.route.start=10:00]}\n"
                      << "models: [decay]\nseeds: [1]\n";
  const Result r = groundhog("sweep " + file.string() + " --dry-run");
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("two.yaml:3:"));
  EXPECT_THAT(r.err,
              HasSubstr(": scenarios[1].set[0]: --set missions.route.start=10:00: missions.route.start: "
                        "the route's start 10:00 is before each day of the run begins (run.start.time "
                        "14:00): it would never run (reading experiment1.yaml)"));
}

// A key both a `set` and the grid give would have the grid's values replace the set's on every run.
TEST(Sweep, RefusesAKeyBothSetAndTheGridGive) {
  const fs::path dir = scratch("sweep_set_and_grid");
  const fs::path file = dir / "twice.yaml";
  const auto sweep = [&](const std::string& models, const std::string& set) {
    write_corridor_sweep(
        file, models,
        "grid:\n  - {key: conditioning.alpha, values: [0.5, 1]}\nseeds: [1]\nset: " + set + "\n");
    const Result r = groundhog("sweep " + file.string() + " --local --out " + (dir / "out").string());
    EXPECT_EQ(r.code, 2);
    EXPECT_FALSE(fs::exists(dir / "out"));
    return r.err;
  };
  EXPECT_THAT(sweep("[rescorla_wagner]", "[run.days=1, conditioning.alpha=0.25]"),
              HasSubstr("twice.yaml:4:11: grid[0].key: is also given by set[1] on line 6 "
                        "(conditioning.alpha=0.25): the grid's values would replace it on every run"));
  EXPECT_THAT(sweep("[{model: decay, set: [conditioning.alpha=0.25]}]", "[run.days=1]"),
              HasSubstr("twice.yaml:4:11: grid[0].key: is also given by models[0].set[0] on line 2 "
                        "(conditioning.alpha=0.25)"));
}

// What `sweep --dry-run` says of a corridor sweep file `name`.yaml that it must refuse.
std::string refusal(const std::string& name, const std::string& models, const std::string& rest) {
  const fs::path file = write_corridor_sweep(scratch("sweep_" + name) / (name + ".yaml"), models, rest);
  const Result r = groundhog("sweep " + file.string() + " --dry-run");
  EXPECT_EQ(r.code, 2);
  return r.err;
}

// The model is `models`' to give: an axis of it would run another model than its variants are named after.
TEST(Sweep, RefusesTheModelAsAnAxis) {
  EXPECT_THAT(refusal("model", "[rescorla_wagner]",
                      "grid: [{key: learning.model, values: [decay, none]}]\nseeds: [1]\n"),
              HasSubstr("model.yaml:3:14: grid[0].key: the models are given by `models`"));
}

// What the file's own sections give, a `set` may not: the seed (the run's seed would replace it), the
// model (a variant would run another model than it is named after), and in a model's `set` or on the grid
// the scenario's name (one scenario's runs would be in two folders, or two rows in one).
TEST(Sweep, RefusesInASetWhatTheFilesSectionsGive) {
  EXPECT_THAT(refusal("seed", "[rescorla_wagner]", "seeds: [1]\nset: [seed=5]\n"),
              HasSubstr("seed.yaml:4:7: set[0]: the seeds are given by `seeds`, not by a `set`"));
  EXPECT_THAT(
      refusal("model_set", "[decay, {name: d, model: decay, set: [learning.model=oracle]}]", "seeds: [1]\n"),
      HasSubstr("model_set.yaml:2:47: models[1].set[0]: the models are given by `models`, not by a "
                "model's `set`"));
  EXPECT_THAT(
      refusal("name_set", "[decay, {name: d, model: decay, set: [name=other]}]", "seeds: [1]\n"),
      HasSubstr("name_set.yaml:2:47: models[1].set[0]: a scenario's name is given in its entry's `set`"));
  EXPECT_THAT(refusal("name_axis", "[decay]", "grid: [{key: name, values: [a, b]}]\nseeds: [1]\n"),
              HasSubstr("name_axis.yaml:3:14: grid[0].key: a scenario's name is given in its entry's `set`"));
  // The file's `set` may name its one scenario.
  const fs::path named = write_corridor_sweep(scratch("sweep_name_ok") / "named.yaml",
                                              "[decay, rescorla_wagner]", "seeds: [1]\nset: [name=other]\n");
  const Result r = groundhog("sweep " + named.string() + " --dry-run");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("runs/other/rescorla_wagner/seed-1"));
}

// A model's name names its runs' folders: one that is no folder name is refused at its key, saying so.
TEST(Sweep, RefusesAModelNameThatIsNoFolderNameAtItsKey) {
  EXPECT_THAT(refusal("model_name", "[decay, {name: \"a/b\", model: decay}]", "seeds: [1]\n"),
              HasSubstr("model_name.yaml:2:24: models[1].name: a model's name must be one folder name of "
                        "letters, digits, '_', '-' and '.' (it names its runs' folders "
                        "runs/<scenario>/<name>), not 'a/b'"));
}

// An override of a mapping above the model is caught once the variant's scenario is read.
TEST(Sweep, RefusesAVariantWhoseOverridesChangeItsModel) {
  EXPECT_THAT(refusal("mapping", "[decay, {name: d, model: decay, set: [\"learning={model: oracle}\"]}]",
                      "seeds: [1]\n"),
              HasSubstr("mapping.yaml:2:17: models[1]: its overrides make the learning model 'oracle', not "
                        "'decay': the models are given by `models`"));
}

// A problem found in the scenario itself, not in an override, names the variant that was being read.
TEST(Sweep, RefusesAScenarioProblemNamingTheVariant) {
  const std::string err =
      refusal("late", "[decay]", "grid: [{key: run.start.time, values: [\"10:30\"]}]\nseeds: [1]\n");
  EXPECT_THAT(err,
              HasSubstr("corridor.yaml:52:12: missions.route.start: the route's start 10:00 is before each "
                        "day of the run begins (run.start.time 10:30)"));
  EXPECT_THAT(err, HasSubstr("(reading it for the variant 'decay_time-10_30', "));
  EXPECT_THAT(err, HasSubstr("late.yaml:2:10: models[0])"));
}

// Two variants that read the same scenario are refused at the second model, which names them both.
TEST(Sweep, RefusesTwoVariantsOfOneScenarioAtTheSecondModel) {
  EXPECT_THAT(
      refusal("twins", "\n  - rescorla_wagner\n  - {name: rw2, model: rescorla_wagner}", "seeds: [1]\n"),
      HasSubstr("twins.yaml:4:5: models[1]: the variants 'rescorla_wagner' and 'rw2' make the same "
                "scenario of " +
                (kScenarios / "corridor.yaml").string()));
}

// Two points of the grid whose values read the same are refused at the second value.
TEST(Sweep, RefusesTwoGridPointsOfOneScenarioAtTheSecondValue) {
  EXPECT_THAT(
      refusal("twin_points", "[decay]",
              "grid:\n  - key: places.start\n    values: [\"[1.95, 0.6, 90]\", \"[1.95,0.6,90]\"]\n"
              "seeds: [1]\n"),
      HasSubstr("twin_points.yaml:5:33: grid[0].values[1]: the variants 'decay_start-_1.95__0.6__90_' and "
                "'decay_start-_1.95_0.6_90_' make the same scenario"));
}

// Variants whose scenarios differ as read but whose runs come out the same are run, and the sweep says so;
// with a grid the progress line counts variants, not models.
TEST(Sweep, WarnsOfVariantsWhoseRunsAreTheSame) {
  const fs::path dir = scratch("sweep_same_runs");
  const fs::path file = dir / "same.yaml";
  // The decay model's time constant: the thesis's rule never reads it.
  write_corridor_sweep(file, "[rescorla_wagner]",
                       "grid: [{key: learning.decay.time_s, values: [3600, 7200]}]\nseeds: [1, 2]\n"
                       "set: [run.days=1, pictures.vmaps=none, pictures.learning_curve=false]\n");
  const Result r = groundhog("sweep " + file.string() + " --local --out " + (dir / "out").string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr("sweep: 1 scenario x 2 variants x 2 seeds"));
  EXPECT_THAT(r.err,
              HasSubstr("corridor / rescorla_wagner_time_s-3600 and rescorla_wagner_time_s-7200: each of "
                        "2 seeds made the same run for both"));
  EXPECT_THAT(slurp(dir / "out" / "table.md"), HasSubstr("each of 2 seeds made the same run for both"));
}

TEST(Sweep, RefusesATaskBeyondTheRows) {
  const fs::path dir = scratch("sweep_task_range");
  const Result r =
      groundhog("sweep " + write_sweep(dir).string() + " --task 8 --out " + (dir / "out").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("the sweep has 8 rows, 0 to 7"));
  EXPECT_FALSE(fs::exists(dir / "out"));
}

// Every file of a run is the same whether a local sweep ran it or a task did (SLURM_ARRAY_TASK_ID picking
// the row as under Slurm); summary.json apart from its timings.
TEST(Sweep, ATaskWritesTheBytesALocalSweepWrites) {
  const fs::path dir = scratch("sweep_same");
  const fs::path file = write_sweep(dir, "office_week.yaml");
  const Result local =
      groundhog("sweep " + file.string() + " --local -j 2 --quiet --out " + (dir / "local").string());
  ASSERT_EQ(local.code, 0) << local.err;
  for (int row = 0; row < 8; ++row) {
    const Result task = groundhog("sweep " + file.string() + " --out " + (dir / "tasks").string() +
                                  " --task " + std::to_string(row));
    ASSERT_EQ(task.code, 0) << task.err;
  }
  for (std::size_t row = 0; row < 8; ++row) {
    const fs::path a = run_folder(dir / "local", row);
    const fs::path b = run_folder(dir / "tasks", row);
    std::set<std::string> files;
    for (const auto& entry : fs::directory_iterator(a)) files.insert(entry.path().filename().string());
    for (const auto& entry : fs::directory_iterator(b))
      EXPECT_TRUE(files.count(entry.path().filename().string()));
    for (const std::string& name : files) {
      if (name == "summary.json") continue;
      EXPECT_EQ(slurp(a / name), slurp(b / name)) << row << " " << name;
    }
    EXPECT_EQ(summary_without_timings(a), summary_without_timings(b)) << row;
  }
  const Result aggregate = groundhog("aggregate " + (dir / "tasks").string());
  ASSERT_EQ(aggregate.code, 0) << aggregate.err;
  for (const char* name : {"table.csv", "table.md", "compare.csv"})
    EXPECT_EQ(slurp(dir / "local" / name), slurp(dir / "tasks" / name)) << name;
}

TEST(Sweep, AFinishedRowIsNotRunAgain) {
  const fs::path dir = scratch("sweep_skip");
  const fs::path file = write_sweep(dir);
  const std::string task = "sweep " + file.string() + " --out " + (dir / "out").string() + " --task 5";
  ASSERT_EQ(groundhog(task).code, 0);
  const fs::path summary = fs::path(run_folder(dir / "out", 5)) / "summary.json";
  const auto written = fs::last_write_time(summary);
  const Result again = groundhog(task);
  ASSERT_EQ(again.code, 0) << again.err;
  EXPECT_THAT(again.err, HasSubstr("finished before: nothing to do"));
  EXPECT_EQ(fs::last_write_time(summary), written);
}

// Starts the binary without waiting for it.
pid_t start(const std::vector<std::string>& args, const fs::path& log) {
  std::vector<char*> argv;
  argv.push_back(const_cast<char*>(GROUNDHOG_BINARY));
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  posix_spawn_file_actions_addopen(&files, STDERR_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = -1;
  EXPECT_EQ(posix_spawn(&pid, GROUNDHOG_BINARY, &files, nullptr, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&files);
  return pid;
}

// Whether a run has begun simulating: its staging folder is made once it catches signals.
bool staging(const fs::path& folder) {
  if (!fs::exists(folder.parent_path())) return false;
  std::string prefix(1, '.');
  prefix += folder.filename().string();
  prefix += ".staging.";
  for (const auto& entry : fs::directory_iterator(folder.parent_path()))
    if (entry.path().filename().string().rfind(prefix, 0) == 0) return true;
  return false;
}

// As `scancel` does: SIGTERM mid-run. The row keeps an interrupted summary, counts as missing, and is the
// only one a second pass runs.
TEST(Sweep, AStoppedRowIsMissingAndTheOnlyOneRunAgain) {
  const fs::path dir = scratch("sweep_stopped");
  const fs::path file = write_sweep(dir, "office_week.yaml", "[1, 8]", "", "[rescorla_wagner]");
  const fs::path out = dir / "out";
  const std::string base = "sweep " + file.string() + " --out " + out.string();
  ASSERT_EQ(groundhog(base).code, 0);  // the manifest alone
  for (int row : {0, 1, 4, 5}) ASSERT_EQ(groundhog(base + " --task " + std::to_string(row)).code, 0);
  const fs::path stopped = run_folder(out, 3);
  const pid_t pid = start({"sweep", file.string(), "--out", out.string(), "--task", "3"}, dir / "task3.log");
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (!staging(stopped) && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ASSERT_TRUE(staging(stopped)) << slurp(dir / "task3.log");
  const Result twice = groundhog(base + " --task 3");
  EXPECT_EQ(twice.code, 1);
  EXPECT_THAT(twice.err, HasSubstr("is being run by another process"));
  ::kill(pid, SIGTERM);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  EXPECT_NE(WEXITSTATUS(status), 0);
  EXPECT_TRUE(nlohmann::json::parse(slurp(stopped / "summary.json")).at("interrupted").get<bool>());

  // Killed outright, a row leaves nothing that looks finished.
  const fs::path killed = run_folder(out, 2);
  const pid_t victim =
      start({"sweep", file.string(), "--out", out.string(), "--task", "2"}, dir / "task2.log");
  while (!staging(killed) && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ASSERT_TRUE(staging(killed)) << slurp(dir / "task2.log");
  ::kill(victim, SIGKILL);
  ASSERT_EQ(::waitpid(victim, &status, 0), victim);
  EXPECT_FALSE(fs::exists(killed / "summary.json"));

  Result missing = groundhog(base + " --missing");
  ASSERT_EQ(missing.code, 0) << missing.err;
  EXPECT_EQ(missing.out, "2-3,6-7\n");
  const Result partial = groundhog("aggregate " + out.string());
  EXPECT_EQ(partial.code, 1);
  EXPECT_THAT(partial.err, HasSubstr("4 of 8 runs are missing, rows 2-3,6-7"));

  std::vector<fs::file_time_type> before;
  for (int row : {0, 1, 4, 5})
    before.push_back(fs::last_write_time(fs::path(run_folder(out, row)) / "summary.json"));
  const Result rest = groundhog(base + " --local -j 2");
  ASSERT_EQ(rest.code, 0) << rest.err;
  EXPECT_THAT(rest.err, HasSubstr("8 runs, 4 finished before"));
  std::size_t k = 0;
  for (int row : {0, 1, 4, 5})
    EXPECT_EQ(fs::last_write_time(fs::path(run_folder(out, row)) / "summary.json"), before[k++]) << row;
  EXPECT_FALSE(nlohmann::json::parse(slurp(stopped / "summary.json")).at("interrupted").get<bool>());
  missing = groundhog(base + " --missing");
  EXPECT_EQ(missing.out, "\n");
  EXPECT_EQ(groundhog("aggregate " + out.string()).code, 0);
}

// Before any row has run, aggregate writes the tables with every cell a dash (table.csv with n = 0),
// draws no plots, and says which rows are missing.
TEST(Sweep, AggregateBeforeAnyRowFinishedTabulatesDashes) {
  const fs::path dir = scratch("sweep_none_finished");
  const fs::path out = dir / "out";
  ASSERT_EQ(groundhog("sweep " + write_sweep(dir).string() + " --out " + out.string()).code, 0);
  const Result r = groundhog("aggregate " + out.string());
  EXPECT_EQ(r.code, 1);
  EXPECT_THAT(r.err, HasSubstr("8 of 8 runs are missing, rows 0-7"));
  const std::string table = slurp(out / "table.md");
  EXPECT_THAT(table, HasSubstr("| corridor | rescorla_wagner_alpha-0.25_days-1 | – |  | – |  | – |  |\n"));
  EXPECT_THAT(table, HasSubstr("| corridor | decay_alpha-0.5_days-1 | – |  | – |  | – |  |\n"));
  EXPECT_FALSE(fs::exists(out / "hurt_per_day_corridor.png"));
  EXPECT_THAT(table, Not(HasSubstr(".png")));
  // table.csv lists the same: each variant's run metrics, none with a value.
  const auto rows = read_csv(out / "table.csv");
  EXPECT_EQ(rows.size(), 4u * 14u);
  for (const auto& row : rows) {
    EXPECT_EQ(row.at("n"), "0") << row.at("model") << " " << row.at("metric");
    EXPECT_EQ(row.at("mean"), "") << row.at("model") << " " << row.at("metric");
  }
}

// A sweep.json that is not the sweep's plan is refused with what is wrong, not the JSON reader's words.
TEST(Sweep, AggregateRefusesABrokenPlan) {
  const fs::path dir = scratch("sweep_broken_plan");
  const fs::path out = dir / "out";
  ASSERT_EQ(groundhog("sweep " + write_sweep(dir).string() + " --out " + out.string()).code, 0);
  const nlohmann::json plan = nlohmann::json::parse(slurp(out / "sweep.json"));
  const auto refused = [&](const std::string& text) {
    std::ofstream(out / "sweep.json") << text;
    const Result r = groundhog("aggregate " + out.string());
    EXPECT_EQ(r.code, 2) << text;
    EXPECT_THAT(r.err, Not(HasSubstr("json.exception"))) << text;
    return r.err;
  };
  EXPECT_THAT(refused("{"), HasSubstr("sweep.json: not a sweep's plan: not JSON (at byte 2)"));
  nlohmann::json j = plan;
  j.erase("models");
  EXPECT_THAT(refused(j.dump()), HasSubstr("sweep.json: not a sweep's plan: no list of texts `models`"));
  j = plan;
  j["baseline"] = "nope";
  EXPECT_THAT(refused(j.dump()),
              HasSubstr("sweep.json: not a sweep's plan: its baseline 'nope' is none of its models"));
  j = plan;
  j["runs"] = 5;
  EXPECT_THAT(refused(j.dump()), HasSubstr("sweep.json: counts 5 runs, but "));
  std::ofstream(out / "sweep.json") << plan.dump(2);
  EXPECT_EQ(groundhog("aggregate " + out.string()).code, 1);  // the plan as written: rows missing
}

TEST(Sweep, RefusesAnArrayLargerThanSlurmsDefault) {
  const fs::path dir = scratch("sweep_too_many");
  const fs::path file = dir / "many.yaml";
  std::ofstream(file) << "scenarios: [" << (kScenarios / "corridor.yaml").string() << "]\n"
                      << "models: [rescorla_wagner]\n"
                      << "seeds: {first: 1, count: 1002}\n";
  const Result r = groundhog("sweep " + file.string() + " --emit slurm --out " + (dir / "out").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("1002 runs are more than a job array of Slurm's default MaxArraySize (1001)"));
  EXPECT_FALSE(fs::exists(dir / "out"));
}

// docs/sweeps.md's example: 2 models x 3 x 3 points x 10 seeds.
TEST(Sweep, TheDocsExampleIsASweepOf180Rows) {
  const Result r =
      groundhog("sweep " + (kScenarios / "bench" / "sweep_example.yaml").string() + " --dry-run");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 181);
  EXPECT_THAT(r.out, HasSubstr(",decay_1h_alpha-1_v_weight-8,10,"));
}

// A row changed in the file loses its old summary as soon as the new manifest is written: an interrupted
// call must not leave the old run looking finished in the new plan.
TEST(Sweep, AChangedRowLosesItsOldRunWithTheNewManifest) {
  const fs::path dir = scratch("sweep_changed");
  const fs::path out = dir / "out";
  const fs::path file = write_sweep(dir);
  ASSERT_EQ(groundhog("sweep " + file.string() + " --local -j 2 --quiet --out " + out.string()).code, 0);
  const fs::path changed =
      write_sweep(dir, "corridor.yaml", "[1]", "",
                  "[rescorla_wagner, {name: decay, model: decay, set: [learning.decay.time_s=60]}]");
  ASSERT_EQ(groundhog("sweep " + changed.string() + " --out " + out.string()).code, 0);  // the manifest alone
  const Result missing = groundhog("sweep " + changed.string() + " --out " + out.string() + " --missing");
  EXPECT_EQ(missing.out, "4-7\n");
  EXPECT_FALSE(fs::exists(fs::path(run_folder(out, 4)) / "summary.json"));
  EXPECT_TRUE(fs::exists(fs::path(run_folder(out, 0)) / "summary.json"));
}

// Ctrl-C reaches the runs under way at once, not when one of them ends.
TEST(Sweep, AnInterruptStopsTheRunsUnderWay) {
  const fs::path dir = scratch("sweep_interrupt");
  const fs::path out = dir / "out";
  const fs::path file = write_sweep(dir, "office_week.yaml", "[20]", "", "[rescorla_wagner]");
  const pid_t pid =
      start({"sweep", file.string(), "--local", "-j", "2", "--out", out.string()}, dir / "sweep.log");
  const auto both_started = [&] {
    return fs::exists(out / "manifest.csv") && staging(run_folder(out, 0)) && staging(run_folder(out, 1));
  };
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (!both_started() && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ASSERT_TRUE(both_started()) << slurp(dir / "sweep.log");
  ::kill(pid, SIGINT);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  EXPECT_EQ(WEXITSTATUS(status), 1);
  // Twenty weekdays take seconds; stopped, both runs write what they did at their next simulated second.
  for (std::size_t row : {0u, 1u})
    EXPECT_TRUE(nlohmann::json::parse(slurp(fs::path(run_folder(out, row)) / "summary.json"))
                    .at("interrupted")
                    .get<bool>());
  EXPECT_THAT(slurp(dir / "sweep.log"), HasSubstr("interrupted: 0 of 4 runs finished"));
}

TEST(Sweep, TasksRefuseAManifestOfAnotherSweep) {
  const fs::path dir = scratch("sweep_other");
  const fs::path out = dir / "out";
  ASSERT_EQ(groundhog("sweep " + write_sweep(dir).string() + " --out " + out.string()).code, 0);
  const fs::path other = write_sweep(dir, "corridor.yaml", "[1, 2]");
  const Result r = groundhog("sweep " + other.string() + " --out " + out.string() + " --task 0");
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("lists other runs than the sweep file gives now"));
}

TEST(Sweep, EmitsAnArrayOfTheRowsSizedFromAMeasuredDay) {
  const fs::path dir = scratch("sweep_emit");
  const fs::path file = write_sweep(dir, "corridor.yaml", "[1]",
                                    "slurm: {limit: 3, sbatch: [--partition=short, --account=lab]}\n");
  const fs::path out = dir / "out";
  const Result r = groundhog("sweep " + file.string() + " --emit slurm --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr("sweep: measured corridor: one day"));
  const std::string array = slurp(out / "slurm" / "sweep.sbatch");
  EXPECT_THAT(array, HasSubstr("#SBATCH --array=0-7%3\n"));
  EXPECT_THAT(array, HasSubstr("#SBATCH --partition=short\n#SBATCH --account=lab\n"));
  EXPECT_THAT(array, HasSubstr("#SBATCH --time=0-00:"));
  EXPECT_THAT(array, ::testing::MatchesRegex("(.|\n)*#SBATCH --mem=[1-9][0-9]*M\n(.|\n)*"));
  EXPECT_THAT(array, HasSubstr("--task \"$SLURM_ARRAY_TASK_ID\""));
  EXPECT_THAT(slurp(out / "slurm" / "aggregate.sbatch"),
              HasSubstr(" aggregate '" + fs::absolute(out).string()));
  const std::string submit = slurp(out / "slurm" / "submit.sh");
  EXPECT_THAT(submit, HasSubstr("--dependency=afterok:"));
  EXPECT_TRUE((fs::status(out / "slurm" / "submit.sh").permissions() & fs::perms::owner_exec) !=
              fs::perms::none);
  EXPECT_FALSE(fs::exists(out / "slurm" / "probe"));
  EXPECT_EQ(read_csv(out / "manifest.csv").size(), 8u);
}

// sbatch options the scripts write, or the file gives by keys of its own, are refused, abbreviated too, and
// so is an option that is not one long option without blanks.
TEST(Sweep, RefusesSbatchOptionsTheScriptsWrite) {
  const auto refused = [](const std::string& name, const std::string& option) {
    return refusal(name, "[rescorla_wagner]", "seeds: [1]\nslurm: {sbatch: [\"" + option + "\"]}\n");
  };
  EXPECT_THAT(refused("mem", "--mem=1G"), HasSubstr("slurm.sbatch[0]: is --mem: give `memory_mib`"));
  EXPECT_THAT(refused("time", "--time=5"), HasSubstr("slurm.sbatch[0]: is --time: give `time_minutes`"));
  EXPECT_THAT(refused("arr", "--arr=0-1"),
              HasSubstr("slurm.sbatch[0]: could abbreviate --array: the sweep writes it itself"));
  EXPECT_THAT(refused("no_name", "--=x"), HasSubstr("must be one sbatch option in its long form"));
  EXPECT_THAT(refused("short", "-p short"),
              HasSubstr("slurm.sbatch[0]: must be one sbatch option in its long "
                        "form, without spaces, as `--partition=short`"));
  EXPECT_THAT(refused("blank", "--partition=a b"), HasSubstr("must be one sbatch option in its long form"));
  // Other options that begin alike are the file's to give.
  const fs::path file =
      write_corridor_sweep(scratch("sweep_sbatch_ok") / "ok.yaml", "[rescorla_wagner]",
                           "seeds: [1]\nslurm: {sbatch: [--time-min=5, --mem-bind=local]}\n");
  const Result r = groundhog("sweep " + file.string() + " --dry-run");
  EXPECT_EQ(r.code, 0) << r.err;
}

// A folder whose path sbatch would split at a blank, cut at a '#' or read as a pattern at a '%' is
// quoted in the scripts' #SBATCH lines, a quote in it escaped and its '%' doubled; so is a value of the
// file's own options that holds a '#'. A plain line is written as it is.
TEST(Sweep, QuotesTheFolderInTheScriptsSbatchLines) {
  const fs::path dir = scratch("sweep_emit_odd");
  const fs::path base = dir / "run #1 100% \"q\"";
  const fs::path file =
      write_sweep(dir, "corridor.yaml", "[1]", "slurm: {sbatch: [--comment=run#2, --qos=low]}\n");
  const Result r = groundhog("sweep " + file.string() + " --emit slurm --out '" + base.string() + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string logs = fs::absolute(base / "logs").lexically_normal().string();
  std::string pattern;  // as sbatch reads it within quotes
  for (char c : logs) pattern += c == '%' ? "%%" : c == '"' ? "\\\"" : std::string(1, c);
  const std::string array = slurp(base / "slurm" / "sweep.sbatch");
  EXPECT_THAT(array, HasSubstr("#SBATCH --output=\"" + pattern + "/slurm-%A_%a.out\"\n"));
  EXPECT_THAT(array, HasSubstr("#SBATCH --comment=\"run#2\"\n#SBATCH --qos=low\n"));
  EXPECT_THAT(array, HasSubstr("#SBATCH --job-name=groundhog-grid\n"));
  EXPECT_THAT(slurp(base / "slurm" / "aggregate.sbatch"),
              HasSubstr("#SBATCH --output=\"" + pattern + "/slurm-%j-aggregate.out\"\n"));
}

// A folder sbatch cannot be told of (a backslash turns a log name's patterns off; a line break ends the
// line) is refused before anything is written.
TEST(Sweep, RefusesToEmitIntoAFolderSbatchCannotName) {
  const fs::path dir = scratch("sweep_emit_backslash");
  const fs::path out = dir / "a\\b";
  const Result r =
      groundhog("sweep " + write_sweep(dir).string() + " --emit slurm --out '" + out.string() + "'");
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("a folder whose path holds a backslash or a line break cannot be named"));
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
