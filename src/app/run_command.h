#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace groundhog::app {

struct RunOptions {
  std::string scenario;
  std::string out;  ///< default out/<scenario name>
  std::optional<int> days;
  std::optional<std::uint64_t> seed;
  std::string memory_in;
  std::string memory_out;
  std::vector<std::string> set;  ///< KEY=VALUE overrides
  std::string baseline;          ///< a baseline run's days.csv, drawn with this run's in days.png
  bool quiet = false;
};

/// `groundhog run`: checks everything first (bad input writes nothing), runs the scenario's weekdays and
/// writes the outputs. Returns the exit code; throws InputError for bad input.
int run_scenario(const RunOptions& options);

}  // namespace groundhog::app
