#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace groundhog::app {

/// One run of a comparison or sweep: a scenario with a model and a seed, in its own folder.
struct ComparedRun {
  std::size_t index = 0;
  std::filesystem::path scenario_file;  ///< absolute
  std::string scenario;                 ///< the scenario's name
  std::string model;                    ///< the model's label
  std::uint64_t seed = 0;
  int days = 0;                  ///< the weekdays it simulates
  std::vector<std::string> set;  ///< KEY=VALUE, in order
  std::filesystem::path folder;  ///< relative to the comparison's folder
};

/// The summary of the finished run `folder` holds: one that says it ran every day it was asked to and was
/// not interrupted, beside the run's scores; none for anything else.
std::optional<nlohmann::json> finished_summary(const std::filesystem::path& folder);

}  // namespace groundhog::app
