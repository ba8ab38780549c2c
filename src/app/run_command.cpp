#include "run_command.h"

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <unistd.h>

#include <groundhog/core/input_error.h>
#include <groundhog/io/days_file.h>
#include <groundhog/io/memory_file.h>
#include <groundhog/mission/weekday_runner.h>
#include <groundhog/scenario/scenario.h>

#include "map_report.h"
#include "run_outputs.h"
#include "run_pictures.h"

namespace groundhog::app {
namespace {

std::atomic<bool> g_stop{false};

extern "C" void on_interrupt(int) { g_stop.store(true); }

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

int run_scenario(const RunOptions& options) {
  const auto started = Clock::now();
  std::vector<scenario::Override> overrides;
  for (const std::string& text : options.set) overrides.push_back(scenario::parse_override(text));
  if (options.days) overrides.push_back({"run.days", std::to_string(*options.days)});
  if (options.seed) overrides.push_back({"seed", std::to_string(*options.seed)});
  const scenario::Scenario s = scenario::load_scenario(options.scenario, overrides);
  if (!options.quiet && s.run.sim.world.map) {
    std::fprintf(stderr, "groundhog: %s, read in %.2f s\n", describe_map(s.run.sim.world).c_str(),
                 seconds_since(started));
  }

  std::optional<conditioning::Memory> memory;
  if (!options.memory_in.empty()) {
    memory = io::load_memory(options.memory_in);
    const std::string mismatch = conditioning::find_mismatch(*memory, s.run.grid, s.run.conditioning.keying);
    if (!mismatch.empty()) throw InputError(options.memory_in + ": " + mismatch);
  }

  std::vector<io::DayRecord> baseline;
  if (!options.baseline.empty()) baseline = io::load_days(options.baseline);
  if (!options.memory_out.empty()) {
    const std::filesystem::path parent = std::filesystem::path(options.memory_out).parent_path();
    if (!parent.empty() && !std::filesystem::is_directory(parent)) {
      throw InputError("--memory-out " + options.memory_out + ": the folder " + parent.string() +
                       " does not exist");
    }
  }
  const std::filesystem::path folder =
      options.out.empty() ? std::filesystem::path("out") / s.name : std::filesystem::path(options.out);
  std::filesystem::create_directories(folder);
  RunOutputs outputs(folder, s);
  Progress progress(s, !options.quiet && ::isatty(STDERR_FILENO) != 0);
  mission::WeekdayRunner runner(s.run, std::move(memory));
  RunPictures pictures(folder, s, runner);
  mission::ObserverList observers({&outputs, &progress, &pictures});
  runner.set_observer(&observers);

  g_stop.store(false);
  std::signal(SIGINT, on_interrupt);
  std::signal(SIGTERM, on_interrupt);
  const mission::RunStatus status = runner.run(&g_stop);
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  progress.finish();

  const bool interrupted = status == mission::RunStatus::kInterrupted;
  pictures.finish(runner.days(), baseline);
  const double wall = seconds_since(started);
  outputs.commit(runner, interrupted, wall, pictures.seconds());
  if (!options.memory_out.empty()) io::save_memory(runner.memory(), options.memory_out);

  const mission::DayStats& t = runner.totals();
  if (!options.quiet) {
    std::printf("%s: %zu weekday%s%s, %d/%d errands done, %d bumps, %d dangers, %zu cells remembered\n",
                s.name.c_str(), runner.days().size(), runner.days().size() == 1 ? "" : "s",
                interrupted ? " (interrupted: the outputs hold what was done)" : "", t.errands_ok, t.errands,
                t.bumps, t.dangers, runner.memory().cell_count());
    std::printf("outputs in %s (%.2f s, of which pictures %.2f s)\n", folder.string().c_str(), wall,
                pictures.seconds());
  }
  return interrupted ? 1 : 0;
}

}  // namespace groundhog::app
