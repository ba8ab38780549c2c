#include "compare_command.h"

#include "sweep_command.h"

namespace groundhog::app {

int run_comparison(const CompareOptions& options) {
  SweepOptions sweep;
  sweep.file = options.file;
  sweep.out = options.out;
  sweep.local = true;
  sweep.jobs = options.jobs;
  sweep.quiet = options.quiet;
  sweep.dry_run = options.dry_run;
  sweep.tool = "compare";
  return run_sweep(sweep);
}

}  // namespace groundhog::app
