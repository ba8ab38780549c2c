// report.html: what a run's page holds and refers to, read from the file (the browser test steps it).
#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "app/cli_support.h"
#include "support/output_files.h"
#include "support/report_data.h"

namespace {

using groundhog::testing::groundhog;
using groundhog::testing::read_csv;
using groundhog::testing::report_data;
using groundhog::testing::Result;
using groundhog::testing::scratch;
using groundhog::testing::slurp;
using ::testing::HasSubstr;

namespace fs = std::filesystem;
const fs::path kOffice = fs::path(GROUNDHOG_SOURCE_DIR) / "scenarios" / "office_week.yaml";

fs::path run_office(const fs::path& out, const std::string& extra = "") {
  const Result r =
      groundhog("run " + kOffice.string() + " --days 1 --quiet " + extra + " --out " + out.string());
  EXPECT_EQ(r.code, 0) << r.err;
  return out;
}

// Every src="..." and href="..." of a page.
std::vector<std::string> references(const std::string& html) {
  std::vector<std::string> found;
  for (const std::string attribute : {" src=\"", " href=\""}) {
    for (std::size_t at = html.find(attribute); at != std::string::npos; at = html.find(attribute, at + 1)) {
      const std::size_t start = at + attribute.size();
      found.push_back(html.substr(start, html.find('"', start) - start));
    }
  }
  return found;
}

// The run's last line says where its page is.
TEST(Report, TheRunSaysWhereItIs) {
  const fs::path out = scratch("report_said") / "run";
  const Result r = groundhog("run " + kOffice.string() + " --days 1 --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_THAT(r.out, ::testing::EndsWith("open " + (out / "report.html").string() +
                                         " in a web browser to look at the run\n"));
  EXPECT_TRUE(fs::exists(out / "report.html"));
}

// The header says which file the run read and with which overrides, as resolved_scenario.yaml does.
TEST(Report, NamesTheScenarioAndItsOverrides) {
  const fs::path run = run_office(scratch("report_overrides") / "run", "--seed 3");
  EXPECT_THAT(slurp(run / "report.html"),
              HasSubstr("<p>office_week.yaml as this run read it, with --set run.days=1 --set seed=3 (<a "
                        "href=\"resolved_scenario.yaml\">"));
}

// A run that continues a memory says which, in summary.json and on its page; others say nothing of it.
TEST(Report, NamesTheMemoryItContinues) {
  const fs::path dir = scratch("report_memory");
  const fs::path memory = dir / "monday.txt";
  const fs::path first = run_office(dir / "first", "--memory-out " + memory.string());
  const fs::path next = run_office(dir / "next", "--memory-in " + memory.string());
  const auto summary = nlohmann::json::parse(slurp(next / "summary.json"));
  EXPECT_EQ(summary.at("memory_in").get<std::string>(), fs::absolute(memory).string());
  EXPECT_THAT(slurp(next / "report.html"),
              HasSubstr("<p>It continues the memory " + memory.string() + ".</p>"));
  EXPECT_FALSE(nlohmann::json::parse(slurp(first / "summary.json")).contains("memory_in"));
}

TEST(Report, RefersOnlyToFilesOfItsFolder) {
  const fs::path run = run_office(scratch("report_refs") / "run");
  const std::string html = slurp(run / "report.html");
  const nlohmann::json data = report_data(html);
  ASSERT_FALSE(data.is_null());
  std::vector<std::string> refs = references(html);
  for (const auto& m : data.at("maps")) refs.push_back(m.at("src"));
  EXPECT_GT(refs.size(), 5u);
  for (const std::string& ref : refs) {
    EXPECT_FALSE(ref.find(':') != std::string::npos || ref.starts_with("/") || ref.starts_with(".."))
        << ref << " is not a path within the run's folder";
    EXPECT_TRUE(fs::exists(run / ref)) << ref;
  }
}

TEST(Report, HoldsEveryVMapEventAndUpdateOfTheRun) {
  const fs::path run = run_office(scratch("report_all") / "run");
  const nlohmann::json data = report_data(slurp(run / "report.html"));
  std::vector<std::string> drawn;
  for (const auto& entry : fs::directory_iterator(run / "vmaps"))
    drawn.push_back("vmaps/" + entry.path().filename().string());
  std::vector<std::string> shown;
  for (const auto& m : data.at("maps")) shown.push_back(m.at("src"));
  std::sort(drawn.begin(), drawn.end());
  std::sort(shown.begin(), shown.end());
  EXPECT_EQ(shown, drawn);
  EXPECT_EQ(data.at("events").size(), read_csv(run / "events.csv").size());
  const auto updates = read_csv(run / "updates.csv");
  std::size_t embedded = 0;
  for (const auto& [cell, rows] : data.at("updates").items()) {
    embedded += rows.size();
    const auto first = std::find_if(updates.begin(), updates.end(), [&](const auto& u) {
      return u.at("cell_x") + "," + u.at("cell_y") == cell;
    });
    ASSERT_NE(first, updates.end()) << cell;
    EXPECT_DOUBLE_EQ(rows[0][5].get<double>(), std::stod(first->at("v_after"))) << cell;
  }
  EXPECT_EQ(embedded, updates.size());
  EXPECT_EQ(data.at("days").size(), 1u);
}

TEST(Report, TheSameRunWritesTheSamePage) {
  const fs::path dir = scratch("report_same");
  const fs::path a = run_office(dir / "a");
  const fs::path b = run_office(dir / "b");
  EXPECT_EQ(slurp(a / "report.html"), slurp(b / "report.html"));
}

TEST(Report, SaysSoWhenTheRunDrewNoVMaps) {
  const fs::path run = run_office(scratch("report_none") / "run", "--set pictures.vmaps=none");
  const std::string html = slurp(run / "report.html");
  EXPECT_TRUE(report_data(html).at("maps").empty());
  EXPECT_GT(report_data(html).at("updates").size(), 0u);
  EXPECT_THAT(
      html,
      HasSubstr("This run drew no V-maps: the scenario turns them off (<code>pictures.vmaps: none</code>)"));
}

}  // namespace
