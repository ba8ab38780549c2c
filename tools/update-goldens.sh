#!/usr/bin/env bash
# Regenerates the golden files the tests compare against: the corridor's memory and updates, and the render
# module's golden V-map. Run it only after a change that is meant to change what the corridor learns or how
# a V-map looks, then read the diff before committing it.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

build="$GROUNDHOG_ROOT/build"
mkdir -p "$build"
groundhog_build "$build" -DGROUNDHOG_BUILD_TESTS=ON >/dev/null
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
"$build/src/app/groundhog" run "$GROUNDHOG_ROOT/scenarios/corridor.yaml" --quiet --out "$out/corridor"
mkdir -p "$GROUNDHOG_ROOT/tests/golden/corridor"
cp "$out/corridor/memory.txt" "$out/corridor/updates.csv" "$GROUNDHOG_ROOT/tests/golden/corridor/"
GROUNDHOG_UPDATE_GOLDENS=1 "$build/tests/render_test" --gtest_filter='*Golden*' >/dev/null
git -C "$GROUNDHOG_ROOT" status --short -- tests/golden
