#!/usr/bin/env bash
# The README's conveyor table (issue 6): `visguide run` at two belt speeds and two touching
# shares, with and without the clear-grip test, printed as the Markdown rows the README holds.
#   resources/cell-table.sh BUILD_DIR [PARTS]     (default 200 parts, seed 1, 50 arrivals/min)
set -euo pipefail
vg="${1:?usage: cell-table.sh BUILD_DIR [PARTS]}/app/visguide"
parts="${2:-200}"
echo "| belt mm/s | touching | clear-grip | picked | skipped (no clear grip) | missed | collisions | picks/min | offered/min | robot allows/min |"
echo "|---|---|---|---|---|---|---|---|---|---|"
for speed in 60 120; do
  for touching in 0.1 0.4; do
    for cg in on off; do
      flag=""
      [ "$cg" = off ] && flag="--no-clear-grip"
      "$vg" run --parts "$parts" --seed 1 --belt-speed "$speed" --touching "$touching" $flag --json 2>/dev/null |
        python3 -c '
import json, sys
d = json.load(sys.stdin)
s = d["settings"]
col = "**%d**" % d["collisions"] if s["clear_grip_test"] else "%d" % d["collisions"]
print("| %g | %g | %s | %d | %d | %d | %s | %.1f | %.1f | %.1f |" % (
    s["belt_speed_mm_s"], s["touching"], "on" if s["clear_grip_test"] else "off", d["picked"],
    d["skipped_no_clear_grip"], d["missed"], col, d["picks_per_min"], d["offered_per_min"],
    d["robot_limit_picks_per_min"]))'
    done
  done
done
