#!/usr/bin/env bash
# Installs what is missing, builds with warnings as errors, and runs the whole test suite with CTest.
# Usage: tools/test.sh [--sanitize] [ctest options]
#   --sanitize  builds into build-sanitize/ with AddressSanitizer and UndefinedBehaviorSanitizer
#               (RelWithDebInfo, so that reports have lines) and runs the suite there.
# GROUNDHOG_BUILD_DIR picks another build folder.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

sanitize=0
if [[ "${1:-}" == "--sanitize" ]]; then
  sanitize=1
  shift
fi

options=(-DGROUNDHOG_BUILD_TESTS=ON -DGROUNDHOG_WARNINGS_AS_ERRORS=ON)
exclude=()
if [[ $sanitize == 1 ]]; then
  build="${GROUNDHOG_BUILD_DIR:-$GROUNDHOG_ROOT/build-sanitize}"
  # RelWithDebInfo without NDEBUG: assertions are bugs the sanitizer run should catch too.
  options+=(-DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O2 -g" -DGROUNDHOG_SANITIZE=ON)
  # The first error stops the test with a stack trace; leaks are errors too.
  export ASAN_OPTIONS="${ASAN_OPTIONS:-halt_on_error=1:print_stacktrace=1:detect_leaks=1:strict_string_checks=1:check_initialization_order=1}"
  export UBSAN_OPTIONS="${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}"
  # Left out, and why: cmake_consumer installs the libraries and links a plain consumer project against
  # them, and instrumented static libraries need the sanitizer runtime the consumer does not link; it tests
  # the package, not the code, and the normal run covers it. The regression runs whole scenarios for what
  # they show, which the normal run checks; under the sanitizers the unit and reliability suites (soaks,
  # crashes, bad input) exercise the same code in a fraction of the time. The comparisons run whole
  # scenarios too, many of them, and the Slurm test runs whole sweeps through daemons of its own; the
  # browser test checks a page's script, which the sanitizers do not see.
  exclude=(-LE '^(install|regression|compare|slurm|browser)$')
else
  build="${GROUNDHOG_BUILD_DIR:-$GROUNDHOG_ROOT/build}"
  # install-deps.sh adds Slurm and munge for the slurm test, pybind11, numpy, pytest and matplotlib for the
  # Python module, its tests and examples, Chromium for the browser test. The sanitizer build leaves the
  # module out: an instrumented extension does not load into an uninstrumented interpreter.
  export GROUNDHOG_WITH_SLURM=1 GROUNDHOG_WITH_PYTHON=1 GROUNDHOG_WITH_BROWSER=1
  options+=(-DGROUNDHOG_BUILD_PYTHON=ON)
fi

mkdir -p "$build"
groundhog_build "$build" "${options[@]}"
ctest --test-dir "$build" --output-on-failure -j "$GROUNDHOG_JOBS" "${exclude[@]}" "$@"
