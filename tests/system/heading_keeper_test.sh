#!/usr/bin/env bash
# The commander's heading keeper through the real processes (issue 10; docs/decisions.md, "The hold and
# the heading keeper"): on course 8 of scripts/course_gen.py a stance foot spins on a wedge's edge. With
# the keeper (the default) the walk stays on its path and crosses; without it (commander.heading_keeper
# false) the same lockstep walk turns with the spun foot and ends more than 10 cm from the plan. Judged
# from the simulator's ground truth (the robot's final heading and feet); the controllers never see it.
# (Runs in domains WALK_DOMAIN_ID and WALK_DOMAIN_ID + 1.)
source "$(dirname "$0")/lib.sh"
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
domain=${WALK_DOMAIN_ID:-69}
WALK_DOMAIN_ID=$domain python3 scripts/courses.py --courses 1 --first-seed 8 --configs all_on --keep \
  --out "$dir/on" >"$dir/on.log" 2>&1 &
on=$!
WALK_DOMAIN_ID=$((domain + 1)) python3 scripts/courses.py --courses 1 --first-seed 8 --configs all_on --keep \
  --set commander.heading_keeper=false --out "$dir/off" >"$dir/off.log" 2>&1 || { cat "$dir/off.log"; fail "courses.py without the keeper"; }
wait $on || { cat "$dir/on.log"; fail "courses.py with the keeper"; }
cat "$dir/on.log" "$dir/off.log" | grep '^course'
# run DIR -> "crossed final_feet_error_m final_yaw_deg" of its one run
result() {
  python3 - "$1" <<'PY'
import csv, math, sys
row = next(csv.DictReader(open(sys.argv[1] + "/summary.csv")))
last = list(csv.DictReader(open(sys.argv[1] + "/course_008/all_on/csv/walk.sim.ground_truth.csv")))[-1]
w, x, y, z = (float(last["base_pose.orientation." + k]) for k in "wxyz")
yaw = math.degrees(math.atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z)))
print(row["crossed"], row["final_feet_error_m"], "%.2f" % yaw)
PY
}
read -r on_crossed on_feet on_yaw < <(result "$dir/on")
read -r off_crossed off_feet off_yaw < <(result "$dir/off")
echo "with the keeper: crossed $on_crossed, feet $on_feet m, heading $on_yaw deg; without: crossed $off_crossed, feet $off_feet m, heading $off_yaw deg"
check "with the heading keeper course 8 is crossed" test "$on_crossed" = True
check "without it the walk leaves its path (feet over 10 cm off)" python3 -c "import sys; sys.exit(0 if $off_feet > 0.10 else 1)"
check "the keeper ends the walk nearer the plan's heading" python3 -c "import sys; sys.exit(0 if abs($on_yaw) < abs($off_yaw) else 1)"
echo "heading keeper test passed"
