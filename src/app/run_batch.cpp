#include "run_batch.h"

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <map>
#include <set>
#include <signal.h>
#include <spawn.h>
#include <stdexcept>
#include <sys/file.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include <groundhog/conditioning/learning_model.h>
#include <groundhog/core/input_error.h>
#include <groundhog/io/atomic_file.h>
#include <groundhog/io/text_format.h>
#include <groundhog/scenario/scenario.h>

#include "run_files.h"

extern char** environ;

namespace groundhog::app {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

std::atomic<bool> g_stop{false};
constexpr useconds_t kPollMicroseconds = 10'000;

extern "C" void on_stop_signal(int) { g_stop.store(true); }

std::string joined(const std::vector<std::string>& set) {
  std::string text;
  for (const std::string& s : set) {
    if (!text.empty()) text += ' ';
    text += s;
  }
  return text;
}

// What makes a run the one it is: a finished run with the same key is not run again, wherever it is listed.
std::string run_key(const ComparedRun& run) {
  return io::csv_field(run.scenario) + ',' + io::csv_field(run.model) + ',' + std::to_string(run.seed) + ',' +
         io::csv_field(run.folder.string()) + ',' + io::csv_field(run.scenario_file.string()) + ',' +
         io::csv_field(joined(run.set));
}

constexpr std::string_view kManifestHeader = "index,scenario,model,seed,folder,scenario_file,overrides";
constexpr std::size_t kManifestFields = 7;
constexpr const char* kPlanFile = "sweep.json";

}  // namespace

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

class StopSignals::Impl {
 public:
  Impl() {
    g_stop.store(false);
    struct sigaction action {};
    action.sa_handler = on_stop_signal;
    sigemptyset(&action.sa_mask);
    action.sa_flags = 0;  // a signal ends a wait at once
    for (std::size_t i = 0; i < std::size(kSignals); ++i) ::sigaction(kSignals[i], &action, &old_[i]);
  }
  ~Impl() {
    for (std::size_t i = 0; i < std::size(kSignals); ++i) ::sigaction(kSignals[i], &old_[i], nullptr);
  }

 private:
  static constexpr int kSignals[] = {SIGINT, SIGTERM, SIGHUP};
  struct sigaction old_[std::size(kSignals)]{};
};

StopSignals::StopSignals() : impl_(std::make_unique<Impl>()) {}
StopSignals::~StopSignals() = default;
bool StopSignals::stop_requested() const { return g_stop.load(); }

namespace {

int open_lock(const fs::path& file, bool inherit) {
  const int fd = ::open(file.c_str(), O_RDWR | O_CREAT | (inherit ? 0 : O_CLOEXEC), 0644);
  if (fd < 0) throw InputError(file.parent_path().string() + ": cannot write in this folder");
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    ::close(fd);
    return -1;
  }
  return fd;
}

// Whether `key` is `path` or one of the mappings on its way ("planner" of "planner.v_weight").
bool on_the_way(const std::string& key, const std::string& path) {
  return path.compare(0, key.size(), key) == 0 && (path.size() == key.size() || path[key.size()] == '.');
}

// A scenario with a variant's overrides, `set`; a bad override is told where the sweep file gives it (an
// unknown key of the grid at the axis's key), and any other problem names the variant being read.
scenario::Scenario load_variant(const CompareSpec& spec, const fs::path& file,
                                const std::vector<GivenOverride>& set, const CompareModel& model) {
  std::vector<scenario::Override> overrides;
  for (const GivenOverride& o : set) overrides.push_back(scenario::parse_override(o.text));
  try {
    return scenario::load_scenario(file, overrides);
  } catch (const InputError& e) {
    const std::string of = " (reading " + file.filename().string() + ")";
    const InputError::Given* given = e.given();
    for (std::size_t k = 0; given != nullptr && k < set.size(); ++k) {
      if (given->by != overrides[k].label()) continue;
      const auto key = spec.key_given_at.find(overrides[k].path);
      if (key != spec.key_given_at.end() && given->unknown_key && on_the_way(given->path, overrides[k].path))
        throw InputError(key->second + ": " + e.what() + of);
      throw InputError(set[k].site.where + ": " + e.what() + of);
    }
    throw InputError(std::string(e.what()) + " (reading it for the variant '" + model.label + "', " +
                     model.where + ")");
  }
}

}  // namespace

