#pragma once

#include <optional>
#include <string>
#include <vector>

namespace groundhog::app {

struct ExportOptions {
  std::string memory;
  std::string scenario;
  std::string format = "nav2";
  std::string out;
  std::vector<int> hours;              ///< empty: every hour of the day
  std::optional<std::string> weekday;  ///< with a memory keyed by weekday: that weekday alone
  int day = 1;                         ///< the calendar day (1-based) whose maps a time-dependent model gives
  double ceiling = 100.0;              ///< V at and above this is lethal (100) in the mask
};

/// `groundhog export --format nav2`: for each hour (and weekday, when the memory tells weekdays apart) a
/// nav2 costmap filter mask at the scenario's map's resolution and origin (the memory's grid without a
/// map), V scaled to what nav2's map_server reads in `mode: scale`, its map_server YAML, and masks.yaml
/// saying which mask holds which hour (docs/interop.md). Everything is read and checked before the first
/// file is written. Returns the exit code; throws InputError for bad input.
int export_memory(const ExportOptions& options);

}  // namespace groundhog::app
