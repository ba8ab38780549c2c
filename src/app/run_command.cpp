#include "run_command.h"

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <signal.h>
#include <stdexcept>
#include <unistd.h>

#include <groundhog/core/input_error.h>
#include <groundhog/io/days_file.h>
#include <groundhog/io/model_file.h>
#include <groundhog/mission/calendar_truth.h>
#include <groundhog/mission/weekday_runner.h>
#include <groundhog/scenario/scenario.h>

#include "evaluation_files.h"
#include "map_report.h"
#include "run_files.h"
#include "run_folder.h"
#include "run_outputs.h"
#include "run_pictures.h"
#include "run_report.h"

namespace groundhog::app {
namespace {

static_assert(io::kMaxDayNumber == 2 * std::int64_t{mission::kMaxDays}, "a baseline's days reach no further");

std::atomic<bool> g_stop{false};
std::atomic<int> g_signals{0};

extern "C" void on_signal(int) {
  g_stop.store(true);
  g_signals.fetch_add(1);
}

// The signals that end a process by default, bar SIGKILL, SIGSTOP and those of a crash: each asks the run to
// stop and save what it has, so that no temporary file is left. (SIGPROF is left to profilers.)
constexpr int kStopSignals[] = {SIGINT,  SIGTERM, SIGHUP,    SIGQUIT, SIGUSR1,
                                SIGUSR2, SIGALRM, SIGVTALRM, SIGXCPU};
// A closed pipe or a file-size limit then fails the write that met it, which cleans up, instead of killing.
constexpr int kIgnoredSignals[] = {SIGPIPE, SIGXFSZ};

// Catches the signals from the first file written to the last byte, and puts the old handlers back.
class SignalGuard {
 public:
  SignalGuard() {
    g_stop.store(false);
    g_signals.store(0);
    struct sigaction action {};
    action.sa_handler = on_signal;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_RESTART;
    struct sigaction ignore {};
    ignore.sa_handler = SIG_IGN;
    sigemptyset(&ignore.sa_mask);
    std::size_t i = 0;
    for (int signal : kStopSignals) ::sigaction(signal, &action, &old_[i++]);
    for (int signal : kIgnoredSignals) ::sigaction(signal, &ignore, &old_[i++]);
  }
  ~SignalGuard() {
    std::size_t i = 0;
    for (int signal : kStopSignals) ::sigaction(signal, &old_[i++], nullptr);
    for (int signal : kIgnoredSignals) ::sigaction(signal, &old_[i++], nullptr);
  }
  SignalGuard(const SignalGuard&) = delete;
  SignalGuard& operator=(const SignalGuard&) = delete;

 private:
  struct sigaction old_[std::size(kStopSignals) + std::size(kIgnoredSignals)]{};
};

// A second signal while saving means stop now: nothing of this run is published (the staging folder goes as
// the stack unwinds).
void abandon_if_asked_again(const std::filesystem::path& folder) {
  if (g_signals.load() >= 2) {
    throw std::runtime_error("interrupted again while saving: nothing of this run was published; " +
                             folder.string() + " keeps what it held");
  }
}

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// A progress line on a terminal: weekday and time, errands, bumps, speed against real time, time left.
class Progress : public mission::RunObserver {
 public:
  Progress(const scenario::Scenario& s, bool show)
      : show_(show), start_(Clock::now()), calendar_(s.run.calendar()), scenario_(s) {}

  void on_progress(double t, const mission::DayStats& today) override {
    if (!show_) return;
    const double wall = seconds_since(start_);
    if (wall < 1.0 || wall - last_print_ < 0.25) return;
    last_print_ = wall;
    const WeekTime now = calendar_.at(t);
    const double simulated = t - scenario_.run.start();
    const double total =
        WorkCalendar::start_of_day(scenario_.run.first_day + scenario_.run.days) - scenario_.run.start();
    const double speed = simulated / wall;
    const double left = speed > 0.0 ? (total - simulated) / speed : 0.0;
    std::fprintf(stderr, "\r%s day %lld/%d %s | errands %d/%d | bumps %d | %.0fx real time | %.0f s left   ",
                 std::string(weekday_name(now.weekday)).c_str(), static_cast<long long>(now.day + 1),
                 scenario_.run.days, clock_text(now.second_of_day).c_str(), today.errands_ok, today.errands,
                 today.bumps, speed, left);
    printed_ = true;
  }

  void finish() const {
    if (printed_) std::fprintf(stderr, "\n");
  }