std::vector<ComparedRun> plan_runs(const CompareSpec& spec) {
  std::vector<ComparedRun> runs;
  const fs::path base = fs::absolute(spec.file).parent_path();
  std::set<std::string> names;
  for (const CompareScenario& scenario : spec.scenarios) {
    const fs::path file = (base / scenario.file).lexically_normal();
    if (!fs::is_regular_file(file)) throw InputError(scenario.where + ": no scenario file " + file.string());
    std::map<std::string, const CompareModel*> variant_of;  // each variant's scenario as resolved: none twice
    for (const CompareModel& model : spec.models) {
      std::vector<GivenOverride> set = spec.set;
      set.insert(set.end(), scenario.set.begin(), scenario.set.end());
      set.push_back({"learning.model=" + model.model, {model.where, "", 0}});
      set.insert(set.end(), model.set.begin(), model.set.end());
      // Checked here, once per scenario and model, so that bad input stops everything before anything runs.
      const scenario::Scenario loaded = load_variant(spec, file, set, model);
      // What the file's own sections give, an override of a mapping above them could change.
      if (loaded.run.learning.model != conditioning::parse_model_name(model.model)) {
        throw InputError(model.where + ": its overrides make the learning model '" +
                         std::string(conditioning::model_name(loaded.run.learning.model)) + "', not '" +
                         model.model + "': the models are given by `models`");
      }
      // Past its first line (the file and overrides), the scenario the runs read.
      const std::string resolved = loaded.resolved.substr(loaded.resolved.find('\n') + 1);
      if (const auto [same, inserted] = variant_of.emplace(resolved, &model); !inserted) {
        // Told at the first override of the second variant's that the first lacks: a grid's value, or a
        // model's `set` item; else at the second model.
        std::string where = model.where;
        const std::vector<GivenOverride>& first = same->second->set;
        for (const GivenOverride& o : model.set) {
          if (std::any_of(first.begin(), first.end(),
                          [&](const GivenOverride& f) { return f.text == o.text; }))
            continue;
          where = o.site.where;
          break;
        }
        throw InputError(where + ": the variants '" + same->second->label + "' and '" + model.label +
                         "' make the same scenario of " + scenario.file.string() +
                         ", so the same runs: a key of theirs changes nothing here");
      }
      // A scenario's runs are in a folder of its name.
      if (&model == &spec.models.front() && !names.insert(loaded.name).second) {
        throw InputError(scenario.where + ": a second scenario named '" + loaded.name +
                         "': give it a name of its own (set: [name=...])");
      }
      std::vector<std::string> texts;  // each run's --set arguments
      for (const GivenOverride& o : set) texts.push_back(o.text);
      for (std::uint64_t seed : scenario.seeds.empty() ? spec.seeds : scenario.seeds) {
        ComparedRun run;
        run.index = runs.size();
        run.scenario_file = file;
        run.scenario = loaded.name;
        run.model = model.label;
        run.seed = seed;
        run.days = loaded.run.days;
        run.set = texts;
        run.folder = fs::path("runs") / loaded.name / model.label / ("seed-" + std::to_string(seed));
        runs.push_back(std::move(run));
      }
    }
  }
  return runs;
}

std::string manifest_csv(const std::vector<ComparedRun>& runs) {
  std::string csv(kManifestHeader);
  csv += '\n';
  for (const ComparedRun& run : runs) csv += std::to_string(run.index) + ',' + run_key(run) + '\n';
  return csv;
}

std::vector<ComparedRun> read_manifest(const fs::path& file) {
  const auto records = io::parse_csv(io::read_file(file));
  std::string header;
  for (const std::string& field : records.empty() ? std::vector<std::string>{} : records[0])
    header += (header.empty() ? "" : ",") + field;
  if (header != kManifestHeader)
    throw InputError(file.string() + ":1: not a manifest (its header is not " + std::string(kManifestHeader) +
                     ")");
  std::vector<ComparedRun> runs;
  for (std::size_t r = 1; r < records.size(); ++r) {
    const auto& f = records[r];
    const std::string where = file.string() + ":" + std::to_string(r + 1) + ": ";
    if (f.size() != kManifestFields)
      throw InputError(where + "has " + std::to_string(f.size()) + " fields, not " +
                       std::to_string(kManifestFields));
    ComparedRun run;
    try {
      run.index = std::stoull(f[0]);
      run.seed = std::stoull(f[3]);
    } catch (const std::exception&) {
      throw InputError(where + "index and seed must be whole numbers");
    }
    if (run.index != runs.size()) throw InputError(where + "index " + f[0] + " out of order");
    run.scenario = f[1];
    run.model = f[2];
    run.folder = f[4];
    run.scenario_file = f[5];
    if (run.folder.is_absolute() || run.folder.lexically_normal().string().rfind("..", 0) == 0)
      throw InputError(where + "folder " + f[4] + " is not within the sweep's folder");
    for (std::size_t at = 0; at < f[6].size();) {
      std::size_t end = f[6].find(' ', at);
      if (end == std::string::npos) end = f[6].size();
      if (end > at) run.set.push_back(f[6].substr(at, end - at));
      at = end + 1;
    }
    runs.push_back(std::move(run));
  }
  return runs;
}

