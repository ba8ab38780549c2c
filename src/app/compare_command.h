#pragma once

#include <string>

namespace groundhog::app {

struct CompareOptions {
  std::string file;
  std::string out;  ///< default out/<the comparison's name>
  int jobs = 0;     ///< runs at once; 0: one per hardware thread
  bool quiet = false;
  bool dry_run = false;  ///< check everything and print the runs (manifest.csv's rows), run nothing
};

/// `groundhog compare`: runs every scenario x model x seed of a comparison file, each `groundhog run` in a
/// process of its own and a folder of its own, skipping runs already finished, then writes compare.csv,
/// table.csv, table.md and the plots (docs/evaluation.md). Returns the exit code; throws InputError for
/// bad input, before anything is written. It is `groundhog sweep --local` by another name.
int run_comparison(const CompareOptions& options);

}  // namespace groundhog::app
