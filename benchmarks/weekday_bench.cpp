// Whole simulated weekdays of office_week through WeekdayRunner, as `groundhog run` runs them but without
// files or pictures: one weekday, the scenario's week of five, and wall time against the number of weekdays
// (it should grow linearly), each run in a fresh process so that its peak memory is its own. Then the week
// of office_week and of gdc_week (a real floor's SLAM map) stepped three ways: with free steps
// (world.skip_free_steps, the default), with Box2D stepping every step, and in runs of up to a scan period
// (world.free_run_steps: 6, an option), each against the same-bodies bare Box2D anchor
// (comparison.h) stepping its world as often as a 60 Hz clock would over the time the robot drove: the
// anchor's time a step, from drives of the same scenario at each errand hour, times the week's driven steps,
// measured in the same process before and after the week. Last, the week learnt by each learning model.
//
// Usage: weekday_bench [--quick] [--out DIR]   writes DIR/weekdays.csv (DIR defaults to docs/benchmarks)
// Summary lines: figure weekday_wall_s, weekday_sim_per_real, weekday_peak_mib, week_wall_s, ...,
// ratio week_vs_box2d_steps (office_week in runs), week_vs_box2d_steps_default (free steps, the default),
// week_vs_box2d_steps_exact (Box2D stepping every step) and the same three for gdc_week; then
// weekday_vs_thesis_NAME, a weekday of office_week learnt by each other model over the thesis rule's.
#include <array>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include <groundhog/conditioning/learning_model.h>
#include <groundhog/mission/weekday_runner.h>

#include "bench_scenes.h"
#include "bench_util.h"
#include "comparison.h"
#include "line_fit.h"

