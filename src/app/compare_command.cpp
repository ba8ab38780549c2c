#include "compare_command.h"

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <fcntl.h>
#include <map>
#include <set>
#include <signal.h>
#include <spawn.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include <groundhog/core/input_error.h>
#include <groundhog/io/atomic_file.h>
#include <groundhog/io/text_format.h>
#include <groundhog/scenario/scenario.h>

#include "compare_file.h"
#include "compare_runs.h"
#include "compare_table.h"
#include "run_files.h"

extern char** environ;

namespace groundhog::app {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

std::atomic<bool> g_stop{false};

extern "C" void on_stop_signal(int) { g_stop.store(true); }

// The runs' command lines, as `groundhog run` takes them.
std::vector<std::string> run_arguments(const ComparedRun& run, const fs::path& out) {
  std::vector<std::string> args = {"groundhog",
                                   "run",
                                   run.scenario_file.string(),
                                   "--quiet",
                                   "--seed",
                                   std::to_string(run.seed),
                                   "--out",
                                   (out / run.folder).string()};
  for (const std::string& set : run.set) {
    args.push_back("--set");
    args.push_back(set);
  }
  return args;
}

// What makes a run the one it is: a finished run with the same key is not run again, wherever it is listed.
std::string run_key(const ComparedRun& run) {
  std::string overrides;
  for (const std::string& set : run.set) {
    if (!overrides.empty()) overrides += ' ';
    overrides += set;
  }
  return io::csv_field(run.scenario) + ',' + io::csv_field(run.model) + ',' + std::to_string(run.seed) + ',' +
         io::csv_field(run.folder.string()) + ',' + io::csv_field(run.scenario_file.string()) + ',' +
         io::csv_field(overrides);
}

std::string manifest_row(const ComparedRun& run) {
  return std::to_string(run.index) + ',' + run_key(run) + '\n';
}

constexpr std::string_view kManifestHeader = "index,scenario,model,seed,folder,scenario_file,overrides\n";

// The runs a previous manifest listed, by their keys: a run whose key changed is run again.
std::set<std::string> old_keys(const fs::path& manifest) {
  std::set<std::string> keys;
  if (!fs::exists(manifest)) return keys;
  const auto records = io::parse_csv(io::read_file(manifest));
  for (std::size_t r = 1; r < records.size(); ++r) {
    if (records[r].size() != 7) continue;
    std::string key;
    for (std::size_t f = 1; f < 7; ++f) {
      if (f > 1) key += ',';
      key += io::csv_field(records[r][f]);
    }
    keys.insert(std::move(key));
  }
  return keys;
}

std::vector<ComparedRun> plan_runs(const CompareSpec& spec) {
  std::vector<ComparedRun> runs;
  const fs::path base = fs::absolute(spec.file).parent_path();
  std::set<std::string> names;
  for (const CompareScenario& scenario : spec.scenarios) {
    const fs::path file = (base / scenario.file).lexically_normal();
    for (const CompareModel& model : spec.models) {
      std::vector<std::string> set = spec.set;
      set.insert(set.end(), scenario.set.begin(), scenario.set.end());
      set.push_back("learning.model=" + model.model);
      set.insert(set.end(), model.set.begin(), model.set.end());
      // Checked here, once per scenario and model, so that bad input stops everything before anything runs.
      std::vector<scenario::Override> overrides;
      for (const std::string& text : set) overrides.push_back(scenario::parse_override(text));
      const std::string name = scenario::load_scenario(file, overrides).name;
      // A scenario's runs are in a folder of its name.
      if (&model == &spec.models.front() && !names.insert(name).second) {
        throw InputError(scenario.where + ": a second scenario named '" + name +
                         "': give it a name of its own (set: [name=...])");
      }
      for (std::uint64_t seed : scenario.seeds.empty() ? spec.seeds : scenario.seeds) {
        ComparedRun run;
        run.index = runs.size();
        run.scenario_file = file;
        run.scenario = name;
        run.model = model.label;
        run.seed = seed;
        run.set = set;
        run.folder = fs::path("runs") / name / model.label / ("seed-" + std::to_string(seed));
        runs.push_back(std::move(run));
      }
    }
  }
  return runs;
}

// Holds the comparison's folder for one process at a time.
class FolderLock {
 public:
  explicit FolderLock(const fs::path& out) {
    const fs::path file = out / ".compare.lock";
    fd_ = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) throw InputError(out.string() + ": cannot write in this folder");
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      ::close(fd_);
      throw InputError(out.string() + ": another comparison is running into this folder");
    }
  }
  ~FolderLock() { ::close(fd_); }
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  int fd_ = -1;
};

