// `groundhog trace`: one cell's V after every update of a run, as updates.csv has it.
#include <filesystem>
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
  const Result r =
      groundhog("run " + (fs::path(GROUNDHOG_SOURCE_DIR) / "scenarios" / "office_week.yaml").string() +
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

}  // namespace
