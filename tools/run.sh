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
binary="$GROUNDHOG_ROOT/build/src/app/groundhog"
log="$GROUNDHOG_ROOT/build/build.log"
# The build's lines would bury the run's; they go to the log, and a first build says it may take a while.
[[ -x $binary ]] || echo "tools/run.sh: building groundhog (Release) into build/; a first build takes some" \
  "minutes ($GROUNDHOG_JOBS jobs; the log: build/build.log)" >&2
started=$SECONDS
"$GROUNDHOG_ROOT/tools/install-deps.sh" >&2  # what it asks of the user, or installs, is seen
if ! groundhog_configure_and_build "$GROUNDHOG_ROOT/build" >"$log" 2>&1; then
  tail -n 30 "$log" >&2
  echo "tools/run.sh: the build failed; the whole log is build/build.log" >&2
  exit 1
fi
(( SECONDS - started < 30 )) || echo "tools/run.sh: built in $(( SECONDS - started )) s" >&2
exec "$binary" run "$scenario" "$@"
