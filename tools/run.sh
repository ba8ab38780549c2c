#!/usr/bin/env bash
# Installs what is missing, builds Release into build/, and runs the main job.
# Usage: tools/run.sh [options passed to the main job]
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

mkdir -p "$GROUNDHOG_ROOT/build"
groundhog_build "$GROUNDHOG_ROOT/build" >/dev/null
cd "$GROUNDHOG_ROOT"
exec "$GROUNDHOG_ROOT/build/src/app/groundhog" demo "$@"