// Starts `groundhog run` in a process group of its own (a Ctrl-C reaches only the comparison, which passes
// one SIGTERM on), its output into `log`.
pid_t spawn_run(const std::vector<std::string>& args, const fs::path& log) {
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  posix_spawn_file_actions_addopen(&files, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&files, STDOUT_FILENO, STDERR_FILENO);
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETPGROUP | POSIX_SPAWN_SETSIGDEF);
  posix_spawnattr_setpgroup(&attributes, 0);
  sigset_t defaults;
  sigemptyset(&defaults);
  for (int s : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&defaults, s);
  posix_spawnattr_setsigdefault(&attributes, &defaults);
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = -1;
  const int error = posix_spawn(&pid, "/proc/self/exe", &files, &attributes, argv.data(), environ);
  posix_spawn_file_actions_destroy(&files);
  posix_spawnattr_destroy(&attributes);
  if (error != 0) throw std::runtime_error("cannot start a run: " + std::string(std::strerror(error)));
  return pid;
}

class SignalGuard {
 public:
  SignalGuard() {
    g_stop.store(false);
    struct sigaction action {};
    action.sa_handler = on_stop_signal;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_RESTART;
    for (std::size_t i = 0; i < std::size(kSignals); ++i) ::sigaction(kSignals[i], &action, &old_[i]);
  }
  ~SignalGuard() {
    for (std::size_t i = 0; i < std::size(kSignals); ++i) ::sigaction(kSignals[i], &old_[i], nullptr);
  }
  SignalGuard(const SignalGuard&) = delete;
  SignalGuard& operator=(const SignalGuard&) = delete;

 private:
  static constexpr int kSignals[] = {SIGINT, SIGTERM, SIGHUP};
  struct sigaction old_[std::size(kSignals)]{};
};

std::string describe(const ComparedRun& run) {
  return run.scenario + " " + run.model + " seed " + std::to_string(run.seed);
}

fs::path log_of(const fs::path& out, const ComparedRun& run) {
  return out / "logs" / (run.scenario + "__" + run.model + "__seed-" + std::to_string(run.seed) + ".log");
}

}  // namespace

std::optional<nlohmann::json> finished_summary(const fs::path& folder) {
  const fs::path summary = folder / run_files::kSummary;
  if (!fs::exists(summary) || !fs::exists(folder / run_files::kEvaluation)) return std::nullopt;
  try {
    nlohmann::json j = nlohmann::json::parse(io::read_file(summary));
    if (j.at("interrupted").get<bool>() ||
        j.at("days").get<std::int64_t>() != j.at("days_requested").get<std::int64_t>())
      return std::nullopt;
    return j;
  } catch (const std::exception&) {
    return std::nullopt;  // not a summary a run finished
  }
}

