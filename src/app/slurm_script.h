#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "compare_file.h"

namespace groundhog::app {

/// What one array task asks Slurm for.
struct TaskSize {
  int minutes = 0;     ///< --time
  int memory_mib = 0;  ///< --mem
};

/// The scripts `groundhog sweep --emit slurm` writes (docs/sweeps.md).
struct SlurmScripts {
  std::string array;      ///< sweep.sbatch: one task per manifest row
  std::string aggregate;  ///< aggregate.sbatch: `groundhog aggregate`, once the array succeeded
  std::string submit;     ///< submit.sh: the unfinished rows as an array, then the aggregation after it
};

/// `binary`, `sweep_file` and `out` absolute; `runs` the manifest's rows.
SlurmScripts slurm_scripts(const std::string& name, const std::filesystem::path& binary,
                           const std::filesystem::path& sweep_file, const std::filesystem::path& out,
                           std::size_t runs, const TaskSize& size, const SlurmSpec& slurm);

/// Indices as sbatch's --array takes them, ascending: "0-3,5,7-9"; empty for none.
std::string array_ranges(const std::vector<std::size_t>& indices);

/// Minutes as sbatch's --time takes them: "D-HH:MM:SS".
std::string slurm_time(int minutes);

/// `text` as one word of a POSIX shell, in single quotes.
std::string shell_quoted(const std::string& text);

}  // namespace groundhog::app
