#include "sweep_command.h"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <map>
#include <set>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include <groundhog/core/input_error.h>
#include <groundhog/io/atomic_file.h>

#include "compare_file.h"
#include "compare_table.h"
#include "run_batch.h"
#include "run_files.h"
#include "slurm_script.h"

namespace groundhog::app {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

fs::path out_folder(const SweepOptions& options, const CompareSpec& spec) {
  const fs::path out = options.out.empty() ? fs::path("out") / spec.name : fs::path(options.out);
  if (fs::exists(out) && !fs::is_directory(out)) throw InputError("--out " + out.string() + ": is a file");
  return out;
}

// A folder's manifest must be this sweep's: tasks of one array read the same rows.
void check_manifest(const fs::path& out, const std::vector<ComparedRun>& runs) {
  const fs::path manifest = out / "manifest.csv";
  if (fs::exists(manifest) && io::read_file(manifest) != manifest_csv(runs)) {
    throw InputError(
        manifest.string() +
        ": lists other runs than the sweep file gives now: write it again (`groundhog sweep FILE "
        "--out DIR`, with `--emit slurm` for the scripts too), or run into another --out");
  }
}

// The plan and the manifest, whose changed rows lose their old summaries.
void write_manifest(const fs::path& out, const CompareSpec& spec, const std::vector<ComparedRun>& runs) {
  write_plan(out, spec, runs);
  write_manifest(out, runs);
}

std::vector<std::size_t> unfinished(const fs::path& out, const std::vector<ComparedRun>& runs) {
  std::vector<std::size_t> rows;
  for (const ComparedRun& run : runs)
    if (!run_done(out, run)) rows.push_back(run.index);
  return rows;
}

// One row, in this process: the task becomes `groundhog run`, holding the row's lock, its output in the
// row's log as a local sweep has it.
int run_task(const fs::path& out, const CompareSpec& spec, const std::vector<ComparedRun>& runs,
             long long index, const std::string& given_by, bool quiet) {
  if (index < 0 || static_cast<std::size_t>(index) >= runs.size()) {
    throw InputError(given_by + ": the sweep has " + std::to_string(runs.size()) + " rows, 0 to " +
                     std::to_string(runs.size() - 1));
  }
  fs::create_directories(out / "logs");
  check_manifest(out, runs);
  if (!fs::exists(out / "manifest.csv")) write_manifest(out, spec, runs);
  const ComparedRun& run = runs[static_cast<std::size_t>(index)];
  RunLock lock(out, run, /*inherit=*/true);
  if (!lock.held()) {
    std::fprintf(stderr, "sweep: row %lld (%s) is being run by another process\n", index,
                 describe(run).c_str());
    return 1;
  }
  if (run_done(out, run)) {
    if (!quiet)
      std::fprintf(stderr, "sweep: row %lld (%s) finished before: nothing to do\n", index,
                   describe(run).c_str());
    return 0;
  }
  forget_run(out, run);
  fs::create_directories((out / run.folder).parent_path());
  const fs::path log = log_of(out, run);
  if (!quiet)
    std::fprintf(stderr, "sweep: row %lld of %zu: %s, log %s\n", index, runs.size(), describe(run).c_str(),
                 log.c_str());
  std::fflush(stderr);
  const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error(log.string() + ": " + std::strerror(errno));
  const std::vector<std::string> args = run_arguments(run, out);
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const int old_stderr = ::fcntl(STDERR_FILENO, F_DUPFD_CLOEXEC, 0);
  ::dup2(fd, STDOUT_FILENO);
  ::dup2(fd, STDERR_FILENO);
  ::execv("/proc/self/exe", argv.data());
  const int error = errno;
  if (old_stderr >= 0) ::dup2(old_stderr, STDERR_FILENO);
  std::fprintf(stderr, "sweep: cannot start the run: %s\n", std::strerror(error));
  return 1;
}

// What one run costs, measured.
struct Cost {
  double seconds = 0.0;
  double memory_mib = 0.0;
};

// A scratch folder of its own, removed with it.
class ScratchFolder {
 public:
  ScratchFolder() {
    std::string pattern = (fs::temp_directory_path() / "groundhog-probe.XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr)
      throw std::runtime_error("cannot make a scratch folder: " + std::string(std::strerror(errno)));
    path_ = pattern;
  }
  ~ScratchFolder() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  ScratchFolder(const ScratchFolder&) = delete;
  ScratchFolder& operator=(const ScratchFolder&) = delete;
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

// Runs the first row of each scenario for one simulated day, as the sweep runs it, in a scratch folder;
// unless finished runs of it in `out` say already what a whole run costs. Empty when a signal stopped it.
std::optional<std::map<std::string, Cost>> measure(const fs::path& out, const std::vector<ComparedRun>& runs,
                                                   bool quiet) {
  std::map<std::string, Cost> costs;
  std::set<std::string> measured;
  for (const ComparedRun& run : runs) {
    const auto summary = finished_summary(out / run.folder);
    if (!summary || !summary->contains("peak_memory_mib")) continue;
    Cost& c = costs[run.scenario];
    c.seconds = std::max(c.seconds, summary->at("wall_time_s").get<double>());
    c.memory_mib = std::max(c.memory_mib, summary->at("peak_memory_mib").get<double>());
    measured.insert(run.scenario);
  }
  std::map<std::string, int> days;  // the most of a scenario's rows
  for (const ComparedRun& run : runs)
    days[run.scenario] = std::max(days[run.scenario], std::max(1, run.days));
  const StopSignals signals;
  const ScratchFolder probes;
  for (const ComparedRun& run : runs) {
    if (measured.count(run.scenario)) continue;
    measured.insert(run.scenario);
    std::vector<std::string> args = run_arguments(run, probes.path());
    args.push_back("--days");
    args.push_back("1");
    fs::create_directories((probes.path() / run.folder).parent_path());
    const fs::path log = probes.path() / "probe.log";
    const auto started = Clock::now();
    rusage usage{};
    const int status = wait_child(spawn_run(args, log), signals, &usage);
    const double seconds = std::chrono::duration<double>(Clock::now() - started).count();
    if (signals.stop_requested()) return std::nullopt;
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
      throw std::runtime_error("a day of " + describe(run) + " failed:\n" + io::read_file(log));
    // A day's cost times the days, which counts the start-up once a day: a bound from above.
    Cost& c = costs[run.scenario];
    c.seconds = seconds * days[run.scenario];
    c.memory_mib = static_cast<double>(usage.ru_maxrss) / 1024.0;
    if (!quiet) {
      std::fprintf(stderr, "sweep: measured %s: one day %.2f s, %.0f MiB; a run of %d day%s about %.1f s\n",
                   run.scenario.c_str(), seconds, c.memory_mib, days[run.scenario],
                   days[run.scenario] == 1 ? "" : "s", c.seconds);
    }
  }
  return costs;
}

// A task's request: twice the measured time and a minute, half as much memory again and 64 MiB.
TaskSize size_tasks(const std::map<std::string, Cost>& costs, const SlurmSpec& slurm) {
  double seconds = 0.0;
  double memory = 0.0;
  for (const auto& [scenario, c] : costs) {
    seconds = std::max(seconds, c.seconds);
    memory = std::max(memory, c.memory_mib);
  }
  TaskSize size;
  size.minutes = slurm.time_minutes.value_or(static_cast<int>(std::ceil((2.0 * seconds + 60.0) / 60.0)));
  size.memory_mib = slurm.memory_mib.value_or(static_cast<int>(std::ceil((1.5 * memory + 64.0) / 64.0) * 64));
  return size;
}

int emit_slurm(const fs::path& out, const CompareSpec& spec, const std::vector<ComparedRun>& runs,
               bool quiet) {
  constexpr std::size_t kMaxArraySize = 1001;  // Slurm's default: indices 0 to 1000
  if (runs.size() > kMaxArraySize) {
    throw InputError(
        spec.file.string() + ": " + std::to_string(runs.size()) +
        " runs are more than a job array of Slurm's default MaxArraySize (1001) holds: split the "
        "sweep into several files");
  }
  // sbatch reads a backslash in a log's name as "no replacement symbols", and a line break ends the line.
  if (const std::string folder = fs::absolute(out).string();
      folder.find_first_of("\\\n\r") != std::string::npos) {
    throw InputError("--out " + out.string() +
                     ": a folder whose path holds a backslash or a line break cannot be named in an #SBATCH "
                     "line: choose another");
  }
  std::map<std::string, Cost> costs;
  if (!spec.slurm.time_minutes || !spec.slurm.memory_mib) {
    const auto measured = measure(out, runs, quiet);
    if (!measured) {
      std::fprintf(stderr, "sweep: interrupted while measuring: nothing written\n");
      return 1;
    }
    costs = *measured;
  }
  const TaskSize size = size_tasks(costs, spec.slurm);
  // Nothing is written before this point.
  fs::create_directories(out / "logs");
  fs::create_directories(out / "slurm");
  write_manifest(out, spec, runs);
  const fs::path binary = fs::read_symlink("/proc/self/exe");
  const fs::path abs_out = fs::absolute(out).lexically_normal();
  const SlurmScripts scripts = slurm_scripts(spec.name, binary, fs::absolute(spec.file).lexically_normal(),
                                             abs_out, runs.size(), size, spec.slurm);
  io::write_file_atomically(out / "slurm" / "sweep.sbatch", scripts.array);
  io::write_file_atomically(out / "slurm" / "aggregate.sbatch", scripts.aggregate);
  io::write_file_atomically(out / "slurm" / "submit.sh", scripts.submit);
  ::chmod((out / "slurm" / "submit.sh").c_str(), 0755);
  const std::vector<std::size_t> rows = unfinished(out, runs);
  if (!quiet) {
    std::printf("%s: %zu runs, %zu unfinished; tasks of %s and %d MiB each\nsubmit with: %s\n",
                spec.name.c_str(), runs.size(), rows.size(), slurm_time(size.minutes).c_str(),
                size.memory_mib, shell_quoted((abs_out / "slurm" / "submit.sh").string()).c_str());
  }
  return 0;
}

// After a local batch: the table and plots from whatever finished, the warnings, the failed runs' logs.
int finish_batch(const fs::path& out, const CompareSpec& spec, const std::vector<ComparedRun>& runs,
                 const BatchResult& batch, bool quiet, const char* tool) {
  if (batch.interrupted) {
    std::fprintf(stderr,
                 "%s: interrupted: %zu of %zu runs finished; run the same command again to do the rest\n",
                 tool, batch.done, runs.size());
    return 1;
  }
  const ComparisonReport report = write_comparison(out, spec, runs);
  for (const std::string& warning : report.warnings)
    std::fprintf(stderr, "%s: warning: %s\n", tool, warning.c_str());
  for (const ComparedRun* run : batch.failed) {
    std::fprintf(stderr, "%s: %s failed: see %s\n", tool, describe(*run).c_str(), log_of(out, *run).c_str());
  }
  if (!quiet)
    std::printf("%s: %zu of %zu runs finished; table in %s\n", spec.name.c_str(), batch.done, runs.size(),
                (out / "table.md").c_str());
  return batch.failed.empty() ? 0 : 1;
}

}  // namespace

int run_sweep(const SweepOptions& options) {
  const CompareSpec spec = load_compare(options.file);
  const std::vector<ComparedRun> runs = plan_runs(spec);
  if (options.dry_run) {
    std::fputs(manifest_csv(runs).c_str(), stdout);
    return 0;
  }
  const fs::path out = out_folder(options, spec);
  std::optional<long long> task = options.task;
  std::string task_given_by = task ? "--task " + std::to_string(*task) : "";
  // Inside an array task the plain command runs the task's row, as --task would.
  if (!task && !options.local && options.emit.empty() && !options.missing) {
    if (const char* id = std::getenv("SLURM_ARRAY_TASK_ID"); id && *id) {
      char* end = nullptr;
      errno = 0;
      const long long value = std::strtoll(id, &end, 10);
      if (errno != 0 || *end != '\0')
        throw InputError(std::string("SLURM_ARRAY_TASK_ID=") + id + ": not a row");
      task = value;
      task_given_by = std::string("SLURM_ARRAY_TASK_ID=") + id;
    }
  }
  if (options.missing) {
    if (fs::exists(out)) check_manifest(out, runs);
    std::printf("%s\n", array_ranges(unfinished(out, runs)).c_str());
    return 0;
  }
  if (task) return run_task(out, spec, runs, *task, task_given_by, options.quiet);
  if (options.emit == "slurm") return emit_slurm(out, spec, runs, options.quiet);
  if (options.local) {
    const int jobs =
        options.jobs > 0 ? options.jobs : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
    fs::create_directories(out / "logs");
    const FolderLock lock(out);
    write_plan(out, spec, runs);
    if (!options.quiet) {
      // spec.models holds every point of the grid: with a grid they are variants of the models given.
      const auto count = [](std::size_t n, const char* what) {
        return std::to_string(n) + " " + what + (n == 1 ? "" : "s");
      };
      std::fprintf(stderr, "%s: %s x %s x %s\n", options.tool,
                   count(spec.scenarios.size(), "scenario").c_str(),
                   count(spec.models.size(), spec.grid.empty() ? "model" : "variant").c_str(),
                   count(spec.seeds.size(), "seed").c_str());
    }
    const BatchResult batch = run_batch(out, runs, jobs, options.quiet, options.tool);
    return finish_batch(out, spec, runs, batch, options.quiet, options.tool);
  }
  // Only the manifest, to look at or to run by rows.
  fs::create_directories(out);
  write_manifest(out, spec, runs);
  if (!options.quiet) {
    std::printf(
        "%s: %zu runs in %s; run them with --local, one with --task I, or on Slurm with --emit slurm\n",
        spec.name.c_str(), runs.size(), (out / "manifest.csv").c_str());
  }
  return 0;
}

int run_aggregate(const AggregateOptions& options) {
  const fs::path out = options.folder;
  std::vector<ComparedRun> runs;
  const CompareSpec spec = read_plan(out, runs);
  const FolderLock lock(out);
  const std::vector<std::size_t> missing = unfinished(out, runs);
  const ComparisonReport report = write_comparison(out, spec, runs);
  for (const std::string& warning : report.warnings)
    std::fprintf(stderr, "aggregate: warning: %s\n", warning.c_str());
  if (!missing.empty()) {
    std::fprintf(stderr, "aggregate: %zu of %zu runs are missing, rows %s:\n", missing.size(), runs.size(),
                 array_ranges(missing).c_str());
    constexpr std::size_t kListed = 20;
    for (std::size_t k = 0; k < missing.size() && k < kListed; ++k)
      std::fprintf(stderr, "  %zu: %s\n", missing[k], describe(runs[missing[k]]).c_str());
    if (missing.size() > kListed) std::fprintf(stderr, "  and %zu more\n", missing.size() - kListed);
  }
  if (!options.quiet) {
    std::printf("%s: %zu of %zu runs finished; table in %s\n", spec.name.c_str(),
                runs.size() - missing.size(), runs.size(), (out / "table.md").c_str());
  }
  return missing.empty() ? 0 : 1;
}

}  // namespace groundhog::app
