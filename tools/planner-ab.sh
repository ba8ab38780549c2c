#!/usr/bin/env bash
# The planner of the working tree against that of a revision, both in one program (benchmarks/planner_ab.cpp):
# on a machine whose speed moves between processes, the ratio of two runs of planner_bench can move by more
# than a change to the search gains; timed in turn in one process, the two share that speed.
#
# Usage: tools/planner-ab.sh [REV] [--rounds N]
#   REV       the revision to compare with (default HEAD); its src/ and include/ go to build-bench/ab/base/
#   --rounds  rounds of the four grids (default 30)
# Prints, for each grid, both sides' shortest plan and the median of tree / base, then "ratio ab_<grid> X".
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

rev=HEAD
if [[ $# -gt 0 && $1 != --* ]]; then
  rev=$1
  shift
fi
git -C "$GROUNDHOG_ROOT" rev-parse --verify --quiet "$rev^{commit}" >/dev/null \
  || { echo "planner-ab: no revision '$rev' in $GROUNDHOG_ROOT" >&2; exit 2; }

build="$GROUNDHOG_ROOT/build-bench/ab"
base="$build/base"
rm -rf "$base"
mkdir -p "$base"
git -C "$GROUNDHOG_ROOT" archive "$rev" src include | tar -x -C "$base"

"$GROUNDHOG_ROOT/tools/install-deps.sh"
cmake -S "$GROUNDHOG_ROOT" -B "$build" -DCMAKE_BUILD_TYPE=Release -DGROUNDHOG_BUILD_TESTS=OFF \
  -DGROUNDHOG_BUILD_BENCHMARKS=ON "-DGROUNDHOG_AB_BASE=$base" >"$build/configure.log" 2>&1 \
  || { cat "$build/configure.log" >&2; exit 1; }
cmake --build "$build" -j "$GROUNDHOG_JOBS" --target planner_ab
echo "== planner_ab: the working tree against $(git -C "$GROUNDHOG_ROOT" rev-parse --short "$rev")"
"$build/benchmarks/planner_ab" "$@"
