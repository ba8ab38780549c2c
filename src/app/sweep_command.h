#pragma once

#include <optional>
#include <string>

namespace groundhog::app {

struct SweepOptions {
  std::string file;
  std::string out;                ///< default out/<the sweep's name>
  std::optional<long long> task;  ///< --task I: run manifest row I
  bool local = false;             ///< run every row on this machine
  int jobs = 0;                   ///< with local: runs at once; 0: one per hardware thread
  std::string emit;               ///< "slurm": write the job array's scripts
  bool missing = false;           ///< print the unfinished rows as sbatch --array takes them
  bool dry_run = false;           ///< print manifest.csv, write nothing
  bool quiet = false;
  const char* tool = "sweep";  ///< the command, in messages
};

/// `groundhog sweep` (docs/sweeps.md): expands a sweep file into manifest.csv and runs one row (--task,
/// or SLURM_ARRAY_TASK_ID), every row (--local), or writes a Slurm job array to run them (--emit slurm).
/// Returns the exit code; throws InputError for bad input, before anything is written.
int run_sweep(const SweepOptions& options);

struct AggregateOptions {
  std::string folder;
  bool quiet = false;
};

/// `groundhog aggregate DIR`: the table and plots of `compare` from a sweep's or comparison's folder of
/// runs, whoever ran them; says which rows are missing. Returns 0 when none is.
int run_aggregate(const AggregateOptions& options);

}  // namespace groundhog::app