void write_manifest(const fs::path& out, const std::vector<ComparedRun>& runs) {
  const fs::path manifest = out / "manifest.csv";
  if (fs::exists(manifest)) {
    std::set<std::string> before;
    try {
      for (const ComparedRun& run : read_manifest(manifest)) before.insert(run_key(run));
    } catch (const InputError&) {
      // Not a manifest this version reads: every row is new.
    }
    for (const ComparedRun& run : runs)
      if (!before.count(run_key(run))) forget_run(out, run);
  }
  io::write_file_atomically(manifest, manifest_csv(runs));
}

void write_plan(const fs::path& out, const CompareSpec& spec, const std::vector<ComparedRun>& runs) {
  nlohmann::ordered_json j;
  j["name"] = spec.name;
  j["file"] = fs::absolute(spec.file).lexically_normal().string();
  j["baseline"] = spec.baseline;
  j["models"] = nlohmann::json::array();
  for (const CompareModel& m : spec.models) j["models"].push_back(m.label);
  j["runs"] = runs.size();
  io::write_file_atomically(out / kPlanFile,
                            j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
}

CompareSpec read_plan(const fs::path& out, std::vector<ComparedRun>& runs) {
  const fs::path plan = out / kPlanFile;
  if (!fs::exists(plan) || !fs::exists(out / "manifest.csv"))
    throw InputError(out.string() + ": holds no sweep or comparison (no " + kPlanFile + " and manifest.csv)");
  const auto bad = [&](const std::string& why) {
    throw InputError(plan.string() + ": not a sweep's plan: " + why +
                     " (the sweep writes it again: groundhog sweep FILE --out " + out.string() + ")");
  };
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(io::read_file(plan));
  } catch (const nlohmann::json::parse_error& e) {
    bad("not JSON (at byte " + std::to_string(e.byte) + ")");
  }
  if (!j.is_object()) bad("not a JSON object");
  const auto text = [&](const char* key) {
    const auto it = j.find(key);
    if (it == j.end() || !it->is_string()) bad(std::string("no text `") + key + "`");
    return it->get<std::string>();
  };
  CompareSpec spec;
  spec.name = text("name");
  spec.file = text("file");
  spec.baseline = text("baseline");
  const auto models = j.find("models");
  if (models == j.end() || !models->is_array() || models->empty()) bad("no list of texts `models`");
  for (const auto& label : *models) {
    if (!label.is_string()) bad("no list of texts `models`");
    spec.models.push_back({label.get<std::string>(), "", {}, ""});
  }
  if (std::none_of(spec.models.begin(), spec.models.end(),
                   [&](const CompareModel& m) { return m.label == spec.baseline; }))
    bad("its baseline '" + spec.baseline + "' is none of its models");
  const auto count = j.find("runs");
  if (count == j.end() || !count->is_number_unsigned()) bad("no count `runs`");
  runs = read_manifest(out / "manifest.csv");
  if (count->get<std::size_t>() != runs.size()) {
    throw InputError(plan.string() + ": counts " + std::to_string(count->get<std::size_t>()) + " runs, but " +
                     (out / "manifest.csv").string() + " lists " + std::to_string(runs.size()) +
                     " (the sweep writes both again: groundhog sweep FILE --out " + out.string() + ")");
  }
  for (const ComparedRun& run : runs) {
    bool known = false;
    for (const CompareModel& m : spec.models) known = known || m.label == run.model;
    if (!known)
      throw InputError((out / "manifest.csv").string() + ": row " + std::to_string(run.index) +
                       " has model '" + run.model + "', which " + kPlanFile + " does not list");
  }
  return spec;
}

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

bool run_done(const fs::path& out, const ComparedRun& run) {
  const auto summary = finished_summary(out / run.folder);
  if (!summary) return false;
  const auto seed = summary->find("seed");
  const auto name = summary->find("scenario");
  return seed != summary->end() && name != summary->end() && seed->is_number_unsigned() &&
         seed->get<std::uint64_t>() == run.seed && name->is_string() &&
         name->get<std::string>() == run.scenario;
}

void forget_run(const fs::path& out, const ComparedRun& run) {
  std::error_code ignored;
  fs::remove(out / run.folder / run_files::kSummary, ignored);
}

