// docs/comparison.md against the comparison it reports: docs/comparison/ holds the suite's compare.csv and
// table.csv as `groundhog compare` wrote them; the docs' numbers must be theirs.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "support/output_files.h"

namespace {

namespace fs = std::filesystem;
using groundhog::testing::CsvRow;
using groundhog::testing::read_csv;
using groundhog::testing::slurp;

const fs::path kDocs = fs::path(GROUNDHOG_SOURCE_DIR) / "docs";
// The comparisons the docs report: the suite, and the scenario written last.
const char* const kComparisons[] = {"suite", "unseen"};

using Key = std::tuple<std::string, std::string, std::string>;  // scenario, model, metric

std::map<Key, CsvRow> table() {
  std::map<Key, CsvRow> rows;
  for (const char* comparison : kComparisons) {
    for (const CsvRow& row : read_csv(kDocs / "comparison" / comparison / "table.csv"))
      rows[{row.at("scenario"), row.at("model"), row.at("metric")}] = row;
  }
  return rows;
}

// As table.md writes a value: four significant digits of the mean, the half-width to the same decimals.
std::string shown(const CsvRow& row) {
  if (row.at("mean").empty()) return "–";
  const double mean = std::stod(row.at("mean"));
  const int decimals =
      mean == 0.0 ? 0 : std::clamp(3 - static_cast<int>(std::floor(std::log10(std::abs(mean)))), 0, 6);
  const auto fixed = [&](double v) {
    std::ostringstream s;
    s.setf(std::ios::fixed);
    s.precision(decimals);
    s << v;
    return s.str();
  };
  std::string text = fixed(mean);
  if (!row.at("half_width").empty()) text += " ± " + fixed(std::stod(row.at("half_width")));
  return text;
}

std::string p_shown(const CsvRow& row) {
  if (row.at("wilcoxon_p").empty()) return "";
  const double p = std::stod(row.at("wilcoxon_p"));
  if (p < 0.001) return "<0.001";
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(3);
  s << p;
  return s.str();
}

std::vector<std::string> cells_of(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream in(line);
  std::string cell;
  std::getline(in, cell, '|');
  while (std::getline(in, cell, '|')) {
    const std::size_t a = cell.find_first_not_of(' ');
    const std::size_t b = cell.find_last_not_of(' ');
    cells.push_back(a == std::string::npos ? "" : cell.substr(a, b - a + 1));
  }
  return cells;
}

// The headline table of docs/comparison.md: every scenario x model, bumps + dangers a day, errand time and
// Brier score, each as the committed table.csv has it.
TEST(Comparison, DocsHeadlineIsTheCommittedTable) {
  const std::map<Key, CsvRow> rows = table();
  const std::string docs = slurp(kDocs / "comparison.md");
  const std::size_t start = docs.find("## Headline");
  ASSERT_NE(start, std::string::npos);
  std::istringstream lines(docs.substr(start));
  int checked = 0;
  std::string line;
  std::getline(lines, line);
  while (std::getline(lines, line) && !line.starts_with("## ")) {
    const std::vector<std::string> cells = cells_of(line);
    if (cells.size() < 8 || cells[0] == "scenario" || cells[0].starts_with("---")) continue;
    SCOPED_TRACE(line);
    const char* const metrics[] = {"bumps_dangers_per_day", "mean_errand_s", "brier"};
    for (int m = 0; m < 3; ++m) {
      const auto found = rows.find({cells[0], cells[1], metrics[m]});
      ASSERT_NE(found, rows.end()) << metrics[m];
      EXPECT_EQ(cells[2 + 2 * m], shown(found->second)) << metrics[m];
      EXPECT_EQ(cells[3 + 2 * m], p_shown(found->second)) << metrics[m];
    }
    ++checked;
  }
  int expected = 0;
  for (const auto& [key, row] : rows) expected += std::get<2>(key) == "brier" ? 1 : 0;
  EXPECT_EQ(checked, expected);  // every scenario and model
}

// table.csv's means are those of compare.csv's runs.
TEST(Comparison, TableIsTheMeanOfTheRuns) {
  const std::map<Key, CsvRow> rows = table();
  for (const char* comparison : kComparisons) {
    std::map<std::pair<std::string, std::string>, std::vector<double>> values;
    for (const CsvRow& run : read_csv(kDocs / "comparison" / comparison / "compare.csv")) {
      ASSERT_EQ(run.at("finished"), "true") << run.at("folder");
      values[{run.at("scenario"), run.at("model")}].push_back(std::stod(run.at("bumps_dangers_per_day")));
    }
    ASSERT_FALSE(values.empty());
    for (const auto& [cell, v] : values) {
      double sum = 0.0;
      for (double x : v) sum += x;
      const CsvRow& row = rows.at({cell.first, cell.second, "bumps_dangers_per_day"});
      EXPECT_EQ(row.at("n"), std::to_string(v.size()));
      EXPECT_NEAR(std::stod(row.at("mean")), sum / static_cast<double>(v.size()),
                  1e-9 * (1.0 + std::abs(sum)))
          << cell.first << " " << cell.second;
    }
  }
}

// The bar of docs/comparison.md: fewer bumps + dangers a day than the thesis's rule on every scenario, at
// most 5 % longer errands, Wilcoxon p < 0.01, and at least half the way from the thesis's rule to the
// oracle. The docs name the models that clear it.
TEST(Comparison, TheModelsThatClearTheBarAreThoseTheDocsName) {
  const std::map<Key, CsvRow> rows = table();
  std::set<std::string> scenarios, models;
  for (const auto& [key, row] : rows) {
    scenarios.insert(std::get<0>(key));
    models.insert(std::get<1>(key));
  }
  const auto mean = [&](const std::string& s, const std::string& m, const std::string& metric) {
    return std::stod(rows.at({s, m, metric}).at("mean"));
  };
  std::vector<std::string> clear;
  for (const std::string& model : models) {
    if (model == "rescorla_wagner" || model == "oracle" || model == "none") continue;
    bool all = true;
    for (const std::string& s : scenarios) {
      const double thesis = mean(s, "rescorla_wagner", "bumps_dangers_per_day");
      const double oracle = mean(s, "oracle", "bumps_dangers_per_day");
      const double own = mean(s, model, "bumps_dangers_per_day");
      const std::string p = rows.at({s, model, "bumps_dangers_per_day"}).at("wilcoxon_p");
      all = all && own < thesis && !p.empty() && std::stod(p) < 0.01 &&
            mean(s, model, "mean_errand_s") <= 1.05 * mean(s, "rescorla_wagner", "mean_errand_s") &&
            thesis - own >= 0.5 * (thesis - oracle);
    }
    if (all) clear.push_back(model);
  }
  std::string named;
  for (const std::string& m : clear) named += (named.empty() ? "" : ", ") + m;
  if (named.empty()) named = "none";
  EXPECT_THAT(slurp(kDocs / "comparison.md"),
              ::testing::HasSubstr("Models that clear the bar: " + named + "."));
}

}  // namespace
