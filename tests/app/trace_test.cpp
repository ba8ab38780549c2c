// `groundhog trace`: one cell's V after every update of a run, as updates.csv has it.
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
using ::testing::HasSubstr;

namespace fs = std::filesystem;

const fs::path kScenarios = fs::path(GROUNDHOG_SOURCE_DIR) / "scenarios";

// Two weekdays of the office and the cell its updates touch most.
struct Traced {
  fs::path run;
  std::string cell;
  std::vector<groundhog::testing::CsvRow> updates;  // of that cell, in order
};

Traced office(const std::string& name) {
  Traced t;
  const fs::path dir = scratch(name);
  t.run = dir / "run";
  const Result r = groundhog("run " + (kScenarios / "office_week.yaml").string() +
                             " --days 2 --quiet --set pictures.vmaps=none --out " + t.run.string());
  EXPECT_EQ(r.code, 0) << r.err;
  std::map<std::string, int> count;
  const auto updates = read_csv(t.run / "updates.csv");
  for (const auto& u : updates) ++count[u.at("cell_x") + "," + u.at("cell_y")];
  for (const auto& [cell, n] : count)
    if (t.cell.empty() || n > count[t.cell]) t.cell = cell;
  for (const auto& u : updates)
    if (u.at("cell_x") + "," + u.at("cell_y") == t.cell) t.updates.push_back(u);
  return t;
}

std::string file_of(const std::string& cell, const std::string& suffix) {
  std::string name = "trace_cell_" + cell + suffix;
  name[name.find(',')] = '_';
  return name;
}

TEST(Trace, ItsRowsAreTheCellsUpdatesInOrder) {
  const Traced t = office("trace_all");
  ASSERT_GE(t.updates.size(), 2u);
  const Result r = groundhog("trace " + t.run.string() + " --cell " + t.cell);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto rows = read_csv(t.run / file_of(t.cell, ".csv"));
  ASSERT_EQ(rows.size(), t.updates.size());
  for (std::size_t k = 0; k < rows.size(); ++k) {
    EXPECT_EQ(rows[k].at("update"), std::to_string(k + 1));
    EXPECT_EQ(rows[k].at("clock"), t.updates[k].at("clock"));
    EXPECT_EQ(rows[k].at("kind"), t.updates[k].at("kind"));
    EXPECT_EQ(rows[k].at("v_after"), t.updates[k].at("v_after"));
  }
  EXPECT_GT(fs::file_size(t.run / file_of(t.cell, ".png")), 1000u);
  EXPECT_THAT(r.out, HasSubstr(std::to_string(t.updates.size()) + " updates of cell " + t.cell));
}

TEST(Trace, AnHourKeepsThatLayerAlone) {
  const Traced t = office("trace_hour");
  const std::string hour = t.updates.front().at("hour");
  const fs::path out = t.run.parent_path() / "traces";
  const Result r = groundhog("trace " + t.run.string() + " --cell " + t.cell + " --hour " + hour + " --out " +
                             out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  std::size_t expected = 0;
  for (const auto& u : t.updates) expected += u.at("hour") == hour;
  const auto rows =
      read_csv(out / file_of(t.cell, "_h" + std::string(hour.size() == 1 ? "0" : "") + hour + ".csv"));
  EXPECT_EQ(rows.size(), expected);
  for (const auto& row : rows) EXPECT_EQ(row.at("hour"), hour);
}

TEST(Trace, RefusesACellWithoutBothIndicesAndAFolderThatIsNoRun) {
  const fs::path dir = scratch("trace_bad");
  Result r = groundhog("trace " + dir.string() + " --cell 3,4");
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("not a run's folder"));
  r = groundhog("trace " + dir.string() + " --cell 3");
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("give X,Y"));
}

// A V in updates.csv that is no finite number is refused at its line, naming the column.
TEST(Trace, RefusesAnUpdateWhoseVIsNoNumber) {
  const fs::path run = scratch("trace_bad_v") / "run";
  fs::create_directories(run);
  for (const std::string v : {"abc", "", "1e999"}) {
    std::ofstream(run / "updates.csv") << "day,weekday,clock,hour,kind,event,cell_x,cell_y,v_before,v_after\n"
                                       << "1,Mon,10:00:00,10,increase,hit_front,3,4,0,1\n"
                                       << "1,Mon,10:00:05,10,increase,hit_front,3,4," << v << ",2\n";
    const Result r = groundhog("trace " + run.string() + " --cell 3,4");
    EXPECT_EQ(r.code, 2) << v;
    EXPECT_THAT(r.err, HasSubstr("updates.csv:3: v_before: not a finite number: '" + v + "'"));
    EXPECT_FALSE(fs::exists(run / "trace_cell_3_4.csv")) << v;
  }
}

// A cell index too large for a whole number is told as out of range, not as no number.
TEST(Trace, RefusesACellIndexOutOfRange) {
  const Result r = groundhog("trace " + scratch("trace_huge").string() + " --cell 99999999999,1");
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("--cell: out of range: '99999999999'"));
}

// A cell off the run's grid is refused, not traced as a cell with no updates.
TEST(Trace, RefusesACellOffTheGrid) {
  const fs::path run = scratch("trace_off_grid") / "run";
  ASSERT_EQ(
      groundhog("run " + (kScenarios / "corridor.yaml").string() + " --quiet --out " + run.string()).code, 0);
  const Result r = groundhog("trace " + run.string() + " --cell 10,0");
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("--cell 10,0: off the run's grid of 10 x 10 cells (0,0 to 9,9)"));
  EXPECT_FALSE(fs::exists(run / "trace_cell_10_0.csv"));
}

// A trace written into its run's folder, as by default, does not stop a new run into that folder; the new
// run's folder holds no trace of the old one.
TEST(Trace, ARunReplacesTheTracesOfTheRunBefore) {
  const fs::path run = scratch("trace_then_run") / "run";
  const std::string again =
      "run " + (kScenarios / "corridor.yaml").string() + " --quiet --out " + run.string();
  ASSERT_EQ(groundhog(again).code, 0);
  ASSERT_EQ(groundhog("trace " + run.string() + " --cell 4,5").code, 0);
  ASSERT_EQ(groundhog("trace " + run.string() + " --cell 4,5 --hour 10").code, 0);
  ASSERT_TRUE(fs::exists(run / "trace_cell_4_5_h10.png"));
  const Result r = groundhog(again);
  EXPECT_EQ(r.code, 0) << r.err;
  for (const char* name :
       {"trace_cell_4_5.csv", "trace_cell_4_5.png", "trace_cell_4_5_h10.csv", "trace_cell_4_5_h10.png"})
    EXPECT_FALSE(fs::exists(run / name)) << name;
}

// Only trace's own names pass for it: a file named like one but not one keeps the folder from being replaced.
TEST(Trace, ANameLikeATracesIsNoTrace) {
  const fs::path run = scratch("trace_like") / "run";
  const std::string again =
      "run " + (kScenarios / "corridor.yaml").string() + " --quiet --out " + run.string();
  ASSERT_EQ(groundhog(again).code, 0);
  for (const char* name :
       {"trace_cell_4.png", "trace_cell_4_5_h1.png", "trace_cell_4_5.txt", "trace_cell_a_5.csv"}) {
    std::ofstream(run / name) << "mine";
    const Result r = groundhog(again);
    EXPECT_EQ(r.code, 2) << name;
    EXPECT_THAT(r.err, HasSubstr("holds " + std::string(name) + ", which no run writes")) << name;
    fs::remove(run / name);
  }
}

}  // namespace
