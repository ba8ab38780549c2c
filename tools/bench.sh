#!/usr/bin/env bash
# Builds the benchmarks (Release) and runs them.
# Usage: tools/bench.sh [--quick] [Google Benchmark options]
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

min_time=0.5
if [[ "${1:-}" == "--quick" ]]; then
  min_time=0.1
  shift
fi
build="$GROUNDHOG_ROOT/build-bench"
mkdir -p "$build"
groundhog_build "$build" -DGROUNDHOG_BUILD_TESTS=OFF -DGROUNDHOG_BUILD_BENCHMARKS=ON >/dev/null
"$build/benchmarks/conditioning_bench" --benchmark_min_time="$min_time" "$@"
"$build/benchmarks/planner_bench" --benchmark_min_time="$min_time" "$@"