int run_comparison(const CompareOptions& options) {
  const CompareSpec spec = load_compare(options.file);
  const std::vector<ComparedRun> runs = plan_runs(spec);
  if (options.dry_run) {
    std::string rows(kManifestHeader);
    for (const ComparedRun& run : runs) rows += manifest_row(run);
    std::fputs(rows.c_str(), stdout);
    return 0;
  }
  const fs::path out = options.out.empty() ? fs::path("out") / spec.name : fs::path(options.out);
  if (fs::exists(out) && !fs::is_directory(out)) throw InputError("--out " + out.string() + ": is a file");
  const int jobs =
      options.jobs > 0 ? options.jobs : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));

  // Nothing is written before this point.
  fs::create_directories(out / "logs");
  const FolderLock lock(out);
  const SignalGuard signals;
  const std::set<std::string> before = old_keys(out / "manifest.csv");
  std::string manifest(kManifestHeader);
  std::vector<const ComparedRun*> to_run;
  std::size_t resumed = 0;
  for (const ComparedRun& run : runs) {
    manifest += manifest_row(run);
    if (before.count(run_key(run)) && run_finished(out / run.folder))
      ++resumed;
    else
      to_run.push_back(&run);
  }
  io::write_file_atomically(out / "manifest.csv", manifest);
  if (!options.quiet) {
    std::fprintf(
        stderr,
        "compare: %zu runs (%zu scenario%s x %zu model%s x %zu seed%s), %zu finished before, %d at once\n",
        runs.size(), spec.scenarios.size(), spec.scenarios.size() == 1 ? "" : "s", spec.models.size(),
        spec.models.size() == 1 ? "" : "s", spec.seeds.size(), spec.seeds.size() == 1 ? "" : "s", resumed,
        jobs);
  }

  const auto started = Clock::now();
  std::map<pid_t, std::pair<const ComparedRun*, Clock::time_point>> running;
  std::vector<const ComparedRun*> failed;
  std::size_t next = 0;
  std::size_t done = resumed;
  bool stop_sent = false;
  while (next < to_run.size() || !running.empty()) {
    while (!g_stop.load() && next < to_run.size() && static_cast<int>(running.size()) < jobs) {
      const ComparedRun& run = *to_run[next++];
      fs::create_directories((out / run.folder).parent_path());
      running[spawn_run(run_arguments(run, out), log_of(out, run))] = {&run, Clock::now()};
    }
    if (g_stop.load() && !stop_sent) {
      for (const auto& [pid, what] : running) ::kill(pid, SIGTERM);
      stop_sent = true;
    }
    if (running.empty()) break;
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, 0);
    if (pid < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error("waiting for the runs: " + std::string(std::strerror(errno)));
    }
    const auto found = running.find(pid);
    if (found == running.end()) continue;
    const ComparedRun& run = *found->second.first;
    const double seconds = std::chrono::duration<double>(Clock::now() - found->second.second).count();
    running.erase(found);
    const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0 && run_finished(out / run.folder);
    if (ok)
      ++done;
    else if (!g_stop.load())
      failed.push_back(&run);
    if (!options.quiet) {
      std::fprintf(stderr, "compare: [%zu/%zu] %s: %s in %.1f s (%zu running, %.0f s so far)\n", done,
                   runs.size(), describe(run).c_str(), ok ? "done" : (g_stop.load() ? "stopped" : "FAILED"),
                   seconds, running.size(), std::chrono::duration<double>(Clock::now() - started).count());
    }
  }

  if (g_stop.load()) {
    std::fprintf(
        stderr, "compare: interrupted: %zu of %zu runs finished; run the same command again to do the rest\n",
        done, runs.size());
    return 1;
  }
  const ComparisonReport report = write_comparison(out, spec, runs);
  for (const std::string& warning : report.warnings)
    std::fprintf(stderr, "compare: warning: %s\n", warning.c_str());
  for (const ComparedRun* run : failed) {
    std::fprintf(stderr, "compare: %s failed: see %s\n", describe(*run).c_str(),
                 log_of(out, *run).string().c_str());
  }
  if (!options.quiet)
    std::printf("%s: %zu of %zu runs finished; table in %s\n", spec.name.c_str(), done, runs.size(),
                (out / "table.md").string().c_str());
  return failed.empty() ? 0 : 1;
}

}  // namespace groundhog::app
