// How the cost grows: wall time per simulated hour of driving against the size of the crowd (0 to 400
// people on an open floor) and against the size of the map (generated buildings up to 1 km x 1 km), with
// bare Box2D with a body for every person alongside, and peak memory against the size of the map with every
// hour layer of the memory in use. Each map size runs in fresh processes, so that each peak is its own.
// Last, a month of memory on the 1 km building keyed by weekday and hour against keyed by hour.
//
// Usage: scaling_bench [--quick] [--out DIR] [--only crowd|maps|month]
// Writes DIR/crowd_scaling.csv, DIR/map_scaling.csv and DIR/map_memory.csv (DIR defaults to
// docs/benchmarks).
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <groundhog/conditioning/rescorla_wagner_model.h>
#include <groundhog/mission/weekday_runner.h>
#include <groundhog/planning/grid_planner.h>

#include "bench_scenes.h"
#include "bench_util.h"
#include "comparison.h"

namespace groundhog::bench {
namespace {

constexpr double kKiB = 1024.0;
constexpr double kStepsPerHour = kSecondsPerHour * 60.0;  // at the simulator's 1/60 s step
constexpr std::uint64_t kMapSeed = 3;
// Cells each hour layer of the memory holds in the memory measurement (or all the grid's cells, if
// fewer): far more than a working week leaves (office_week: a few hundred in all).
constexpr std::int64_t kCellsPerLayer = 10'000;

double kib_now() { return static_cast<double>(resident_kib()); }

// "RssAnon" / "RssFile" of /proc/self/status [KiB]: the heap and the mapped files (the program and its
// shared libraries).
double status_kib(const char* key) {
  std::FILE* f = std::fopen("/proc/self/status", "r");
  if (f == nullptr) return -1.0;
  char line[256];
  double value = -1.0;
  const std::size_t n = std::strlen(key);
  while (std::fgets(line, sizeof line, f) != nullptr) {
    if (std::strncmp(line, key, n) == 0 && line[n] == ':') value = std::atof(line + n + 1);
  }
  std::fclose(f);
  return value;
}

// ---- Children

// Times the drive on a generated building: setup, the full step and bare Box2D's.
int child_map_time(double side, double seconds, int repetitions) {
  const DriveTask task = generated_building(side, kMapSeed);
  const auto steps = static_cast<std::size_t>(seconds / task.config.sim.time_step);
  // On the largest maps every round builds a planner of 10^8 cells again: no warm-up round there.
  const Comparison c = compare(task, steps, repetitions, {kFull, kBox2D}, side < 500.0);
  report("map_cells",
         static_cast<double>(task.config.sim.world.map->width()) * task.config.sim.world.map->height());
  report("static_fixtures", c.static_fixtures);
  report("setup_s", c.setup_seconds);
  report("full_step_s", c.step_seconds(kFull));
  report("box2d_step_s", c.step_seconds(kBox2D));
  report("full_cpu_step_s", c.cpu_step_seconds(kFull));
  report("box2d_cpu_step_s", c.cpu_step_seconds(kBox2D));
  report("plans", static_cast<double>(c.plans));
  report("arrivals", static_cast<double>(c.arrivals));
  report("deviation_m", c.deviation[kBox2D]);
  return 0;
}

// One errand near the end of the first day: drive to the next room and back, then the skip to midnight.
void one_errand_at_night(DriveTask& task) {
  mission::RunConfig& config = task.config;
  const double start = 23.0 * kSecondsPerHour;
  config.start_at(start);
  config.missions.errands = {
      {"next room", Pose2(task.goals.front().x(), task.goals.front().y(), 0.0), start + 1.0}};
  config.days = 1;
}

// The peak of a WeekdayRunner on a generated building whose memory has every hour layer in use, and the
// resident memory after each stage; with `lazy`, world.lazy_map_fixtures on.
int child_map_memory(double side, bool lazy) {
  report("start_kib", kib_now());
  DriveTask task = generated_building(side, kMapSeed);
  task.config.sim.world.lazy_map_fixtures = lazy;
  report("map_kib", kib_now());
  conditioning::Memory memory =
      filled_memory(task.config.grid, task.config.conditioning.keying, kCellsPerLayer, kMapSeed);
  report("memory_cells", static_cast<double>(memory.cell_count()));
  report("memory_bytes", static_cast<double>(memory.allocated_bytes()));
  report("memory_kib", kib_now());
  one_errand_at_night(task);
  mission::WeekdayRunner runner(task.config, std::make_unique<conditioning::RescorlaWagnerModel>(
                                                 task.config.conditioning, std::move(memory)));
  report("runner_kib", kib_now());
  runner.run();
  report("run_kib", kib_now());
  report("errands_ok", runner.totals().errands_ok);
  report("anon_kib", status_kib("RssAnon"));
  report("file_kib", status_kib("RssFile"));
  report("peak_kib", static_cast<double>(peak_resident_kib()));
  return 0;
}

// `weekdays` weekdays of memory on the 1 km building with the given keying (month_memory: every hour the
// same kCellsPerLayer cells, every weekday), then the peak of a WeekdayRunner given it, as child_map_memory
// runs. plan_kib is taken once the visits are drawn, so that memory_kib - plan_kib is the memory's own.
int child_month_memory(const std::string& keying, int weekdays) {
  report("start_kib", kib_now());
  DriveTask task = generated_building(1000.0, kMapSeed);
  mission::RunConfig& config = task.config;
  config.conditioning.keying = keying == "weekday_hour" ? conditioning::LayerKeying::kWeekdayHour
                                                        : conditioning::LayerKeying::kHourOfDay;
  report("map_kib", kib_now());
  std::optional<conditioning::Memory> memory;
  {
    const std::vector<std::vector<MonthVisit>> visits = month_visits(config.grid, kCellsPerLayer, kMapSeed);
    report("plan_kib", kib_now());
    memory.emplace(month_memory(visits, config.grid, config.conditioning, weekdays));
    report("memory_kib", kib_now());
  }
  report("memory_cells", static_cast<double>(memory->cell_count()));
  report("memory_states", static_cast<double>(memory->state_count()));
  report("memory_bytes", static_cast<double>(memory->allocated_bytes()));
  one_errand_at_night(task);
  mission::WeekdayRunner runner(config, memory ? std::make_unique<conditioning::RescorlaWagnerModel>(
                                                     config.conditioning, std::move(*memory))
                                               : nullptr);
  runner.run();
  report("errands_ok", runner.totals().errands_ok);
  report("peak_kib", static_cast<double>(peak_resident_kib()));
  return 0;
}

// What each part holds, built one after the other as WeekdayRunner builds them; with `lazy`,
// world.lazy_map_fixtures on.
int child_map_parts(double side, bool lazy) {
  report("start_kib", kib_now());
  DriveTask task = generated_building(side, kMapSeed);
  task.config.sim.world.lazy_map_fixtures = lazy;
  const mission::RunConfig& config = task.config;
  report("map_kib", kib_now());
  const sim::Simulation simulation(config.sim, config.seed, config.calendar(), task.start_time);
  report("simulation_kib", kib_now());
  const conditioning::Memory memory =
      filled_memory(config.grid, config.conditioning.keying, kCellsPerLayer, kMapSeed);
  report("memory_kib", kib_now());
  report("peak_before_planner_kib", static_cast<double>(peak_resident_kib()));
  planning::GridPlanner planner(config.sim.world, mission::planning_bounds(config), config.sim.robot.radius,
                                config.planner);
  report("planner_kib", kib_now());
  report("planner_cells", static_cast<double>(planner.width()) * planner.height());
  report("peak_kib", static_cast<double>(peak_resident_kib()));
  // What one errand adds: the last hour's learned cost (every layer is full) and the search's tiles.
  planner.set_learned_cost(conditioning::layer_cost_map(memory, memory.layer_count() - 1),
                           config.conditioning.lambda_present);
  const planning::PlanResult plan = planner.plan(config.sim.robot.start.p_W, task.goals.front());
  report("plan_ok", plan.ok() ? 1.0 : 0.0);
  report("planner_used_kib", kib_now());
  report("planner_tiles", static_cast<double>(planner.tile_count()));
  report("planner_bytes", static_cast<double>(planner.allocated_bytes()));
  // Box2D's own share of the Simulation: the same bodies in a bare b2World, without the map's copies.
  const Recording nobody;
  const BareBox2D bare(task, nobody);
  report("box2d_kib", kib_now());
  return 0;
}

// For a profiler: records the drive on a generated building once, then replays it `replays` times through
// bare Box2D and as many times through the full step, so that stepping outweighs building.
[[gnu::noinline]] void replay_bare(const DriveTask& task, const Recording& recording, int replays) {
  for (int r = 0; r < replays; ++r) {
    BareBox2D bare(task, recording);
    for (std::size_t k = 0; k < recording.steps(); ++k) bare.step(k);
  }
}

[[gnu::noinline]] void drive_full(DriveLoop& loop, std::size_t steps) {
  for (std::size_t k = 0; k < steps; ++k) loop.step();
}

int profile_map(double side, double seconds, int replays) {
  const DriveTask task = generated_building(side, kMapSeed);
  const auto steps = static_cast<std::size_t>(seconds / task.config.sim.time_step);
  Recording recording;
  DriveLoop loop(task);
  loop.start_recording(recording);
  for (std::size_t k = 0; k < steps; ++k) loop.step(&recording);
  loop.finish_recording(recording);
  Stopwatch bare;
  replay_bare(task, recording, replays);
  const double bare_s = bare.seconds();
  Stopwatch full;
  drive_full(loop, steps * static_cast<std::size_t>(replays));
  std::printf("%zu steps x %d: bare Box2D %.3f us a step, full %.3f us a step\n", steps, replays,
              1e6 * bare_s / static_cast<double>(steps * static_cast<std::size_t>(replays)),
              1e6 * full.seconds() / static_cast<double>(steps * static_cast<std::size_t>(replays)));
  return 0;
}

// ---- The parent

void crowd_scaling(bool quick, const std::string& out) {
  const std::vector<int> sizes =
      quick ? std::vector<int>{0, 100, 400} : std::vector<int>{0, 25, 50, 100, 150, 200, 300, 400};
  const double seconds = quick ? 30.0 : 60.0;
  const int repetitions = quick ? 3 : 7;
  CsvWriter csv(
      out + "/crowd_scaling.csv",
      {"people_nominal", "people_mean", "bodies_mean", "full_s_per_h", "world_s_per_h", "box2d_s_per_h",
       "box2d_all_s_per_h", "full_vs_box2d", "world_vs_box2d", "full_vs_box2d_all", "full_cpu_s_per_h",
       "box2d_cpu_s_per_h", "box2d_all_cpu_s_per_h", "full_vs_box2d_cpu", "events", "replay_deviation_m"});
  std::printf(
      "Crowd on a 40 m x 40 m floor, %.0f simulated seconds a repetition, %d repetitions, wall seconds per "
      "simulated hour of driving (medians):\n",
      seconds, repetitions);
  std::printf("box2d: bare Box2D with the bodies World held each step; all: with a body for every person\n");
  std::printf("%8s %8s %7s | %10s %10s %10s %10s | %10s %10s %10s %10s | %7s %9s\n", "nominal", "present",
              "bodies", "full", "world", "box2d", "all", "full/box2d", "world/box2d", "(cpu time)",
              "full/all", "events", "replay m");
  for (const int n : sizes) {
    const DriveTask task = crowd_floor(n);
    const auto steps = static_cast<std::size_t>(seconds / task.config.sim.time_step);
    const Comparison c = compare(task, steps, repetitions, {kFull, kWorld, kBox2D, kBox2DAll});
    const double full = c.step_seconds(kFull) * kStepsPerHour;
    const double world = c.step_seconds(kWorld) * kStepsPerHour;
    const double box2d = c.step_seconds(kBox2D) * kStepsPerHour;
    const double all = c.step_seconds(kBox2DAll) * kStepsPerHour;
    csv.row({static_cast<double>(n), c.recording.mean_people(), c.recording.mean_bodies(), full, world, box2d,
             all, c.ratio(kFull), c.ratio(kWorld), c.ratio(kFull, kBox2DAll),
             c.cpu_step_seconds(kFull) * kStepsPerHour, c.cpu_step_seconds(kBox2D) * kStepsPerHour,
             c.cpu_step_seconds(kBox2DAll) * kStepsPerHour, c.cpu_ratio(kFull), static_cast<double>(c.events),
             c.deviation[kBox2D]});
    std::printf("%8d %8.1f %7.1f | %10.2f %10.2f %10.2f %10.2f | %10.3f %10.3f %10.3f %10.3f | %7lld %9.2g\n",
                n, c.recording.mean_people(), c.recording.mean_bodies(), full, world, box2d, all,
                c.ratio(kFull), c.ratio(kWorld), c.cpu_ratio(kFull), c.ratio(kFull, kBox2DAll),
                static_cast<long long>(c.events), c.deviation[kBox2D]);
    if (n == sizes.back()) {
      print_figure("crowd_" + std::to_string(n) + "_full_s_per_sim_hour", full, "s");
      print_figure("crowd_" + std::to_string(n) + "_box2d_s_per_sim_hour", box2d, "s");
      print_ratio("crowd" + std::to_string(n) + "_vs_box2d", c.ratio(kFull));
      print_ratio("crowd" + std::to_string(n) + "_vs_box2d_all_bodies", c.ratio(kFull, kBox2DAll));
    }
  }
}

void map_scaling(bool quick, const std::string& out) {
  const std::vector<double> sides =
      quick ? std::vector<double>{25, 250, 1000} : std::vector<double>{25, 50, 100, 250, 500, 1000};
  const double seconds = quick ? 30.0 : 60.0;
  // Every repetition builds the world and the planner again: 20 s on the 1 km map.
  const auto repetitions = [quick](double side) { return side < 500.0 ? (quick ? 3 : 7) : (quick ? 1 : 3); };
  CsvWriter time_csv(out + "/map_scaling.csv",
                     {"side_m", "map_cells", "static_fixtures", "planner_cells", "setup_s", "full_s_per_h",
                      "box2d_s_per_h", "full_vs_box2d", "full_cpu_s_per_h", "box2d_cpu_s_per_h", "plans"});
  CsvWriter memory_csv(
      out + "/map_memory.csv",
      {"side_m", "runner_peak_mib", "peak_before_planner_mib", "start_mib", "map_mib", "memory_mib",
       "memory_cells", "heap_mib", "files_mib", "simulation_mib", "box2d_mib", "planner_grid_mib",
       "planner_used_mib", "planner_bytes_mib", "planner_tiles", "planner_cells"});
  std::printf(
      "\nGenerated buildings (0.5 m map cells, 10 m rooms), %.0f simulated seconds a repetition, %d "
      "repetitions (%d from 500 m):\n",
      seconds, repetitions(0.0), repetitions(1000.0));
  std::printf("%6s %10s %8s %11s %8s | %9s %9s %8s | %9s %9s %9s %9s\n", "side m", "map cells", "fixtures",
              "plan cells", "setup s", "full s/h", "box2d s/h", "ratio", "peak MiB", "pre-plan", "planner",
              "memory");
  for (const double side : sides) {
    const std::string s = std::to_string(side);
    std::map<std::string, double> t =
        run_child({"--child-map-time", s, std::to_string(seconds), std::to_string(repetitions(side))});
    std::map<std::string, double> m = run_child({"--child-map-memory", s});
    std::map<std::string, double> p = run_child({"--child-map-parts", s});
    const double full = t["full_step_s"] * kStepsPerHour;
    const double box2d = t["box2d_step_s"] * kStepsPerHour;
    time_csv.row({side, t["map_cells"], t["static_fixtures"], p["planner_cells"], t["setup_s"], full, box2d,
                  full / box2d, t["full_cpu_step_s"] * kStepsPerHour, t["box2d_cpu_step_s"] * kStepsPerHour,
                  t["plans"]});
    const double planner = (p["planner_kib"] - p["memory_kib"]) / kKiB;  // the planner as built
    const double box2d_mib = (p["box2d_kib"] - p["planner_used_kib"]) / kKiB;
    const double before_planner = p["peak_before_planner_kib"] / kKiB;
    memory_csv.row({side, m["peak_kib"] / kKiB, before_planner, m["start_kib"] / kKiB,
                    (m["map_kib"] - m["start_kib"]) / kKiB, (m["memory_kib"] - m["map_kib"]) / kKiB,
                    m["memory_cells"], m["anon_kib"] / kKiB, m["file_kib"] / kKiB,
                    (p["simulation_kib"] - p["map_kib"]) / kKiB, box2d_mib, planner,
                    (p["planner_used_kib"] - p["memory_kib"]) / kKiB, p["planner_bytes"] / (kKiB * kKiB),
                    p["planner_tiles"], p["planner_cells"]});
    std::printf("%6.0f %10.0f %8.0f %11.0f %8.3f | %9.2f %9.2f %8.3f | %9.1f %9.1f %9.1f %9.1f\n", side,
                t["map_cells"], t["static_fixtures"], p["planner_cells"], t["setup_s"], full, box2d,
                full / box2d, m["peak_kib"] / kKiB, before_planner, planner,
                (m["memory_kib"] - m["map_kib"]) / kKiB);
    if (side == sides.back()) {
      print_figure("map_1km_full_s_per_sim_hour", full, "s");
      print_figure("map_1km_setup_s", t["setup_s"], "s");
      print_figure("map_1km_runner_peak_mib", m["peak_kib"] / kKiB, "MiB");
      print_figure("map_1km_planner_mib", planner, "MiB");
      print_figure("map_1km_peak_before_planner_mib", before_planner, "MiB");
      print_figure("map_1km_planner_used_mib", (p["planner_used_kib"] - p["memory_kib"]) / kKiB, "MiB");
      print_figure("map_1km_box2d_mib", box2d_mib, "MiB");
      print_figure("map_1km_memory_mib", (m["memory_kib"] - m["map_kib"]) / kKiB, "MiB");
      print_figure("map_1km_memory_bytes_per_cell",
                   (m["memory_kib"] - m["map_kib"]) * kKiB / m["memory_cells"], "B");
      print_figure("map_1km_memory_allocated_bytes_per_cell", m["memory_bytes"] / m["memory_cells"], "B");
      print_figure("map_1km_libraries_mib", m["start_kib"] / kKiB, "MiB");
      // The same with only the map's fixtures near the robot (world.lazy_map_fixtures).
      std::map<std::string, double> lm = run_child({"--child-map-memory", s, "lazy"});
      std::map<std::string, double> lp = run_child({"--child-map-parts", s, "lazy"});
      const double lazy_peak = lm["peak_kib"] / kKiB;
      const double lazy_simulation = (lp["simulation_kib"] - lp["map_kib"]) / kKiB;
      const double lazy_box2d = (lp["box2d_kib"] - lp["planner_used_kib"]) / kKiB;
      std::printf(
          "%6.0f with world.lazy_map_fixtures: peak %.1f MiB, Simulation %.1f MiB, Box2D alone %.1f MiB\n",
          side, lazy_peak, lazy_simulation, lazy_box2d);
      print_figure("map_1km_runner_peak_lazy_fixtures_mib", lazy_peak, "MiB");
      CsvWriter lazy_csv(out + "/map_memory_lazy.csv",
                         {"side_m", "runner_peak_mib", "simulation_mib", "box2d_mib"});
      lazy_csv.row({side, lazy_peak, lazy_simulation, lazy_box2d});
      print_figure("map_1km_simulation_mib", (p["simulation_kib"] - p["map_kib"]) / kKiB, "MiB");
      print_figure("map_1km_simulation_lazy_fixtures_mib", lazy_simulation, "MiB");
      print_figure("map_1km_box2d_lazy_fixtures_mib", lazy_box2d, "MiB");
    }
  }
}

// A month of memory on the 1 km building, keyed by weekday and hour against keyed by hour: the heap its
// tables take (exact), the growth of resident memory while it was filled, and the peak of a run given it.
// The month ends on a Friday, when every weekday has had the same trials; two days before, Monday to
// Wednesday are a trial ahead of Thursday and Friday, which is as far apart as the weekdays get.
void month_memory_scaling() {
  constexpr int kMonth = 4 * kWeekdayCount;
  constexpr int kWednesday = kMonth - 2;
  std::printf(
      "\nA month (4 weeks of 5 weekdays) on the 1 km building, the same %lld cells met every hour of every "
      "day:\n",
      static_cast<long long>(kCellsPerLayer));
  std::printf("%-13s %8s %7s %10s %10s %9s %11s %9s %9s\n", "keying", "weekdays", "layers", "cells", "states",
              "heap MiB", "heap B/cell", "RSS MiB", "peak MiB");
  std::map<std::pair<int, std::string>, std::map<std::string, double>> runs;
  for (const int weekdays : {kMonth, kWednesday}) {
    for (const std::string keying : {"hour_of_day", "weekday_hour"}) {
      std::map<std::string, double> m = run_child({"--child-month-memory", keying, std::to_string(weekdays)});
      const double rss_mib = (m["memory_kib"] - m["plan_kib"]) / kKiB;
      std::printf("%-13s %8d %7d %10.0f %10.0f %9.1f %11.1f %9.1f %9.1f\n", keying.c_str(), weekdays,
                  keying == "hour_of_day" ? kHoursPerDay : kHoursPerDay * kWeekdayCount, m["memory_cells"],
                  m["memory_states"], m["memory_bytes"] / (kKiB * kKiB),
                  m["memory_bytes"] / m["memory_cells"], rss_mib, m["peak_kib"] / kKiB);
      runs[{weekdays, keying}] = m;
    }
  }
  std::map<std::string, double>& hour = runs[{kMonth, "hour_of_day"}];
  std::map<std::string, double>& weekday = runs[{kMonth, "weekday_hour"}];
  print_figure("month_1km_hour_memory_mib", hour["memory_bytes"] / (kKiB * kKiB), "MiB");
  print_figure("month_1km_weekday_memory_mib", weekday["memory_bytes"] / (kKiB * kKiB), "MiB");
  print_figure("month_1km_hour_memory_rss_mib", (hour["memory_kib"] - hour["plan_kib"]) / kKiB, "MiB");
  print_figure("month_1km_weekday_memory_rss_mib", (weekday["memory_kib"] - weekday["plan_kib"]) / kKiB,
               "MiB");
  print_figure("month_1km_hour_cells", hour["memory_cells"], "cells");
  print_figure("month_1km_weekday_cells", weekday["memory_cells"], "cells");
  print_figure("month_1km_weekday_states", weekday["memory_states"], "states");
  print_figure("month_1km_hour_runner_peak_mib", hour["peak_kib"] / kKiB, "MiB");
  print_figure("month_1km_weekday_runner_peak_mib", weekday["peak_kib"] / kKiB, "MiB");
  print_ratio("memory_weekday_vs_hour", weekday["memory_bytes"] / hour["memory_bytes"]);
  print_ratio("peak_weekday_vs_hour", weekday["peak_kib"] / hour["peak_kib"]);
  print_ratio("memory_weekday_vs_hour_wednesday", runs[{kWednesday, "weekday_hour"}]["memory_bytes"] /
                                                      runs[{kWednesday, "hour_of_day"}]["memory_bytes"]);
}

int run(int argc, char** argv) {
  bool quick = false;
  std::string out = source_file("docs/benchmarks");
  std::string only;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--quick") == 0) {
      quick = true;
    } else if (std::strcmp(argv[i], "--out") == 0 && i + 1 < argc) {
      out = argv[++i];
    } else if (std::strcmp(argv[i], "--only") == 0 && i + 1 < argc) {
      only = argv[++i];
    } else {
      std::fprintf(stderr, "usage: scaling_bench [--quick] [--out DIR] [--only crowd|maps|month]\n");
      return 2;
    }
  }
  if (only.empty() || only == "crowd") crowd_scaling(quick, out);
  if (only.empty() || only == "maps") map_scaling(quick, out);
  if (only.empty() || only == "month") month_memory_scaling();
  return 0;
}

}  // namespace
}  // namespace groundhog::bench

int main(int argc, char** argv) {
  using namespace groundhog::bench;
  if (argc == 5 && std::strcmp(argv[1], "--child-map-time") == 0)
    return child_map_time(std::atof(argv[2]), std::atof(argv[3]), std::atoi(argv[4]));
  const bool lazy = argc == 4 && std::strcmp(argv[3], "lazy") == 0;
  if ((argc == 3 || lazy) && std::strcmp(argv[1], "--child-map-memory") == 0)
    return child_map_memory(std::atof(argv[2]), lazy);
  if ((argc == 3 || lazy) && std::strcmp(argv[1], "--child-map-parts") == 0)
    return child_map_parts(std::atof(argv[2]), lazy);
  if (argc == 4 && std::strcmp(argv[1], "--child-month-memory") == 0)
    return child_month_memory(argv[2], std::atoi(argv[3]));
  if (argc == 5 && std::strcmp(argv[1], "--profile-map") == 0)
    return profile_map(std::atof(argv[2]), std::atof(argv[3]), std::atoi(argv[4]));
  return run(argc, argv);
}
