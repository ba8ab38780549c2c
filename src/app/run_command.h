#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace groundhog::conditioning {
class LearningModel;
}
namespace groundhog::mission {
class RunObserver;
struct RunConfig;
}  // namespace groundhog::mission
namespace groundhog::scenario {
struct Scenario;
}

namespace groundhog::app {

struct RunOptions {
  std::string scenario;
  std::string out;  ///< default out/<scenario name>
  std::optional<int> days;
  std::optional<std::uint64_t> seed;
  std::string memory_in;
  /// A memory to continue instead of memory_in's file (from Python), checked against the scenario as a file
  /// is and told as "memory"; not owned.
  const conditioning::LearningModel* memory_in_model = nullptr;
  /// What summary.json calls the memory the run continues: memory_in's absolute path when empty.
  std::string memory_in_name;
  std::string memory_out;
  std::vector<std::string> set;  ///< KEY=VALUE overrides
  std::string baseline;          ///< a baseline run's days.csv, drawn with this run's in days.png
  bool quiet = false;
  /// The scenario already read (from Python): `scenario`, `set`, `days` and `seed` are then not read.
  std::shared_ptr<const scenario::Scenario> loaded;
  /// Also told everything the run does (a front end that keeps the records, Python's); not owned.
  mission::RunObserver* observer = nullptr;
  /// Called with what was learned once the outputs are written.
  std::function<void(const conditioning::LearningModel&)> on_finish;
};

/// A memory's text as the learning model `run` continues: checked against the run's model, grid and keying
/// as --memory-in's file is (io::parse_model, the oracle given the calendar's truth), `source` naming it.
std::unique_ptr<conditioning::LearningModel> model_of_memory(std::string_view text, const std::string& source,
                                                             const mission::RunConfig& run);

/// `groundhog run`: checks everything first (bad input writes nothing), runs the scenario's weekdays and
/// writes the outputs. Returns the exit code; throws InputError for bad input.
int run_scenario(const RunOptions& options);

}  // namespace groundhog::app