 private:
  bool show_;
  Clock::time_point start_;
  WorkCalendar calendar_;
  const scenario::Scenario& scenario_;
  double last_print_ = 0.0;
  bool printed_ = false;
};

}  // namespace

std::unique_ptr<conditioning::LearningModel> model_of_memory(std::string_view text, const std::string& source,
                                                             const mission::RunConfig& run) {
  return io::parse_model(text, source, run.learning, run.conditioning, run.grid, mission::model_truth(run));
}

int run_scenario(const RunOptions& options) {
  const auto started = Clock::now();
  std::vector<scenario::Override> overrides;
  for (const std::string& text : options.set) overrides.push_back(scenario::parse_override(text));
  if (options.days) overrides.push_back({"run.days", std::to_string(*options.days)});
  if (options.seed) overrides.push_back({"seed", std::to_string(*options.seed)});
  const scenario::Scenario s =
      options.loaded ? *options.loaded : scenario::load_scenario(options.scenario, overrides);
  if (!options.quiet && s.run.sim.world.map) {
    std::fprintf(stderr, "groundhog: %s, read in %.2f s\n", describe_map(s.run.sim.world).c_str(),
                 seconds_since(started));
  }

  std::unique_ptr<conditioning::LearningModel> learned;
  if (!options.memory_in.empty())
    learned = io::load_model(options.memory_in, s.run.learning, s.run.conditioning, s.run.grid,
                             mission::model_truth(s.run));
  if (options.memory_in_model != nullptr)
    learned = model_of_memory(io::format_model(*options.memory_in_model), "memory", s.run);

  std::vector<io::DayRecord> baseline;
  if (!options.baseline.empty()) baseline = io::load_days(options.baseline);
  if (!options.memory_out.empty()) check_writable_file("--memory-out", options.memory_out);
  const std::filesystem::path folder =
      options.out.empty() ? std::filesystem::path("out") / s.name : std::filesystem::path(options.out);
  RunFolder::check(folder);

  // Nothing is written before this point.
  const SignalGuard signals;
  RunFolder run_folder(folder);
  if (!options.memory_out.empty()) remove_stale_temporaries(options.memory_out);
  RunOutputs outputs(run_folder.staging(), s);
  if (!options.memory_in.empty() || options.memory_in_model != nullptr)
    outputs.continues(options.memory_in_name.empty() ? std::filesystem::absolute(options.memory_in).string()
                                                     : options.memory_in_name);
  Progress progress(s, !options.quiet && ::isatty(STDERR_FILENO) != 0);
  mission::WeekdayRunner runner(s.run, std::move(learned));
  RunPictures pictures(run_folder.staging(), s, runner);
  mission::RunEvaluation evaluation(s.run, mission::reachable_cells(s.run, s.run.missions.dock.p_W));
  RunReport report(s);
  std::vector<mission::RunObserver*> told = {&outputs, &progress, &pictures, &evaluation, &report};
  if (options.observer != nullptr) told.push_back(options.observer);
  mission::ObserverList observers(std::move(told));
  runner.set_observer(&observers);

  const mission::RunStatus status = runner.run(&g_stop);
  progress.finish();

  const bool interrupted = status == mission::RunStatus::kInterrupted;
  pictures.finish(runner.days(), baseline);
  abandon_if_asked_again(folder);
  const double wall = seconds_since(started);
  write_evaluation(run_folder.staging(), evaluation, interrupted);
  const nlohmann::ordered_json summary = outputs.summary(runner, interrupted, wall, pictures.seconds());
  outputs.commit(runner, summary);
  report.write(run_folder.staging(), summary, runner.days(), pictures.vmaps());
  abandon_if_asked_again(folder);
  run_folder.publish();
  if (!options.memory_out.empty()) io::save_model(runner.model(), options.memory_out);
  if (options.on_finish) options.on_finish(runner.model());
  // A signal after the last simulated second: the outputs are the whole run's, but the run was asked to stop.
  const bool stopped = interrupted || g_signals.load() > 0;

  const mission::DayStats t = outputs.totals(runner, interrupted);
  if (!options.quiet) {
    std::printf("%s: %zu weekday%s%s, %d/%d errands done, %d bumps, %d dangers, %zu cells remembered\n",
                s.name.c_str(), runner.days().size(), runner.days().size() == 1 ? "" : "s",
                interrupted ? " (interrupted: the outputs hold what was done)" : "", t.errands_ok, t.errands,
                t.bumps, t.dangers, runner.model().stored_count());
    std::printf("outputs in %s (%.2f s, of which pictures %.2f s)\n", folder.string().c_str(), wall,
                pictures.seconds());
    std::printf("open %s in a web browser to look at the run\n", (folder / run_files::kReport).c_str());
  }
  if (stopped && !interrupted)
    std::fprintf(stderr, "groundhog: a signal came while saving; the outputs hold the whole run\n");
  return stopped ? 1 : 0;
}

}  // namespace groundhog::app
