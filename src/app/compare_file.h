#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace groundhog::app {

/// Where the file gives an override, for the messages of the runs it makes.
struct OverrideSite {
  std::string where;  ///< "file:line:column: key"
  std::string key;    ///< "set[2]"
  int line = 0;
};

/// An override as the file gives it, and where.
struct GivenOverride {
  std::string text;  ///< KEY=VALUE
  OverrideSite site;
};

/// A learning model as a comparison runs it: its label (a folder name), the model and its overrides.
struct CompareModel {
  std::string label;
  std::string model;               ///< a learning.model name
  std::vector<GivenOverride> set;  ///< applied after the comparison's own
  std::string where;               ///< where the file gives the model ("file:line:column: key")
};

/// A scenario as a comparison runs it.
struct CompareScenario {
  std::filesystem::path file;        ///< as given, relative to the comparison file's folder
  std::vector<GivenOverride> set;    ///< applied after the comparison's own, before the model's
  std::vector<std::uint64_t> seeds;  ///< its own seeds; empty: the comparison's
  std::string where;                 ///< where the file gives it, for messages: "file:line:column: key"
};

/// One axis of a sweep's grid: a scenario key and the values it takes.
struct GridAxis {
  std::string key;                  ///< a dotted scenario key, as --set takes it
  std::vector<std::string> values;  ///< as --set takes them
  std::vector<OverrideSite> given;  ///< where the file gives each value
};

/// How `groundhog sweep --emit slurm` sizes and writes its job array (docs/sweeps.md).
struct SlurmSpec {
  std::optional<int> limit;         ///< array tasks running at once (`%limit`); none: Slurm's own
  std::optional<int> time_minutes;  ///< a task's time limit; none: measured
  std::optional<int> memory_mib;    ///< a task's memory; none: measured
  std::vector<std::string> sbatch;  ///< options added as `#SBATCH` lines (partition, account)
};

/// A comparison or sweep file (docs/evaluation.md, docs/sweeps.md): every scenario with every model,
/// every point of the grid and every seed.
struct CompareSpec {
  std::filesystem::path file;
  std::string name;  ///< the default output folder is out/<name>
  std::vector<CompareScenario> scenarios;
  /// The models as given, each expanded over the grid: a model's variants follow one another, the last
  /// axis varying fastest.
  std::vector<CompareModel> models;
  std::vector<GridAxis> grid;
  std::vector<std::uint64_t> seeds;
  std::vector<GivenOverride> set;  ///< for every run
  std::string baseline;            ///< the label the paired tests compare with: the first model by default
  SlurmSpec slurm;
  /// Where the grid names each axis's key, for a run's message that the key is unknown.
  std::map<std::string, std::string> key_given_at;
};

/// Reads and checks a comparison file; bad input is an InputError naming the file, line and key.
CompareSpec load_compare(const std::filesystem::path& file);

}  // namespace groundhog::app
