#!/usr/bin/env bash
# Draws the README's picture of report.html: office_week's report in headless Chromium, opened at the cell
# with the most updates, on the day and hour of its last increase.
# Usage: tools/report-screenshot.sh [OUT.png]   (default docs/report.png)
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

shot=$(realpath -m "${1:-$GROUNDHOG_ROOT/docs/report.png}")
build="${GROUNDHOG_BUILD_DIR:-$GROUNDHOG_ROOT/build}"
mkdir -p "$build"
GROUNDHOG_WITH_BROWSER=1 groundhog_build "$build" >/dev/null
scratch=$(mktemp -d -t groundhog.XXXXXX)
trap 'rm -rf "$scratch"' EXIT
"$build/src/app/groundhog" run "$GROUNDHOG_ROOT/scenarios/office_week.yaml" --quiet --out "$scratch/office_week"

# updates.csv: day,weekday,clock,hour,kind,event,cell_x,cell_y,...
read -r cell day hour < <(awk -F, 'NR > 1 { n[$7 "," $8]++; if ($5 == "increase") last[$7 "," $8] = $1 " " $4 }
  END { for (c in n) if (n[c] > best || (n[c] == best && c < pick)) { best = n[c]; pick = c }
        print pick, last[pick] }' "$scratch/office_week/updates.csv")
# Root has no sandbox: Chromium refuses to start as root with one.
chromium --headless --no-sandbox --disable-gpu --disable-dev-shm-usage --hide-scrollbars --window-size=1500,1420 \
  --screenshot="$shot" "file://$scratch/office_week/report.html#day=$day&hour=$hour&cell=$cell" >"$scratch/chromium.log" 2>&1 \
  || { cat "$scratch/chromium.log" >&2; exit 1; }
echo "report.html at day $day, hour $hour, cell $cell: $shot"
