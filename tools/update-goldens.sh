#!/usr/bin/env bash
# Regenerates the golden files the tests compare against, on purpose only: the corridor's memory and updates,
# and the render module's golden V-map.
# Usage: tools/update-goldens.sh [--accept]
#   Builds, runs the regression tests that check what the outputs mean (everything but the byte-for-byte
#   comparisons) and refuses to go on when one fails. Then it makes the new goldens in a scratch folder and
#   prints what would change: rows of updates.csv added, removed and changed, cells of the memory, and
#   whether the picture left its golden's tolerance. Only with --accept does it write them into
#   tests/golden/; read the diff before committing.
# It refuses to run under CI=true: CI compares with the goldens, it never makes them.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

accept=0
case "${1:-}" in
  --accept) accept=1 ;;
  "") ;;
  *)
    echo "usage: tools/update-goldens.sh [--accept]" >&2
    exit 2
    ;;
esac
if [[ "${CI:-}" == "true" ]]; then
  echo "update-goldens: refusing under CI=true; goldens change only on purpose, by a person" >&2
  exit 2
fi

build="$GROUNDHOG_ROOT/build"
golden="$GROUNDHOG_ROOT/tests/golden"
mkdir -p "$build"
groundhog_build "$build" -DGROUNDHOG_BUILD_TESTS=ON >/dev/null

echo "== the regression's checks of meaning" >&2
if ! ctest --test-dir "$build" -L regression -E 'MatchesTheGoldens' -j "$GROUNDHOG_JOBS" --output-on-failure \
  >"$build/update-goldens.log" 2>&1; then
  tail -n 40 "$build/update-goldens.log" >&2
  echo "update-goldens: the regression fails (above; all of it in $build/update-goldens.log):" \
    "fix the change before touching the goldens" >&2
  exit 1
fi

out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
"$build/src/app/groundhog" run "$GROUNDHOG_ROOT/scenarios/corridor.yaml" --quiet --out "$out/corridor"
mkdir -p "$out/render"
# The test writes its picture to the scratch folder and says whether it is within the golden's tolerance.
picture_matches=1
GROUNDHOG_GOLDEN_OUT="$out/render" "$build/tests/render_test" --gtest_filter='VMap.MatchesGolden' \
  >/dev/null 2>&1 || picture_matches=0

# Rows keyed by when, what and where (the n-th such row, should two be alike); the rest is the value.
diff_rows() {
  awk -F, -v OFS=, '
    FNR == 1 { next }
    { key = $1 FS $3 FS $5 FS $6 FS $7 FS $8 FS $16; n = ++seen[FILENAME, key]; key = key FS n
      if (FILENAME == ARGV[1]) old[key] = $0; else new[key] = $0 }
    END {
      for (k in new) if (!(k in old)) added++; else if (old[k] != new[k]) changed++
      for (k in old) if (!(k in new)) removed++
      printf "updates.csv: %d rows added, %d removed, %d changed\n", added, removed, changed
    }' "$1" "$2"
}
# Cells of the memory: "cell X Y V ..." lines, each in its "layer ..." section.
diff_cells() {
  awk '
    FNR == 1 { layer = "" }
    $1 == "layer" { layer = $0 }
    $1 == "cell" { key = layer " " $2 " " $3; if (FILENAME == ARGV[1]) old[key] = $0; else new[key] = $0 }
    END {
      for (k in new) if (!(k in old)) added++; else if (old[k] != new[k]) changed++
      for (k in old) if (!(k in new)) removed++
      printf "memory.txt: %d cells added, %d removed, %d changed\n", added, removed, changed
    }' "$1" "$2"
}

changes=0
for file in updates.csv memory.txt; do
  if ! cmp -s "$golden/corridor/$file" "$out/corridor/$file"; then
    changes=1
    if [[ $file == updates.csv ]]; then
      diff_rows "$golden/corridor/$file" "$out/corridor/$file"
    else
      diff_cells "$golden/corridor/$file" "$out/corridor/$file"
    fi
  fi
done
if [[ ! -f "$out/render/v_map_corridor.png" ]]; then
  echo "update-goldens: the render test wrote no picture" >&2
  exit 1
fi
if [[ $picture_matches == 0 ]]; then
  changes=1
  echo "render/v_map_corridor.png: the picture is beyond the golden's tolerance (look at the new one in" \
    "tests/golden/render/ after accepting, before committing)"
fi
if [[ $changes == 0 ]]; then
  echo "the goldens are up to date"
  exit 0
fi
if [[ $accept == 0 ]]; then
  echo "nothing written: run tools/update-goldens.sh --accept to write these into tests/golden/"
  exit 0
fi
mkdir -p "$golden/corridor" "$golden/render"
cp "$out/corridor/memory.txt" "$out/corridor/updates.csv" "$golden/corridor/"
if [[ $picture_matches == 0 ]]; then cp "$out/render/v_map_corridor.png" "$golden/render/"; fi
git -C "$GROUNDHOG_ROOT" status --short -- tests/golden