std::string describe(const ComparedRun& run) {
  return run.scenario + " " + run.model + " seed " + std::to_string(run.seed);
}

fs::path log_of(const fs::path& out, const ComparedRun& run) {
  return out / "logs" / (run.scenario + "__" + run.model + "__seed-" + std::to_string(run.seed) + ".log");
}

RunLock::RunLock(const fs::path& out, const ComparedRun& run, bool inherit) {
  fs::create_directories(out / ".locks");
  fd_ = open_lock(out / ".locks" / ("run-" + std::to_string(run.index)), inherit);
}

RunLock::~RunLock() {
  if (fd_ >= 0) ::close(fd_);
}

RunLock::RunLock(RunLock&& other) noexcept : fd_(other.fd_) { other.fd_ = -1; }

FolderLock::FolderLock(const fs::path& out) {
  fd_ = open_lock(out / ".compare.lock", false);
  if (fd_ < 0) throw InputError(out.string() + ": another comparison or sweep is running into this folder");
}

FolderLock::~FolderLock() { ::close(fd_); }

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

int wait_child(pid_t pid, const StopSignals& signals, rusage* usage) {
  bool stop_sent = false;
  while (true) {
    int status = 0;
    const pid_t done = ::wait4(pid, &status, WNOHANG, usage);
    if (done == pid) return status;
    if (done < 0 && errno != EINTR)
      throw std::runtime_error("waiting for a run: " + std::string(std::strerror(errno)));
    if (signals.stop_requested() && !stop_sent) {
      ::kill(pid, SIGTERM);
      stop_sent = true;
    }
    ::usleep(kPollMicroseconds);
  }
}

BatchResult run_batch(const fs::path& out, const std::vector<ComparedRun>& runs, int jobs, bool quiet,
                      const char* tool) {
  BatchResult result;
  const StopSignals signals;
  write_manifest(out, runs);
  std::vector<const ComparedRun*> to_run;
  for (const ComparedRun& run : runs) {
    if (run_done(out, run))
      ++result.resumed;
    else
      to_run.push_back(&run);
  }
  if (!quiet) {
    std::fprintf(stderr, "%s: %zu runs, %zu finished before, %d at once\n", tool, runs.size(), result.resumed,
                 jobs);
  }

  struct Running {
    const ComparedRun* run;
    Clock::time_point started;
    RunLock lock;
  };
  const auto started = Clock::now();
  std::map<pid_t, Running> running;
  std::size_t next = 0;
  result.done = result.resumed;
  bool stop_sent = false;
  while (next < to_run.size() || !running.empty()) {
    while (!g_stop.load() && next < to_run.size() && static_cast<int>(running.size()) < jobs) {
      const ComparedRun& run = *to_run[next++];
      RunLock lock(out, run);
      if (!lock.held()) {
        std::fprintf(stderr, "%s: %s is being run by another process; left to it\n", tool,
                     describe(run).c_str());
        result.failed.push_back(&run);
        continue;
      }
      forget_run(out, run);
      fs::create_directories((out / run.folder).parent_path());
      const pid_t pid = spawn_run(run_arguments(run, out), log_of(out, run));
      running.emplace(pid, Running{&run, Clock::now(), std::move(lock)});
    }
    if (g_stop.load() && !stop_sent) {
      for (const auto& [pid, what] : running) ::kill(pid, SIGTERM);
      stop_sent = true;
    }
    if (running.empty()) break;
    // Polled, so that a signal is passed on at once, whatever the runs are doing.
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, WNOHANG);
    if (pid < 0 && errno != EINTR)
      throw std::runtime_error("waiting for the runs: " + std::string(std::strerror(errno)));
    if (pid <= 0) {
      ::usleep(kPollMicroseconds);
      continue;
    }
    const auto found = running.find(pid);
    if (found == running.end()) continue;
    const ComparedRun& run = *found->second.run;
    const double seconds = std::chrono::duration<double>(Clock::now() - found->second.started).count();
    running.erase(found);
    // A run the signal reached while it saved finished whole: its summary says so.
    const bool ok = run_done(out, run);
    if (ok)
      ++result.done;
    else if (!g_stop.load())
      result.failed.push_back(&run);
    if (!quiet) {
      std::fprintf(stderr, "%s: [%zu/%zu] %s: %s in %.1f s (%zu running, %.0f s so far)\n", tool, result.done,
                   runs.size(), describe(run).c_str(), ok ? "done" : (g_stop.load() ? "stopped" : "FAILED"),
                   seconds, running.size(), std::chrono::duration<double>(Clock::now() - started).count());
    }
  }
  result.interrupted = g_stop.load();
  return result;
}

}  // namespace groundhog::app
