#pragma once

#include <optional>
#include <string>

namespace groundhog::app {

struct TraceOptions {
  std::string run;          ///< a run's output folder (holding updates.csv)
  std::string cell;         ///< "X,Y", cell indices as updates.csv has them
  std::optional<int> hour;  ///< that hour's layer alone
  std::string out;          ///< default: the run's folder
};

/// `groundhog trace`: one cell's V after every update (from the run's updates.csv), as a CSV file and a
/// plot with a line per hour layer, increases and decreases marked, the days' boundaries drawn. Returns the
/// exit code; throws InputError for bad input.
int trace_cell(const TraceOptions& options);

}  // namespace groundhog::app
