#include <chrono>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include <CLI/CLI.hpp>

#include <groundhog/core/config_problem.h>
#include <groundhog/core/input_error.h>
#include <groundhog/core/version.h>
#include <groundhog/io/text_format.h>
#include <groundhog/scenario/scenario.h>

#include "compare_command.h"
#include "export_command.h"
#include "map_report.h"
#include "render_command.h"
#include "run_command.h"
#include "sweep_command.h"
#include "trace_command.h"

namespace {

// Exit codes: 0 done, 2 bad input (usage, scenario, memory file), 1 anything else.
constexpr int kExitFailure = 1;
constexpr int kExitBadInput = 2;

// Checks every file, reporting each problem; exit 2 if any file is bad.
int validate_scenarios(const std::vector<std::string>& files) {
  int bad = 0;
  for (const std::string& file : files) {
    try {
      const auto start = std::chrono::steady_clock::now();
      const groundhog::scenario::Scenario s = groundhog::scenario::load_scenario(file);
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      std::printf("%s: ok (%s: %d weekday%s, grid %d x %d cells of %.2f m; read in %.2f s)\n", file.c_str(),
                  s.name.c_str(), s.run.days, s.run.days == 1 ? "" : "s", s.run.grid.cols(),
                  s.run.grid.rows(), s.run.grid.cell_size(), seconds);
      if (s.run.sim.world.map) std::printf("  %s\n", groundhog::app::describe_map(s.run.sim.world).c_str());
    } catch (const groundhog::InputError& e) {
      std::fprintf(stderr, "groundhog: error: %s\n", e.what());
      ++bad;
    }
  }
  return bad == 0 ? 0 : kExitBadInput;
}

// A seed: a whole number from 0 to a scenario's largest `seed`, with no sign (a negative one would wrap round
// to a huge one).
std::optional<std::uint64_t> parse_seed(const std::string& text) {
  const std::optional<std::uint64_t> seed = groundhog::io::parse_number<std::uint64_t>(text);
  return seed && *seed <= static_cast<std::uint64_t>(groundhog::scenario::kMaxSeed) ? seed : std::nullopt;
}

// A number of type T from lo to hi, checked before CLI11 converts it, so that the message says what is wrong.
template <typename T>
CLI::Validator number_in(T lo, T hi) {
  const std::string kind = std::is_integral_v<T> ? "whole number" : "number";
  const auto text_of = [](T v) {
    if constexpr (std::is_integral_v<T>)
      return std::to_string(v);
    else
      return groundhog::shortest_text(v);
  };
  const std::string lo_text = text_of(lo);
  const std::string hi_text = text_of(hi);
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        const std::optional<T> value = groundhog::io::parse_number<T>(text);
        if (!value || !(*value >= lo) || !(*value <= hi))
          return "must be a " + kind + " from " + lo_text + " to " + hi_text + ", not '" + text + "'";
        return {};
      },
      (std::is_integral_v<T> ? "INT" : "NUMBER") + std::string(" in [") + lo_text + " - " + hi_text + "]");
}
CLI::Validator whole_in(long long lo, long long hi) { return number_in(lo, hi); }

