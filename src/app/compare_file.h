#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace groundhog::app {

/// A learning model as a comparison runs it: its label (a folder name), the model and its overrides.
struct CompareModel {
  std::string label;
  std::string model;             ///< a learning.model name
  std::vector<std::string> set;  ///< KEY=VALUE, applied after the comparison's own
};

/// A scenario as a comparison runs it.
struct CompareScenario {
  std::filesystem::path file;        ///< as given, relative to the comparison file's folder
  std::vector<std::string> set;      ///< KEY=VALUE, applied after the comparison's own, before the model's
  std::vector<std::uint64_t> seeds;  ///< its own seeds; empty: the comparison's
  std::string where;                 ///< where the file gives it, for messages: "file:line:column: key"
};

/// A comparison file (docs/evaluation.md): every scenario with every model and every seed.
struct CompareSpec {
  std::filesystem::path file;
  std::string name;  ///< the default output folder is out/<name>
  std::vector<CompareScenario> scenarios;
  std::vector<CompareModel> models;
  std::vector<std::uint64_t> seeds;
  std::vector<std::string> set;  ///< KEY=VALUE for every run
  std::string baseline;          ///< the label the paired tests compare with: the first model by default
};

/// Reads and checks a comparison file; bad input is an InputError naming the file, line and key.
CompareSpec load_compare(const std::filesystem::path& file);

}  // namespace groundhog::app
