#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace groundhog::app {

/// One run of a comparison: a scenario with a model and a seed, in its own folder.
struct ComparedRun {
  std::size_t index = 0;
  std::filesystem::path scenario_file;  ///< absolute
  std::string scenario;                 ///< the scenario's name
  std::string model;                    ///< the model's label
  std::uint64_t seed = 0;
  std::vector<std::string> set;  ///< KEY=VALUE, in order
  std::filesystem::path folder;  ///< relative to the comparison's folder
};

/// Whether `folder` holds a finished run: a summary that says it ran every day it was asked to and was not
/// interrupted, and the run's scores.
bool run_finished(const std::filesystem::path& folder);

}  // namespace groundhog::app
