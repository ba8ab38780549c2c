#pragma once

#include <cstddef>
#include <filesystem>
#include <memory>
#include <string>
#include <sys/resource.h>
#include <sys/types.h>
#include <vector>

#include "compare_file.h"
#include "compare_runs.h"

namespace groundhog::app {

/// Every run of a comparison or sweep, in the manifest's order: scenarios, then models (each over its grid
/// points), then seeds. Loads each scenario with each variant's overrides, so that bad input stops
/// everything before anything runs (InputError).
std::vector<ComparedRun> plan_runs(const CompareSpec& spec);

/// manifest.csv: a row per run (docs/sweeps.md).
std::string manifest_csv(const std::vector<ComparedRun>& runs);
/// The runs a manifest lists; an InputError naming the file and line when it is not one.
std::vector<ComparedRun> read_manifest(const std::filesystem::path& file);

/// Writes manifest.csv; a row that a previous manifest in `out` did not list as it is now loses its old
/// summary first, so that nothing of an old plan looks finished in the new one.
void write_manifest(const std::filesystem::path& out, const std::vector<ComparedRun>& runs);

/// sweep.json, what `groundhog aggregate` needs beside the manifest: the name, the models in order, the
/// baseline.
void write_plan(const std::filesystem::path& out, const CompareSpec& spec,
                const std::vector<ComparedRun>& runs);
/// Reads what write_plan wrote into `out`; an InputError when `out` holds no sweep or comparison.
CompareSpec read_plan(const std::filesystem::path& out, std::vector<ComparedRun>& runs);

/// `groundhog run`'s command line for one run, into out/<its folder>.
std::vector<std::string> run_arguments(const ComparedRun& run, const std::filesystem::path& out);
/// Starts this program with `args` in a process group of its own (a Ctrl-C reaches only the batch, which
/// passes one SIGTERM on), its output into `log`.
pid_t spawn_run(const std::vector<std::string>& args, const std::filesystem::path& log);
/// The run's folder holds a finished run of this scenario and seed.
bool run_done(const std::filesystem::path& out, const ComparedRun& run);
/// Removes what would make an unfinished run look finished, before it runs again.
void forget_run(const std::filesystem::path& out, const ComparedRun& run);
std::string describe(const ComparedRun& run);
std::filesystem::path log_of(const std::filesystem::path& out, const ComparedRun& run);

/// Holds one run's lock for one process at a time, so that a task and a local batch (or two submissions)
/// never run the same row at once. `inherit`: the lock stays held across exec, by the run itself.
class RunLock {
 public:
  RunLock(const std::filesystem::path& out, const ComparedRun& run, bool inherit = false);
  ~RunLock();
  RunLock(RunLock&& other) noexcept;
  RunLock& operator=(RunLock&&) = delete;
  RunLock(const RunLock&) = delete;
  RunLock& operator=(const RunLock&) = delete;
  bool held() const { return fd_ >= 0; }

 private:
  int fd_ = -1;
};

/// Holds a comparison's or a local sweep's folder for one process at a time.
class FolderLock {
 public:
  explicit FolderLock(const std::filesystem::path& out);
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  int fd_ = -1;
};

/// While it lives, SIGINT, SIGTERM and SIGHUP ask the batch to stop rather than end the process.
class StopSignals {
 public:
  StopSignals();
  ~StopSignals();
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;
  bool stop_requested() const;

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

/// Waits for the child `pid`, passing it one SIGTERM if a stop is asked meanwhile; its wait status.
int wait_child(pid_t pid, const StopSignals& signals, rusage* usage);

struct BatchResult {
  std::size_t done = 0;     ///< finished, including those finished before
  std::size_t resumed = 0;  ///< finished before
  std::vector<const ComparedRun*> failed;
  bool interrupted = false;  ///< a signal stopped the batch
};

/// Runs every unfinished run of `runs` as `groundhog run` in a process of its own, `jobs` at once, writing
/// manifest.csv first. A run listed by the folder's previous manifest with the same key and finished is
/// not run again. SIGINT, SIGTERM or SIGHUP passes one SIGTERM to each run and stops the batch.
BatchResult run_batch(const std::filesystem::path& out, const std::vector<ComparedRun>& runs, int jobs,
                      bool quiet, const char* tool);

}  // namespace groundhog::app
