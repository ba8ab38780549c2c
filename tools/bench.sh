#!/usr/bin/env bash
# Builds the benchmarks (Release, tests off, in build-bench/) and runs them all: the conditioning tick, the
# planner against Boost.Graph, the simulator against bare Box2D, whole weekdays, the scaling runs with
# their CSV files and plots, sweeps of runs with one and two processes, and a run from Python against the
# command-line tool's. Ends with a summary: the machine, the figures ("figure NAME VALUE UNIT"), then the
# ratio lines ("ratio NAME VALUE"), last.
#
# Usage: tools/bench.sh [--quick] [--out DIR] [Google Benchmark options]
#   --quick  fewer and shorter runs (under 5 minutes on 2 cores, the build included); its CSV files and
#            plots go to build-bench/quick/ so that the full run's in docs/benchmarks/ stay as they are
#   --out    where the CSV files and plots go (default: docs/benchmarks/, or build-bench/quick/ with --quick)
#   --plots  only draw the plots again from the CSV files already there (after building bench_plot)
# Google Benchmark options (--benchmark_filter=...) go to the three Google Benchmark programs.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

quick=0
plots_only=0
out=""
while [[ $# -gt 0 ]]; do
  case "$1" in
    --quick) quick=1; shift ;;
    --plots) plots_only=1; shift ;;
    --out) out=$2; shift 2 ;;
    *) break ;;
  esac
done
build="$GROUNDHOG_ROOT/build-bench"
if [[ -z "$out" ]]; then
  if [[ $quick == 1 ]]; then out="$build/quick"; else out="$GROUNDHOG_ROOT/docs/benchmarks"; fi
fi
mkdir -p "$build" "$out"
out=$(cd "$out" && pwd)
logs="$build/logs"

# The benchmark programs, what they link, the command-line tool and the Python module (for the sweep's
# and Python's figures); not the tests.
GROUNDHOG_WITH_PYTHON=1 "$GROUNDHOG_ROOT/tools/install-deps.sh"
build_start=$SECONDS
cmake -S "$GROUNDHOG_ROOT" -B "$build" -DCMAKE_BUILD_TYPE=Release -DGROUNDHOG_BUILD_TESTS=OFF \
  -DGROUNDHOG_BUILD_BENCHMARKS=ON -DGROUNDHOG_BUILD_PYTHON=ON >"$build/configure.log" 2>&1 || { cat "$build/configure.log" >&2; exit 1; }
cmake --build "$build" -j "$GROUNDHOG_JOBS" --target groundhog_benchmarks groundhog groundhog_python
build_seconds=$((SECONDS - build_start))
bin="$build/benchmarks"

plot() {
  "$bin/bench_plot" "$@" || failed+=("plot")
}
# Draws the plots of the CSV files in $out.
plot_all() {
  if [[ -f "$out/weekdays.csv" ]]; then
    plot --csv "$out/weekdays.csv" --out "$out/weekdays.png" --x days \
      --series "wall_s=office_week, wall time;cpu_s=office_week, CPU time" --fit \
      --title "Time against simulated weekdays (office_week)" --xlabel "simulated weekdays" \
      --ylabel "time [s]" --hline "180=goal for 250 weekdays: 3 minutes"
  fi
  if [[ -f "$out/crowd_scaling.csv" ]]; then
    plot --csv "$out/crowd_scaling.csv" --out "$out/crowd_scaling.png" --x people_mean \
      --series "full_cpu_s_per_h=full step (DriveLoop), CPU time;box2d_cpu_s_per_h=bare Box2D with World's bodies, CPU time;box2d_all_cpu_s_per_h=bare Box2D with a body for every person, CPU time;full_s_per_h=full step, wall time" \
      --title "Cost against crowd size (40 m x 40 m floor, robot driving)" --xlabel "people present (mean)" \
      --ylabel "seconds per simulated hour"
  fi
  if [[ -f "$out/map_scaling.csv" ]]; then
    plot --csv "$out/map_scaling.csv" --out "$out/map_scaling.png" --x side_m --logx --logy \
      --series "full_cpu_s_per_h=full step, per simulated hour (CPU time);box2d_cpu_s_per_h=bare Box2D, per simulated hour (CPU time);setup_s=building world and planner, once (wall time)" \
      --title "Cost against map size (generated buildings, robot driving)" --xlabel "map side [m] (square map)" \
      --ylabel "seconds"
  fi
  if [[ -f "$out/map_memory.csv" ]]; then
    # The goal's line names the largest map's peak with world.lazy_map_fixtures, from the same run's CSV.
    local goal_mib=32 lazy=""
    local goal="$goal_mib=goal at 1 km: $goal_mib MiB"
    if [[ -f "$out/map_memory_lazy.csv" ]]; then
      lazy=$(awk -F, 'NR == 2 { printf "%.1f", $2 }' "$out/map_memory_lazy.csv")
    fi
    if [[ -n $lazy ]]; then
      goal+=" ($(awk -v p="$lazy" -v g="$goal_mib" 'BEGIN { print (p <= g ? "met" : "not met") }') with world.lazy_map_fixtures: $lazy)"
    fi
    plot --csv "$out/map_memory.csv" --out "$out/map_memory.png" --x side_m --logx --logy \
      --series "runner_peak_mib=peak of a WeekdayRunner run (VmHWM);peak_before_planner_mib=peak before the planner is built;planner_grid_mib=planner as built (bit planes, 0.1 m cells);planner_used_mib=planner after one errand's plan;simulation_mib=Simulation (Box2D world);memory_mib=memory, every hour layer in use;start_mib=program and libraries at start" \
      --title "Memory against map size" --xlabel "map side [m] (square map)" --ylabel "MiB" \
      --hline "$goal"
  fi
}

