// The simulator's full step against bare Box2D on office_week with its crowds active, and on gdc_week.
//
// First Google Benchmark micro-benchmarks of the pieces (Simulation::step, the depth fan, the bumper scan),
// then the comparison: DriveLoop (drive_loop.h: what WeekdayRunner does per step while the robot drives,
// with Simulation::step inside) records a drive of office_week on a Tuesday from 08:30 (the replayed
// zara01 crowd in the entrance hall, the delivery box out) and from 12:15 (the lunch crowd), and one of
// gdc_week on a Tuesday from 12:15 (its lunch crowd); the same motion is then replayed through
// Simulation::step alone, World::step alone, bare Box2D holding the bodies World held in each step
// (BareBox2D, the anchor) and bare Box2D with a body for every person, repetitions of the five interleaved
// in one process. Ends with
//   ratio sim_vs_box2d X              full step (DriveLoop) / bare b2World::Step, office_week's two drives
//   ratio sim_vs_box2d_lunch X        the same, office_week's 12:15 drive alone
//   ratio sim_vs_box2d_gdc_week X     the same, gdc_week's drive
//   ratio sim_vs_box2d_all_bodies X   office_week's full step / bare Box2D with a body for everyone
//   ratio sim_vs_box2d_exact_steps X  office_week's full step, Box2D stepping every step / bare Box2D
//   ratio simstep_vs_box2d X          Simulation::step / bare Box2D
//   ratio world_vs_box2d X            World::step / bare Box2D
// each the median over the repetitions of the ratio within a repetition.
//
// Options (before any Google Benchmark option): --quick (fewer runner repetitions; the comparison with bare
// Box2D is the same in both modes), --profile=NAME (only drive NAME, office_0830, office_1215 or gdc_1215,
// for a profiler; see docs/benchmarks.md), --profile-seconds=S (how long, simulated; 120 s) and
// --profile-exact-steps (with world.skip_free_steps off).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include <groundhog/mission/weekday_runner.h>
#include <groundhog/sim/simulation.h>

#include "bench_scenes.h"
#include "bench_util.h"
#include "comparison.h"
#include "drive_loop.h"

