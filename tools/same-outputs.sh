#!/usr/bin/env bash
# Checks that a change leaves what the shipped scenarios write the same, byte for byte: run it with --record
# before the change and with --compare after it.
# Usage: tools/same-outputs.sh --record DIR | --compare DIR
#   --record DIR   builds, runs every scenario of scenarios/ into DIR
#   --compare DIR  builds, runs them again into a scratch folder and compares every file with DIR's: all
#                  bytes the same except summary.json's wall_time_s, picture_time_s, peak_memory_mib and
#                  commit, which say how long the run took, what memory it needed and which build made it,
#                  and the commit report.html shows.
#                  Exits 1 and lists the files that differ.
# GROUNDHOG_BUILD_DIR picks another build folder (default build/).
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

if [[ $# -ne 2 || ( "$1" != --record && "$1" != --compare ) ]]; then
  echo "usage: tools/same-outputs.sh --record DIR | --compare DIR" >&2
  exit 2
fi
mode=$1
reference=$2
build="${GROUNDHOG_BUILD_DIR:-$GROUNDHOG_ROOT/build}"
mkdir -p "$build"
groundhog_build "$build" >/dev/null

# Runs every shipped scenario into $1/<name>, from the project's root so that paths in the outputs are the
# same wherever the checkout is.
run_all() {
  local out=$1
  mkdir -p "$out"
  (
    cd "$GROUNDHOG_ROOT"
    for scenario in scenarios/*.yaml; do
      "$build/src/app/groundhog" run "$scenario" --quiet --out "$out/$(basename "$scenario" .yaml)"
    done
  )
}

# A file as compared: summary.json without its timings and build, resolved_scenario.yaml without the
# checkout's own folder in its absolute paths.
comparable() {
  case "$1" in
    */summary.json) grep -v -E '"(wall_time_s|picture_time_s|peak_memory_mib|commit)":' "$1" | sed 's/,$//' ;;
    */resolved_scenario.yaml) sed "s|$2/||g" "$1" ;;
    */report.html) sed 's|<span class="commit">[^<]*</span>||' "$1" ;;
    *) cat "$1" ;;
  esac
}

if [[ $mode == --record ]]; then
  rm -rf "$reference"
  run_all "$reference"
  printf '%s\n' "$GROUNDHOG_ROOT" >"$reference/.root"
  echo "recorded $(find "$reference" -type f ! -name .root | wc -l) files in $reference"
  exit 0
fi

[[ -f "$reference/.root" ]] || { echo "same-outputs: $reference was not made by --record" >&2; exit 2; }
recorded_root=$(cat "$reference/.root")
now=$(mktemp -d)
trap 'rm -rf "$now"' EXIT
run_all "$now"
differ=0
while IFS= read -r -d '' file; do
  rel=${file#"$reference"/}
  [[ $rel == .root ]] && continue
  if [[ ! -f "$now/$rel" ]]; then
    echo "missing now: $rel"
    differ=1
  elif ! cmp -s <(comparable "$file" "$recorded_root") <(comparable "$now/$rel" "$GROUNDHOG_ROOT"); then
    echo "differs: $rel"
    differ=1
  fi
done < <(find "$reference" -type f -print0 | sort -z)
while IFS= read -r -d '' file; do
  rel=${file#"$now"/}
  [[ -f "$reference/$rel" ]] || { echo "new now: $rel"; differ=1; }
done < <(find "$now" -type f -print0 | sort -z)
if [[ $differ == 0 ]]; then
  echo "the same: $(find "$now" -type f | wc -l) files of $(ls "$GROUNDHOG_ROOT"/scenarios/*.yaml | wc -l) scenarios"
fi
exit $differ
