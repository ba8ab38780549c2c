#!/usr/bin/env bash
# The label `slurm`: a sweep emitted for Slurm and run by a one-node cluster on this machine gives the table
# a local sweep gives, byte for byte; a task cancelled mid-run (scancel) keeps an interrupted summary, and
# submitting again runs that row and nothing else.
# Usage: slurm_test.sh GROUNDHOG_BINARY SOURCE_DIR
# Exit 77 (skipped) when Slurm is missing or the cluster cannot start, unless CI=true: then it fails.
set -euo pipefail
binary=$(realpath "$1")
root=$(cd "$2" && pwd)

say() { echo "slurm test: $*" >&2; }
fail() {
  say "FAILED: $*"
  exit 1
}
cannot() {
  [[ "${CI:-}" == true ]] && fail "$* (CI=true: not skipped)"
  say "SKIPPED: $*"
  exit 77
}

for tool in munged slurmctld slurmd sbatch squeue scancel sinfo; do
  command -v "$tool" >/dev/null || cannot "'$tool' is not installed (Debian: slurm-wlm and munge; tools/test.sh installs them)"
done
scratch=$(mktemp -d "${TMPDIR:-/tmp}/groundhog-slurm.XXXXXX")
# munged wants every folder above its socket open to all (execute permission).
chmod 0711 "$scratch"
# shellcheck source=cluster.sh
source "$root/tests/slurm/cluster.sh"
cleanup() {
  cluster_stop
  rm -rf "$scratch"
}
trap cleanup EXIT
cluster_start "$scratch/cluster" || cannot "the one-node cluster did not start (the reason is above)"

# Six rows: two models, three seeds, ten weekdays of the office (a few seconds a run, time to cancel one).
cat >"$scratch/sweep.yaml" <<YAML
name: slurm_check
scenarios: [$root/scenarios/office_week.yaml]
models: [rescorla_wagner, decay]
seeds: [1, 2, 3]
set: [run.days=10, pictures.vmaps=none, pictures.learning_curve=false]
slurm:
  limit: 2
  sbatch: [--partition=debug]
YAML
sweep=(sweep "$scratch/sweep.yaml")
"$binary" "${sweep[@]}" --local -j 2 --quiet --out "$scratch/local" || fail "the local sweep failed"
# A folder whose name sbatch would split, cut at its #, or read as a pattern: the scripts must escape it.
out="$scratch/cluster run #1 100%"
"$binary" "${sweep[@]}" --emit slurm --out "$out" || fail "--emit slurm failed"
grep -q '^#SBATCH --partition=debug$' "$out/slurm/sweep.sbatch" || fail "the sweep file's own #SBATCH line is missing"

# The folder of a manifest row.
folder_of() { awk -F, -v row="$1" 'NR == row + 2 { print $5 }' "$out/manifest.csv"; }
last=5
stopped="$out/$(folder_of $last)"
[[ -n "$(folder_of $last)" ]] || fail "manifest.csv has no row $last"

array=$("$out/slurm/submit.sh") || fail "submit.sh failed"
say "submitted job array $array"
# Cancel the last row once its run has begun simulating (its staging folder exists once it catches signals).
deadline=$((SECONDS + 300))
until compgen -G "$(dirname "$stopped")/.$(basename "$stopped").staging.*" >/dev/null; do
  ((SECONDS < deadline)) || fail "row $last never started: $(squeue 2>&1)"
  sleep 0.05
done
scancel "${array}_${last}"
say "cancelled row $last mid-run"
# The other tasks finish; the aggregation, which waits for them all to succeed, can never run.
deadline=$((SECONDS + 300))
while [[ -n "$(squeue -h -j "$array" -o %i 2>/dev/null)" ]]; do
  ((SECONDS < deadline)) || fail "the array did not end: $(squeue 2>&1)"
  sleep 0.5
done
# slurmctld tells a dependency that can never be met at its next look at the queue.
deadline=$((SECONDS + 60))
until [[ "$(squeue -h -o '%r' 2>/dev/null | head -1)" == DependencyNeverSatisfied ]]; do
  ((SECONDS < deadline)) || fail "the aggregation job should wait forever: $(squeue -o '%i %T %r' 2>&1)"
  sleep 0.5
done
scancel --user="$(id -un)"
cluster_wait_idle 60 || fail "the queue did not empty"
grep -q '"interrupted": true' "$stopped/summary.json" || fail "the cancelled row has no interrupted summary"
[[ "$("$binary" "${sweep[@]}" --out "$out" --missing)" == "$last" ]] || fail "--missing does not give row $last alone"

# Submit again: only the cancelled row runs, then the aggregation.
declare -A before
for ((row = 0; row < last; ++row)); do before[$row]=$(stat -c %y "$out/$(folder_of $row)/summary.json"); done
resubmitted=$("$out/slurm/submit.sh" 2>"$scratch/submit.err") || fail "submit.sh failed again"
grep -q "submitted rows $last as job" "$scratch/submit.err" || fail "the second submission was: $(cat "$scratch/submit.err")"
cluster_wait_idle 300 || fail "the second submission did not end"
for ((row = 0; row < last; ++row)); do
  [[ "$(stat -c %y "$out/$(folder_of $row)/summary.json")" == "${before[$row]}" ]] || fail "row $row ran again"
done
grep -q '"interrupted": false' "$stopped/summary.json" || fail "row $last did not finish on resubmission"
[[ -s "$out/logs/slurm-${resubmitted}_${last}.out" ]] || fail "no Slurm output of the resubmitted task"

# Slurm's outputs are those of the local sweep: the table and the runs' files.
for file in table.csv table.md compare.csv; do
  [[ -f "$out/$file" ]] || fail "the aggregation job wrote no $file"
  cmp "$scratch/local/$file" "$out/$file" || fail "$file differs from the local sweep's"
done
for ((row = 0; row <= last; ++row)); do
  for file in updates.csv events.csv days.csv errands.csv memory.txt evaluation.csv harms.csv; do
    cmp "$scratch/local/$(folder_of $row)/$file" "$out/$(folder_of $row)/$file" || fail "row $row: $file differs"
  done
done
# With every row finished, submitting again aggregates and runs nothing.
rm "$out/table.csv"
"$out/slurm/submit.sh" 2>"$scratch/submit.err" >/dev/null || fail "submit.sh failed a third time"
grep -q "every run is finished; aggregating" "$scratch/submit.err" || fail "the third submission was: $(cat "$scratch/submit.err")"
cluster_wait_idle 120 || fail "the aggregation alone did not end"
cmp "$scratch/local/table.csv" "$out/table.csv" || fail "the aggregation alone wrote another table.csv"
for ((row = 0; row < last; ++row)); do
  [[ "$(stat -c %y "$out/$(folder_of $row)/summary.json")" == "${before[$row]}" ]] || fail "row $row ran a third time"
done
say "passed: 6 tasks under Slurm gave the local table byte for byte; the cancelled row alone ran again"