namespace groundhog::bench {
namespace {

constexpr double kKiB = 1024.0;

// The scenario a child runs: office_week, or gdc_week.
scenario::Scenario scenario_named(const std::string& name) {
  return name == "gdc" ? gdc_week() : office_week();
}

// Bare Box2D's time a step [s] (the same bodies as World's), over drives of the scenario from its dock at
// each errand hour 08:00 to 17:00 on a Tuesday, a minute each.
double anchor_step_seconds(const std::string& name) {
  const scenario::Scenario s = scenario_named(name);
  double seconds = 0.0;
  double steps = 0.0;
  for (int hour = 8; hour <= 17; ++hour) {
    const double time_of_day = hour * kSecondsPerHour;
    const DriveTask task = name == "gdc" ? gdc_drive(s, 1, time_of_day) : office_drive(s, 1, time_of_day);
    const auto n = static_cast<std::size_t>(60.0 / task.config.sim.time_step);
    const Comparison c = compare(task, n, 3, {kBox2D});
    seconds += c.step_seconds(kBox2D) * static_cast<double>(n - 1);
    steps += static_cast<double>(n - 1);
  }
  return seconds / steps;
}

// How a run steps its physics.
enum class Stepping { kExact, kFreeSteps, kRuns };
constexpr int kRunSteps = 6;  // world.free_run_steps of the runs: a scan period at 60 Hz

// The child: runs `days` weekdays of a scenario (office or gdc), stepped as `stepping` says, and reports
// what it measured; with `anchor`, bare Box2D's time a step over the scenario's drives too.
int child_run(int days, const std::string& name, Stepping stepping, bool anchor,
              conditioning::ModelKind model) {
  report("start_kib", static_cast<double>(resident_kib()));
  const double anchor_before = anchor ? anchor_step_seconds(name) : 0.0;
  Stopwatch load;
  mission::RunConfig config = scenario_named(name).run;
  config.days = days;
  config.sim.world.skip_free_steps = stepping != Stepping::kExact;
  config.sim.world.free_run_steps = stepping == Stepping::kRuns ? kRunSteps : 1;
  config.learning.model = model;
  mission::WeekdayRunner runner(config);
  struct Driven : mission::RunObserver {
    void on_errand(const mission::ErrandRecord& r) override { seconds += r.end - r.start; }
    double seconds = 0.0;  // [s] simulated on errands, stepped
  } driven;
  runner.set_observer(&driven);
  const double load_seconds = load.seconds();
  const double cpu = thread_cpu_seconds();
  Stopwatch clock;
  runner.run();
  const double wall = clock.seconds();
  report("cpu_s", thread_cpu_seconds() - cpu);
  report("driven_s", driven.seconds);
  const mission::DayStats& totals = runner.totals();
  report("load_s", load_seconds);
  report("wall_s", wall);
  report("simulated_s", runner.time() - config.start());
  report("errands", totals.errands);
  report("errands_ok", totals.errands_ok);
  report("bumps", totals.bumps);
  report("dangers", totals.dangers);
  report("cells", static_cast<double>(runner.model().stored_count()));
  report("peak_kib", static_cast<double>(peak_resident_kib()));
  if (anchor) report("anchor_step_s", 0.5 * (anchor_before + anchor_step_seconds(name)));
  return 0;
}

// Each way of stepping: its name on a child's command line and in figure names, what the summary calls it,
// and its ratio line's suffix.
struct SteppingName {
  Stepping stepping;
  const char* name;
  const char* description;
  const char* ratio_suffix;
};
constexpr std::array<SteppingName, 3> kSteppings = {{
    {Stepping::kExact, "exact", "Box2D stepping every step", "_exact"},
    {Stepping::kFreeSteps, "free_steps", "free steps, the default", "_default"},
    {Stepping::kRuns, "runs", "runs of up to 6 steps, world.free_run_steps: 6", ""},
}};

const SteppingName& named(Stepping stepping) { return kSteppings[static_cast<std::size_t>(stepping)]; }

const char* mode_name(Stepping stepping) { return named(stepping).name; }

Stepping stepping_named(const std::string& name) {
  for (const SteppingName& s : kSteppings) {
    if (name == s.name) return s.stepping;
  }
  std::fprintf(stderr, "weekday_bench: unknown stepping %s\n", name.c_str());
  std::exit(2);
}

// A child's run; by default stepping as the scenarios do (free steps), learning by the thesis's rule.
std::map<std::string, double> run_days(
    int days, const std::string& name = "office", Stepping stepping = Stepping::kFreeSteps,
    bool anchor = false, conditioning::ModelKind model = conditioning::ModelKind::kRescorlaWagner) {
  return run_child({"--child-run", std::to_string(days), name, mode_name(stepping), anchor ? "anchor" : "-",
                    std::string(conditioning::model_name(model))});
}

// office_week's week learnt by each model against the thesis's rule, runs of the two taking turns so that
// the machine's load falls on both alike: a weekday's cost is the week's over five.
void models_against_thesis(int repetitions) {
  for (const conditioning::ModelKind model : conditioning::kAllModelKinds) {
    if (model == conditioning::ModelKind::kRescorlaWagner) continue;
    std::vector<double> thesis, other;
    std::map<std::string, double> w;
    for (int rep = 0; rep < repetitions; ++rep) {
      thesis.push_back(run_days(5)["wall_s"]);
      w = run_days(5, "office", Stepping::kFreeSteps, false, model);
      other.push_back(w["wall_s"]);
    }
    const std::string name(conditioning::model_name(model));
    std::printf(
        "office_week, five weekdays learnt by %s: %.3f s wall (median of %zu; the thesis's rule %.3f s), "
        "%g bumps, %g dangers, %g errands done of %g\n",
        name.c_str(), median(other), other.size(), median(thesis), w["bumps"], w["dangers"], w["errands_ok"],
        w["errands"]);
    print_figure("week_wall_s_" + name, median(other), "s");
    print_ratio("weekday_vs_thesis_" + name, median(other) / median(thesis));
  }
}

// A week of a scenario stepped each way, against the anchor: the medians of `repetitions`.
void week_against_anchor(const std::string& name, const std::string& scenario, int repetitions) {
  for (const SteppingName& way : kSteppings) {
    const Stepping stepping = way.stepping;
    std::vector<double> wall, cpu, ratio;
    std::map<std::string, double> w;
    for (int rep = 0; rep < repetitions; ++rep) {
      w = run_days(5, name, stepping, true);
      wall.push_back(w["wall_s"]);
      cpu.push_back(w["cpu_s"]);
      ratio.push_back(w["wall_s"] / (w["anchor_step_s"] * w["driven_s"] * 60.0));
    }
    const std::string mode = way.name;
    const char* how = way.description;
    std::printf(
        "%s, five weekdays (%s): %.3f s wall (median of %zu), CPU time %.3f s, %g errands done of %g, %.0f s "
        "driven; bare Box2D %.3f us a step, so %.3f s for the driven steps: ratio %.3f\n",
        scenario.c_str(), how, median(wall), wall.size(), median(cpu), w["errands_ok"], w["errands"],
        w["driven_s"], 1e6 * w["anchor_step_s"], w["anchor_step_s"] * w["driven_s"] * 60.0, median(ratio));
    print_figure(scenario + "_" + mode + "_week_wall_s", median(wall), "s");
    print_figure(scenario + "_" + mode + "_week_cpu_s", median(cpu), "s");
    const std::string suffix = way.ratio_suffix + std::string(name == "gdc" ? "_gdc_week" : "");
    print_ratio("week_vs_box2d_steps" + suffix, median(ratio));
  }
}

int run(bool quick, const std::string& out) {
  // One weekday, several times.
  std::vector<double> wall, cpu, step_us, load, sim_per_real, peak, start;
  std::map<std::string, double> day;
  for (int rep = 0; rep < (quick ? 3 : 5); ++rep) {
    day = run_days(1);
    wall.push_back(day["wall_s"]);
    cpu.push_back(day["cpu_s"]);
    step_us.push_back(1e6 * day["wall_s"] / (day["driven_s"] * 60.0));
    load.push_back(day["load_s"]);
    sim_per_real.push_back(day["simulated_s"] / day["wall_s"]);
    peak.push_back(day["peak_kib"] / kKiB);
    start.push_back(day["start_kib"] / kKiB);
  }
  std::printf(
      "office_week, one weekday (07:30 to midnight, %.1f simulated hours): %.3f s wall (median of %zu), "
      "%.0f x real time, loading and building %.3f s, peak %.1f MiB (%.1f MiB at the start), %g errands "
      "done of %g, %g bumps, %g dangers, %g cells remembered\n",
      day["simulated_s"] / kSecondsPerHour, median(wall), wall.size(), median(sim_per_real), median(load),
      median(peak), median(start), day["errands_ok"], day["errands"], day["bumps"], day["dangers"],
      day["cells"]);
  std::printf(
      "  %.0f simulated seconds on errands, stepped at 60 Hz: %.3f us of wall time a step, all included; "
      "CPU time %.3f s\n",
      day["driven_s"], median(step_us), median(cpu));

  // The week the scenario describes.
  std::vector<double> week, week_cpu;
  std::map<std::string, double> w;
  for (int rep = 0; rep < (quick ? 3 : 5); ++rep) {
    w = run_days(5);
    week.push_back(w["wall_s"]);
    week_cpu.push_back(w["cpu_s"]);
  }
  std::printf(
      "office_week, five weekdays: %.3f s wall (median of %zu), CPU time %.3f s, peak %.1f MiB, %g errands "
      "done of %g\n",
      median(week), week.size(), median(week_cpu), w["peak_kib"] / kKiB, w["errands_ok"], w["errands"]);

  // Wall time against the number of weekdays.
  const std::vector<int> counts =
      quick ? std::vector<int>{1, 5, 25} : std::vector<int>{1, 5, 25, 50, 125, 250};
  CsvWriter csv(out + "/weekdays.csv", {"days", "wall_s", "cpu_s", "simulated_h", "seconds_per_day",
                                        "peak_mib", "cells", "errands_ok", "errands"});
  std::vector<double> xs, ys;
  double year = 0.0;
  for (const int n : counts) {
    std::map<std::string, double> r = run_days(n);
    csv.row({static_cast<double>(n), r["wall_s"], r["cpu_s"], r["simulated_s"] / kSecondsPerHour,
             r["wall_s"] / n, r["peak_kib"] / kKiB, r["cells"], r["errands_ok"], r["errands"]});
    std::printf("%4d weekdays: %8.2f s wall, %.3f s a day, peak %.1f MiB, %g cells\n", n, r["wall_s"],
                r["wall_s"] / n, r["peak_kib"] / kKiB, r["cells"]);
    xs.push_back(n);
    ys.push_back(r["wall_s"]);
    if (n == 250) year = r["wall_s"];
  }
  const LineFit fit = fit_line(xs, ys);
  std::printf("linear fit: wall = %.3f s + %.4f s x days (R^2 = %.5f)\n", fit.intercept, fit.slope, fit.r2);

  print_figure("weekday_wall_s", median(wall), "s");
  print_figure("weekday_sim_per_real", median(sim_per_real), "x");
  print_figure("weekday_peak_mib", median(peak), "MiB");
  print_figure("process_start_mib", median(start), "MiB");
  print_figure("weekday_step_us", median(step_us), "us");
  print_figure("week_wall_s", median(week), "s");
  print_figure("week_cpu_s", median(week_cpu), "s");
  week_against_anchor("office", "office_week", quick ? 3 : 5);
  week_against_anchor("gdc", "gdc_week", quick ? 3 : 5);
  models_against_thesis(3);

  print_figure("weekday_fit_s_per_day", fit.slope, "s");
  print_figure("weekday_fit_r2", fit.r2, "");
  if (year > 0.0) {
    print_figure("year_250_days_wall_s", year, "s");
  } else {
    print_figure("year_250_days_extrapolated_s", fit.intercept + 250.0 * fit.slope, "s");
  }
  return 0;
}

}  // namespace
}  // namespace groundhog::bench

int main(int argc, char** argv) {
  if (argc == 7 && std::strcmp(argv[1], "--child-run") == 0) {
    const std::optional<groundhog::conditioning::ModelKind> model =
        groundhog::conditioning::parse_model_name(argv[6]);
    if (!model) return 2;
    return groundhog::bench::child_run(std::atoi(argv[2]), argv[3], groundhog::bench::stepping_named(argv[4]),
                                       std::strcmp(argv[5], "anchor") == 0, *model);
  }
  bool quick = false;
  std::string out = groundhog::bench::source_file("docs/benchmarks");
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--quick") == 0) {
      quick = true;
    } else if (std::strcmp(argv[i], "--out") == 0 && i + 1 < argc) {
      out = argv[++i];
    } else {
      std::fprintf(stderr, "usage: weekday_bench [--quick] [--out DIR]\n");
      return 2;
    }
  }
  return groundhog::bench::run(quick, out);
}
