#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "compare_file.h"
#include "compare_runs.h"

namespace groundhog::app {

/// One metric of a run: empty when the run has no value for it (no person seen, an AUC without harm).
struct MetricValue {
  std::string name;
  std::optional<double> value;
};

/// What a finished run's folder says, as the comparison reads it.
struct RunResult {
  bool finished = false;
  std::uint64_t fingerprint = 0;     ///< of updates, events, days and errands: equal runs, equal prints
  std::vector<MetricValue> metrics;  ///< the run's, then each calendar object's ("<name>: <metric>")
  std::vector<double> hurt_per_day;
  std::vector<double> bumps_dangers_per_day;
  std::vector<double> brier_per_day;  ///< NaN where undefined
  /// Days (1-based) on which a calendar object came or went: "spill came", "lunch went".
  std::vector<std::pair<double, std::string>> schedule_changes;
};

/// Reads a run's folder; a run not finished has `finished` false and nothing else.
RunResult read_run(const std::filesystem::path& folder);

struct ComparisonReport {
  std::vector<std::string> warnings;  ///< seeds that changed nothing
  std::size_t unfinished = 0;         ///< runs left out, not finished (table.md says so)
};

/// Writes compare.csv, table.csv, table.md and the plots of every scenario into `out`, from the runs'
/// folders (docs/evaluation.md).
ComparisonReport write_comparison(const std::filesystem::path& out, const CompareSpec& spec,
                                  const std::vector<ComparedRun>& runs);

}  // namespace groundhog::app
