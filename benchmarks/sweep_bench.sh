#!/usr/bin/env bash
# Runs per minute of `groundhog sweep --local` with one and with two processes, and what one run of each
# scenario of the benchmark suite costs (wall time and peak memory, from its summary.json): the figures a
# user sizes a Slurm array with (docs/sweeps.md).
# Usage: benchmarks/sweep_bench.sh GROUNDHOG_BINARY [--quick]
set -euo pipefail
binary=$1
quick=${2:-}
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# Equal runs of the office week, so that two processes keep both cores busy to the end; --quick measures
# the same (about 50 s), as fewer runs would weigh the table written at the end more.
seeds=12
repetitions=2
cat >"$work/sweep.yaml" <<YAML
name: sweep_bench
scenarios: [$root/scenarios/office_week.yaml]
models: [rescorla_wagner]
seeds: {first: 1, count: $seeds}
set: [pictures.vmaps=none, pictures.learning_curve=false]
YAML

seconds_of() {
  local start end
  start=$(date +%s.%N)
  "$binary" sweep "$work/sweep.yaml" --local --quiet "$@" >/dev/null
  end=$(date +%s.%N)
  awk -v a="$start" -v b="$end" 'BEGIN { printf "%.3f", b - a }'
}

# Interleaved, a fresh folder each time: the whole command, aggregation included.
j1=()
j2=()
for ((r = 0; r < repetitions; ++r)); do
  j1+=("$(seconds_of -j 1 --out "$work/j1-$r")")
  j2+=("$(seconds_of -j 2 --out "$work/j2-$r")")
done
smallest() { printf '%s\n' "$@" | sort -g | head -1; }
t1=$(smallest "${j1[@]}")
t2=$(smallest "${j2[@]}")
echo "sweep of $seeds office_week runs (5 weekdays each): -j 1 ${j1[*]} s, -j 2 ${j2[*]} s (best of $repetitions)"
awk -v n="$seeds" -v t1="$t1" -v t2="$t2" 'BEGIN {
  printf "figure sweep_runs_per_minute_j1 %.1f runs/min\n", 60 * n / t1
  printf "figure sweep_runs_per_minute_j2 %.1f runs/min\n", 60 * n / t2
  printf "ratio sweep_j2_vs_j1 %.3f\n", t1 / t2
}'

[[ "$quick" == --quick ]] && exit 0
# One run of each suite scenario as the suite runs it (the first seed, the thesis's rule), one at a time.
cat >"$work/suite_cost.yaml" <<YAML
name: suite_cost
scenarios:
  - $root/scenarios/bench/office_change.yaml
  - $root/scenarios/bench/corridor_people.yaml
  - file: $root/scenarios/gdc_week.yaml
    set: [run.days=15, pictures.vmaps=none]
  - $root/scenarios/bench/unseen_room.yaml
models: [rescorla_wagner]
seeds: [1]
set: [pictures.learning_curve=false]
YAML
"$binary" sweep "$work/suite_cost.yaml" --local -j 1 --quiet --out "$work/cost" >/dev/null
tail -n +2 "$work/cost/manifest.csv" | while IFS=, read -r _ scenario _ _ folder _; do
  summary="$work/cost/$folder/summary.json"
  wall=$(grep -o '"wall_time_s": [0-9.e+-]*' "$summary" | cut -d' ' -f2)
  peak=$(grep -o '"peak_memory_mib": [0-9.e+-]*' "$summary" | cut -d' ' -f2)
  days=$(grep -o '"days": [0-9]*' "$summary" | cut -d' ' -f2)
  printf 'figure run_cost_%s %.2f s (%d weekdays)\n' "$scenario" "$wall" "$days"
  printf 'figure run_peak_memory_%s %.1f MiB\n' "$scenario" "$peak"
done