// The first argument when it names no command (and is no option): CLI11 would only say that one is needed.
std::optional<std::string> unknown_command(const CLI::App& app, int argc, char** argv) {
  if (argc < 2 || argv[1][0] == '-') return std::nullopt;
  const std::string word = argv[1];
  std::string names;
  for (const CLI::App* command : app.get_subcommands({})) {
    if (command->get_name() == word) return std::nullopt;
    names += (names.empty() ? "" : ", ") + command->get_name();
  }
  return "no command '" + word + "'; the commands are " + names + " (groundhog --help)";
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"groundhog: a mobile robot that learns by classical conditioning where and when it gets hurt"};
  app.set_version_flag("--version", std::string("groundhog ") + groundhog::kVersion);
  app.require_subcommand(1);

  groundhog::app::RunOptions run_options;
  CLI::App* run = app.add_subcommand("run", "Run a scenario's weekdays and write the outputs");
  run->add_option("SCENARIO", run_options.scenario, "Scenario file (YAML)")->required();
  run->add_option("--out", run_options.out, "Output folder (default out/<scenario name>)");
  run->add_option("--days", run_options.days, "Simulated weekdays (overrides run.days)")
      ->check(whole_in(1, 100000));
  std::string seed;
  run->add_option("--seed", seed, "Seed of every random generator (overrides seed)");
  run->add_option("--memory-in", run_options.memory_in, "Continue from a saved memory");
  run->add_option("--memory-out", run_options.memory_out, "Also save the learned memory here");
  run->add_option("--set", run_options.set, "Override a scenario key: KEY=VALUE, KEY a dotted path");
  run->add_option("--baseline", run_options.baseline,
                  "A baseline run's days.csv, drawn with this run's in days.png");
  run->add_flag("--quiet", run_options.quiet, "No progress line and no summary");

  groundhog::app::RenderOptions render_options;
  CLI::App* render = app.add_subcommand("render", "Draw V-maps of a saved memory, without running anything");
  CLI::Option* memory_file = render->add_option("MEMORY", render_options.memory,
                                                "A memory file (memory.txt of a run, or --memory-out)");
  CLI::Option* memory_scenario =
      render->add_option("--scenario", render_options.scenario, "The scenario the memory was learned in");
  CLI::Option* preview = render->add_option("--preview", render_options.preview,
                                            "Draw this scenario's world, places, calendar objects and "
                                            "hazards before anything runs, into --out FILE.png");
  preview->excludes(memory_file)->excludes(memory_scenario);
  render->add_option("--out", render_options.out, "Output folder (with --preview: the picture's file)")
      ->required();
  render
      ->add_option("--hour", render_options.hours,
                   "An hour to draw, 0..23 (repeatable; default: every hour with V)")
      ->check(whole_in(0, 23));
  render->add_option("--pixels-per-metre", render_options.pixels_per_metre, "Scale (default: fit the map)")
      ->check(number_in(0.0, 1000.0));

  std::vector<std::string> validate_files;
  groundhog::app::CompareOptions compare_options;
  CLI::App* compare = app.add_subcommand(
      "compare", "Run every scenario x model x seed of a comparison file and tabulate them");
  compare->add_option("COMPARE", compare_options.file, "Comparison file (YAML, docs/evaluation.md)")
      ->required();
  compare->add_option("--out", compare_options.out, "Output folder (default out/<comparison name>)");
  compare->add_option("-j,--jobs", compare_options.jobs, "Runs at once (default: one per hardware thread)")
      ->check(whole_in(1, 1024));
  compare->add_flag("--quiet", compare_options.quiet, "No progress lines and no summary");
  compare->add_flag("--dry-run", compare_options.dry_run,
                    "Check the file and every run's scenario, print the runs, run nothing");

  groundhog::app::SweepOptions sweep_options;
  CLI::App* sweep = app.add_subcommand(
      "sweep", "Expand a sweep file into runs; run one (--task), all (--local) or emit a Slurm job array");
  sweep->add_option("SWEEP", sweep_options.file, "Sweep or comparison file (YAML, docs/sweeps.md)")
      ->required();
  sweep->add_option("--out", sweep_options.out, "Output folder (default out/<sweep name>)");
  CLI::Option* task = sweep
                          ->add_option("--task", sweep_options.task,
                                       "Run the manifest's row I (default: SLURM_ARRAY_TASK_ID when set)")
                          ->check(whole_in(0, 100'000'000));
  CLI::Option* local = sweep->add_flag("--local", sweep_options.local, "Run every row on this machine");
  sweep
      ->add_option("-j,--jobs", sweep_options.jobs,
                   "With --local: runs at once (default: one per hardware thread)")
      ->check(whole_in(1, 1024))
      ->needs(local);
  CLI::Option* emit = sweep->add_option("--emit", sweep_options.emit, "Write a job array's scripts: slurm")
                          ->check(CLI::IsMember({"slurm"}));
  CLI::Option* missing = sweep->add_flag("--missing", sweep_options.missing,
                                         "Print the unfinished rows as sbatch --array takes them");
  CLI::Option* dry_run = sweep->add_flag("--dry-run", sweep_options.dry_run,
                                         "Check everything, print manifest.csv, write nothing");
  sweep->add_flag("--quiet", sweep_options.quiet, "No progress lines and no summary");
  task->excludes(local, emit, missing, dry_run);
  local->excludes(emit, missing, dry_run);
  emit->excludes(missing, dry_run);
  missing->excludes(dry_run);

  groundhog::app::AggregateOptions aggregate_options;
  CLI::App* aggregate = app.add_subcommand(
      "aggregate", "Tabulate and plot a sweep's or comparison's folder of runs; say which rows are missing");
  aggregate->add_option("DIR", aggregate_options.folder, "The sweep's output folder (holding manifest.csv)")
      ->required()
      ->check(CLI::ExistingDirectory);
  aggregate->add_flag("--quiet", aggregate_options.quiet, "No summary line");

  groundhog::app::ExportOptions export_options;
  CLI::App* export_ = app.add_subcommand(
      "export", "Write a memory's V-maps for another navigation stack: nav2 costmap filter masks per hour");
  export_->add_option("MEMORY", export_options.memory, "A memory file (memory.txt of a run, or --memory-out)")
      ->required();
  export_
      ->add_option("--scenario", export_options.scenario,
                   "The scenario it was learned in (its map, its grid)")
      ->required();
  export_
      ->add_option("--format", export_options.format,
                   "nav2: map_server masks for KeepoutFilter and SpeedFilter")
      ->check(CLI::IsMember({"nav2"}));
  export_->add_option("--out", export_options.out, "Output folder")->required();
  export_->add_option("--hour", export_options.hours, "An hour of the day to export (default: all 24)")
      ->check(whole_in(0, 23));
  export_->add_option("--weekday", export_options.weekday,
                      "With a memory keyed by weekday: that weekday alone");
  export_
      ->add_option("--day", export_options.day,
                   "The calendar day (1-based) whose maps a time-dependent model gives (default 1)")
      ->check(whole_in(1, 200000));
  export_->add_option("--ceiling", export_options.ceiling,
                      "V at and above this is lethal in the mask (default 100)");

  groundhog::app::TraceOptions trace_options;
  CLI::App* trace =
      app.add_subcommand("trace", "Draw one cell's V after every update of a run, a line per hour layer");
  trace->add_option("OUT", trace_options.run, "A run's output folder (holding updates.csv)")->required();
  trace->add_option("--cell", trace_options.cell, "X,Y: the cell, as updates.csv's cell_x, cell_y")
      ->required();
  trace->add_option("--hour", trace_options.hour, "That hour's layer alone")->check(whole_in(0, 23));
  trace->add_option("--out", trace_options.out, "Where trace_cell_X_Y.csv and .png go (default: OUT)");

  CLI::App* validate = app.add_subcommand("validate", "Check scenario files without running them");
  validate->add_option("SCENARIO", validate_files, "Scenario files")->required();

  if (const std::optional<std::string> problem = unknown_command(app, argc, argv)) {
    std::fprintf(stderr, "groundhog: error: %s\n", problem->c_str());
    return kExitBadInput;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
    std::fprintf(stderr, "groundhog: error: %s (groundhog %s--help)\n", e.what(),
                 argc >= 2 && argv[1][0] != '-' ? (std::string(argv[1]) + " ").c_str() : "");
    return kExitBadInput;
  }

  try {
    if (*run && !seed.empty()) {
      run_options.seed = parse_seed(seed);
      if (!run_options.seed) {
        throw groundhog::InputError("--seed " + seed + ": must be a whole number from 0 to " +
                                    std::to_string(groundhog::scenario::kMaxSeed));
      }
    }
    if (*run) return groundhog::app::run_scenario(run_options);
    if (*validate) return validate_scenarios(validate_files);
    if (*render && !render_options.preview.empty()) return groundhog::app::render_preview(render_options);
    if (*render && (render_options.memory.empty() || render_options.scenario.empty()))
      throw groundhog::InputError("render: give MEMORY and --scenario, or --preview SCENARIO");
    if (*render) return groundhog::app::render_memory(render_options);
    if (*compare) return groundhog::app::run_comparison(compare_options);
    if (*sweep) return groundhog::app::run_sweep(sweep_options);
    if (*export_) return groundhog::app::export_memory(export_options);
    if (*trace) return groundhog::app::trace_cell(trace_options);
    if (*aggregate) return groundhog::app::run_aggregate(aggregate_options);
  } catch (const groundhog::InputError& e) {
    std::fprintf(stderr, "groundhog: error: %s\n", e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "groundhog: error: %s\n", e.what());
    return kExitFailure;
  }
  return kExitFailure;
}
