#!/usr/bin/env bash
# Installs what is missing, builds Release into build/, and runs a scenario (office_week by default).
# Usage: tools/run.sh [SCENARIO] [groundhog run options, e.g. --days 2 --set learning.model=none]
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

scenario="$GROUNDHOG_ROOT/scenarios/office_week.yaml"
if [[ $# -gt 0 && "$1" != -* ]]; then
  scenario=$1
  shift
fi
mkdir -p "$GROUNDHOG_ROOT/build"
groundhog_build "$GROUNDHOG_ROOT/build" >/dev/null
exec "$GROUNDHOG_ROOT/build/src/app/groundhog" run "$scenario" "$@"
