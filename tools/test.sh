#!/usr/bin/env bash
# Installs what is missing, builds with warnings as errors, and runs the whole test suite with CTest.
# Usage: tools/test.sh [ctest options]
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

build="$GROUNDHOG_ROOT/build"
mkdir -p "$build"
groundhog_build "$build" -DGROUNDHOG_BUILD_TESTS=ON -DGROUNDHOG_WARNINGS_AS_ERRORS=ON
ctest --test-dir "$build" --output-on-failure -j "$GROUNDHOG_JOBS" "$@"
