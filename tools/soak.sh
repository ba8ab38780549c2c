#!/usr/bin/env bash
# The soak: builds groundhog_soak with AddressSanitizer and UndefinedBehaviorSanitizer (in build-sanitize/,
# as tools/test.sh --sanitize) and runs DAYS weekdays of the office week in one process, checking as it goes
# that poses are finite, the robot stays in free space of the map, every V stays within 0..100 and the
# process's memory stays flat after day 2 (tests/reliability/soak_main.cpp).
# Usage: tools/soak.sh [DAYS] [SCENARIO]   (default 20 weekdays: four weeks)
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

days=${1:-20}
scenario=${2:-$GROUNDHOG_ROOT/scenarios/office_week.yaml}
[[ "$days" =~ ^[0-9]+$ && "$days" -ge 1 ]] || { echo "usage: tools/soak.sh [DAYS] [SCENARIO]" >&2; exit 2; }

build="${GROUNDHOG_BUILD_DIR:-$GROUNDHOG_ROOT/build-sanitize}"
mkdir -p "$build"
"$GROUNDHOG_ROOT/tools/install-deps.sh"
cmake -S "$GROUNDHOG_ROOT" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O2 -g" \
  -DGROUNDHOG_SANITIZE=ON -DGROUNDHOG_BUILD_TESTS=ON -DGROUNDHOG_WARNINGS_AS_ERRORS=ON >"$build/configure.log" 2>&1 \
  || { cat "$build/configure.log" >&2; exit 1; }
cmake --build "$build" -j "$GROUNDHOG_JOBS" --target groundhog_soak

# A smaller quarantine than ASan's 256 MB default: freed blocks wait there before reuse, and a quarantine
# still filling up would look like growth in the memory samples. Use after free is still caught for the
# last 32 MB freed.
export ASAN_OPTIONS="${ASAN_OPTIONS:-halt_on_error=1:print_stacktrace=1:detect_leaks=1:quarantine_size_mb=32}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}"
time "$build/tests/groundhog_soak" "$days" "$scenario"