namespace groundhog::bench {
namespace {

constexpr std::int64_t kTuesday = 1;  // the delivery box stands on Tuesdays: every kind of object is in play
constexpr double kMorning = 8.5 * kSecondsPerHour;
constexpr double kNoon = 12.25 * kSecondsPerHour;

// ---- Micro-benchmarks

// One Simulation::step of office_week on Tuesday at a time of day, the robot driving a slow circle.
void BM_OfficeStep(benchmark::State& state) {
  const DriveTask task = office_drive(kTuesday, static_cast<double>(state.range(0)) * 60.0);
  sim::Simulation sim(task.config.sim, task.config.seed, task.config.calendar(), task.start_time);
  for (int i = 0; i < 600; ++i) sim.step({0.3, 0.2});
  for (auto _ : state) sim.step({0.3, 0.2});
  state.counters["people"] = static_cast<double>(sim.world().people().size());
}
BENCHMARK(BM_OfficeStep)->Arg(8 * 60 + 30)->Arg(12 * 60 + 15)->ArgName("minute");

// The depth fan (31 rays of 4 m), cast once; Simulation casts it every sixth step.
void BM_DepthScan(benchmark::State& state) {
  const DriveTask task = office_drive(kTuesday, kMorning);
  sim::Simulation sim(task.config.sim, task.config.seed, task.config.calendar(), task.start_time);
  for (int i = 0; i < 600; ++i) sim.step({0.3, 0.2});
  sim::DepthScan scan;
  for (auto _ : state) {
    sim.world().scan_depth(scan);
    benchmark::DoNotOptimize(scan.range.data());
  }
}
BENCHMARK(BM_DepthScan);

// The bumper scan over the robot's contacts, every step.
void BM_Bumpers(benchmark::State& state) {
  const DriveTask task = office_drive(kTuesday, kMorning);
  sim::Simulation sim(task.config.sim, task.config.seed, task.config.calendar(), task.start_time);
  for (int i = 0; i < 600; ++i) sim.step({0.3, 0.2});
  for (auto _ : state) benchmark::DoNotOptimize(sim.world().bumpers());
}
BENCHMARK(BM_Bumpers);

// ---- The comparison

// The real WeekdayRunner, one errand there and back from the dock at a time of day: wall time of run()
// per physics step it drove (the skip to midnight afterwards costs a few ticks).
double runner_step_seconds(double time_of_day, const std::string& place, int repetitions) {
  const scenario::Scenario s = office_week();
  mission::RunConfig config = s.run;
  config.missions.errands = {{place, s.places.at(place), time_of_day}};
  config.start_at(WorkCalendar::start_of_day(kTuesday) + time_of_day - 1.0);
  config.days = 1;
  struct Steps : mission::RunObserver {
    void on_errand(const mission::ErrandRecord& r) override { driven += r.end - r.start; }
    double driven = 0.0;  // [s]
  };
  std::vector<double> per_step;
  for (int rep = 0; rep < repetitions; ++rep) {
    mission::WeekdayRunner runner(config);
    Steps steps;
    runner.set_observer(&steps);
    Stopwatch clock;
    runner.run();
    per_step.push_back(clock.seconds() / (steps.driven / config.sim.time_step));
  }
  return median(per_step);
}

// The depth fan as World::scan_depth casts it (one tree query, rays nearest first) and as
// World::scan_depth_reference does (b2World::RayCast a ray), on every sixth step of a recorded drive replayed
// through Simulation: mean time a scan of each, and how many rays agree exactly.
struct DepthCheck {
  int scans = 0;
  std::int64_t rays = 0;
  std::int64_t same = 0;
  double world_us = 0.0;      // mean per scan
  double reference_us = 0.0;  // mean per scan
};

DepthCheck check_depth(const DriveTask& task, const Recording& recording) {
  SimulationReplay sim(task, recording);
  sim::DepthScan a;
  sim::DepthScan b;
  DepthCheck c;
  double world_s = 0.0;
  double reference_s = 0.0;
  for (std::size_t k = 0; k < recording.steps(); ++k) {
    sim.step(k);
    if (k % 6 != 5) continue;
    const sim::World& world = sim.simulation().world();
    Stopwatch w;
    world.scan_depth(a);
    world_s += w.seconds();
    Stopwatch r;
    world.scan_depth_reference(b);
    reference_s += r.seconds();
    ++c.scans;
    for (std::size_t i = 0; i < a.range.size(); ++i) {
      ++c.rays;
      const bool both_nan = std::isnan(a.range[i]) && std::isnan(b.range[i]);
      if (both_nan || a.range[i] == b.range[i]) ++c.same;
    }
  }
  c.world_us = 1e6 * world_s / std::max(1, c.scans);
  c.reference_us = 1e6 * reference_s / std::max(1, c.scans);
  return c;
}

[[gnu::noinline]] void profile_drive(const DriveTask& task, std::size_t steps) {
  DriveLoop loop(task);
  for (std::size_t k = 0; k < steps; ++k) loop.step();
  std::printf("%s: %zu steps, %lld plans, %lld events\n", task.name.c_str(), steps,
              static_cast<long long>(loop.plans()), static_cast<long long>(loop.events()));
}

int run(int argc, char** argv) {
  bool quick = false;
  std::string profile;
  double profile_seconds = 120.0;  // [s] simulated
  bool profile_exact = false;
  std::vector<char*> rest = {argv[0]};
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--quick") == 0) {
      quick = true;
    } else if (std::strncmp(argv[i], "--profile=", 10) == 0) {
      profile = argv[i] + 10;
    } else if (std::strcmp(argv[i], "--profile-exact-steps") == 0) {
      profile_exact = true;
    } else if (std::strncmp(argv[i], "--profile-seconds=", 18) == 0) {
      profile_seconds = std::atof(argv[i] + 18);
    } else {
      rest.push_back(argv[i]);
    }
  }
  const std::vector<DriveTask> tasks = {office_drive(kTuesday, kMorning), office_drive(kTuesday, kNoon),
                                        gdc_drive(kTuesday)};
  // The comparison with bare Box2D takes seconds, so --quick leaves it alone: both modes measure the same
  // drives (a shorter one would weigh the entrance hall's first minute more).
  const double seconds = 120.0;  // [s] simulated per repetition
  const auto steps = static_cast<std::size_t>(seconds / tasks.front().config.sim.time_step);
  if (!profile.empty()) {
    for (DriveTask task : tasks) {
      task.config.sim.world.skip_free_steps = !profile_exact;
      if (task.name == profile)
        profile_drive(task, static_cast<std::size_t>(profile_seconds / task.config.sim.time_step));
    }
    return 0;
  }

  int rest_argc = static_cast<int>(rest.size());
  benchmark::Initialize(&rest_argc, rest.data());
  if (benchmark::ReportUnrecognizedArguments(rest_argc, rest.data())) return 1;
  benchmark::RunSpecifiedBenchmarks();

  const int repetitions = 31;
  std::vector<Comparison> comparisons;
  for (const DriveTask& task : tasks) comparisons.push_back(compare(task, steps, repetitions));
  const std::span<const Comparison> office = std::span<const Comparison>(comparisons).first(2);