failed=()
if [[ $plots_only == 1 ]]; then
  plot_all
  [[ ${#failed[@]} -eq 0 ]] || exit 1
  exit 0
fi
rm -rf "$logs"
mkdir -p "$logs"

min_time=0.5
mode=()
if [[ $quick == 1 ]]; then
  min_time=0.1
  mode=(--quick)
fi

# run NAME COMMAND...: runs one program, its output on the terminal and in $logs/NAME.log.
run() {
  local name=$1 start=$SECONDS
  shift
  echo "== $name"
  if ! "$@" 2>&1 | tee "$logs/$name.log"; then
    failed+=("$name")
    echo "bench.sh: $name failed, see $logs/$name.log" >&2
  fi
  echo "== $name: $((SECONDS - start)) s"
}

run conditioning "$bin/conditioning_bench" --benchmark_min_time="$min_time" "$@"
run planner "$bin/planner_bench" --benchmark_min_time="$min_time" "$@"
run sim "$bin/sim_bench" "${mode[@]}" --benchmark_min_time="$min_time" "$@"
run weekdays "$bin/weekday_bench" "${mode[@]}" --out "$out"
run scaling "$bin/scaling_bench" "${mode[@]}" --out "$out"
run sweep "$GROUNDHOG_ROOT/benchmarks/sweep_bench.sh" "$build/src/app/groundhog" "${mode[@]}"
run python env PYTHONPATH="$build/python" /usr/bin/python3 "$GROUNDHOG_ROOT/benchmarks/python_bench.py" \
  "$build/src/app/groundhog" "${mode[@]}"

plot_all

echo
echo "== summary ($([[ $quick == 1 ]] && echo quick || echo full) run, ${SECONDS} s of which ${build_seconds} s building;" \
  "CSV and plots in $out)"
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2- | sed 's/^ *//')," \
  "load average $(cut -d' ' -f1-3 /proc/loadavg)"
# The logs without the colours Google Benchmark may print.
summary_lines() { sed 's/\x1b\[[0-9;]*m//g' "$logs"/*.log | grep -a "^$1 " || true; }
summary_lines figure
# The ratio lines, the headline ones first (docs/benchmarks.md has their goals).
ratios=$(summary_lines ratio)
headline=(sim_vs_box2d sim_vs_box2d_lunch sim_vs_box2d_gdc_week week_vs_box2d_steps astar_vs_boost replan_vs_fresh
  memory_weekday_vs_hour sweep_j2_vs_j1 python_vs_cli)
for name in "${headline[@]}"; do
  grep "^ratio $name " <<<"$ratios" || echo "ratio $name missing"
done
grep -v -E "^ratio ($(IFS='|'; echo "${headline[*]}")) " <<<"$ratios" || true
if [[ ${#failed[@]} -gt 0 ]]; then
  echo "bench.sh: failed: ${failed[*]}" >&2
  exit 1
fi