  std::printf("\n%.0f simulated seconds (%zu steps of 1/60 s) a repetition, %d repetitions, medians:\n",
              seconds, steps, repetitions);
  std::printf("box2d: bare Box2D with the bodies World held each step; all: with a body for every person\n");
  std::printf("%-12s %6s %6s %8s %5s %6s | %8s %8s %8s %8s %8s | %10s %10s %10s %10s\n", "drive", "people",
              "bodies", "fixtures", "plans", "events", "full us", "sim us", "world us", "box2d us", "all us",
              "full/box2d", "sim/box2d", "world/box2d", "full/all");
  for (const Comparison& c : comparisons) {
    std::printf(
        "%-12s %6.2f %6.2f %8d %5lld %6lld | %8.3f %8.3f %8.3f %8.3f %8.3f | %10.3f %10.3f %10.3f %10.3f\n",
        c.name.c_str(), c.recording.mean_people(), c.recording.mean_bodies(), c.static_fixtures,
        static_cast<long long>(c.plans), static_cast<long long>(c.events), 1e6 * c.step_seconds(kFull),
        1e6 * c.step_seconds(kSimulation), 1e6 * c.step_seconds(kWorld), 1e6 * c.step_seconds(kBox2D),
        1e6 * c.step_seconds(kBox2DAll), c.ratio(kFull), c.ratio(kSimulation), c.ratio(kWorld),
        c.ratio(kFull, kBox2DAll));
    std::printf(
        "%-12s in CPU time: full/box2d %.3f, sim/box2d %.3f, world/box2d %.3f; the replays end %.2g m "
        "(simulation), %.2g m (world), %.2g m (box2d), %.2g m (all) from the drive\n",
        "", c.cpu_ratio(kFull), c.cpu_ratio(kSimulation), c.cpu_ratio(kWorld), c.deviation[kSimulation],
        c.deviation[kWorld], c.deviation[kBox2D], c.deviation[kBox2DAll]);
    std::printf(
        "%-12s %.1f %% of the steps free (world.skip_free_steps); stepping Box2D every step: %.3f us a full "
        "step, full/box2d %.3f, the drive ending %.2g m from the free steps' one\n",
        "", 100.0 * c.free_share, 1e6 * c.step_seconds(kFullExact), c.ratio(kFullExact),
        c.deviation[kFullExact]);
  }
  for (std::size_t i = 0; i < comparisons.size(); ++i) {
    const DepthCheck d = check_depth(tasks[i], comparisons[i].recording);
    std::printf(
        "depth fan on %s: World::scan_depth %.2f us a scan, ray by ray through b2World::RayCast %.2f us "
        "(x%.2f); %lld of %lld rays of %d scans the same\n",
        tasks[i].name.c_str(), d.world_us, d.reference_us, d.reference_us / d.world_us,
        static_cast<long long>(d.same), static_cast<long long>(d.rays), d.scans);
    print_figure("depth_scan_us_" + tasks[i].name, d.world_us, "us");
    print_figure("depth_scan_reference_us_" + tasks[i].name, d.reference_us, "us");
  }
  const double runner_morning = runner_step_seconds(kMorning, "reception", quick ? 3 : 7);
  const double runner_noon = runner_step_seconds(kNoon, "storeroom", quick ? 3 : 7);
  std::printf("WeekdayRunner, one errand from the dock: %.3f us a step at 08:30, %.3f us at 12:15\n",
              1e6 * runner_morning, 1e6 * runner_noon);

  for (const Comparison& c : comparisons) {
    print_figure("step_full_us_" + c.name, 1e6 * c.step_seconds(kFull), "us");
    print_figure("step_simulation_us_" + c.name, 1e6 * c.step_seconds(kSimulation), "us");
    print_figure("step_world_us_" + c.name, 1e6 * c.step_seconds(kWorld), "us");
    print_figure("step_box2d_us_" + c.name, 1e6 * c.step_seconds(kBox2D), "us");
    print_figure("step_box2d_all_bodies_us_" + c.name, 1e6 * c.step_seconds(kBox2DAll), "us");
    print_figure("step_full_exact_steps_us_" + c.name, 1e6 * c.step_seconds(kFullExact), "us");
    print_figure("free_step_share_" + c.name, c.free_share, "");
  }
  print_figure("step_runner_us_office_0830", 1e6 * runner_morning, "us");
  print_figure("step_runner_us_office_1215", 1e6 * runner_noon, "us");
  print_ratio("sim_vs_box2d", pooled_ratio(office, kFull));
  print_ratio("sim_vs_box2d_lunch", comparisons[1].ratio(kFull));
  print_ratio("sim_vs_box2d_gdc_week", comparisons[2].ratio(kFull));
  print_ratio("sim_vs_box2d_all_bodies", pooled_ratio(office, kFull, false, kBox2DAll));
  print_ratio("sim_vs_box2d_exact_steps", pooled_ratio(office, kFullExact));
  print_ratio("simstep_vs_box2d", pooled_ratio(office, kSimulation));
  print_ratio("world_vs_box2d", pooled_ratio(office, kWorld));
  print_ratio("sim_vs_box2d_cpu_time", pooled_ratio(office, kFull, true));
  benchmark::Shutdown();
  return 0;
}

}  // namespace
}  // namespace groundhog::bench

int main(int argc, char** argv) { return groundhog::bench::run(argc, argv); }
