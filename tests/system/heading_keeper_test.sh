#!/usr/bin/env bash
# The commander's heading keeper through the real processes (issue 10; docs/decisions.md, "The hold and
# the heading keeper"): on course 8 of scripts/course_gen.py a stance foot spins 4-15 deg on a wedge's edge.
# With noise seed 2 the walk is kept both with and without the keeper, so the keeper's effect is seen alone:
# with it (the default) the robot ends on the plan's heading and footholds; without it
# (commander.heading_keeper false) the same lockstep walk keeps the turn of the spun foot and ends further
# from the plan. (With noise seed 1 the spin is 15 deg and the walk falls a step after the keeper has turned
# it back: docs/decisions.md.) Both walks run with the ZMP layer's foothold keeper off (keep_gain 0, as when
# the keeper was measured): with it on, this walk falls on the wedge either way, and the comparison is of
# the heading. Likewise the ankle layer's stance law is off (stance_above 0, the hold alone, as when the
# keeper was measured): with it (the default since 2026-12-24) both walks fall on this course; so is its
# landing settle (settle_gain 0; on by default since 2026-12-25, with which both walks fall too).
# Judged from the simulator's ground truth; the controllers never see it.
# (Runs in domains WALK_DOMAIN_ID and WALK_DOMAIN_ID + 1.)
source "$(dirname "$0")/lib.sh"
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
domain=${WALK_DOMAIN_ID:-69}
WALK_DOMAIN_ID=$domain python3 scripts/courses.py --courses 1 --first-seed 8 --configs all_on --keep \
  --set sim.seed=2 --set zmp_admittance.keep_gain=0 --set ankle_orientation.stance_above=0 --set ankle_orientation.settle_gain=0 --out "$dir/on" >"$dir/on.log" 2>&1 &
on=$!
WALK_DOMAIN_ID=$((domain + 1)) python3 scripts/courses.py --courses 1 --first-seed 8 --configs all_on --keep \
  --set sim.seed=2 --set zmp_admittance.keep_gain=0 --set ankle_orientation.stance_above=0 --set ankle_orientation.settle_gain=0 --set commander.heading_keeper=false --out "$dir/off" >"$dir/off.log" 2>&1 || { cat "$dir/off.log"; fail "courses.py without the keeper"; }
wait $on || { cat "$dir/on.log"; fail "courses.py with the keeper"; }
cat "$dir/on.log" "$dir/off.log" | grep '^course'
# run DIR -> "fell final_feet_error_m final_yaw_deg" of its one run
result() {
  python3 - "$1" <<'PY'
import csv, math, sys
row = next(csv.DictReader(open(sys.argv[1] + "/summary.csv")))
last = list(csv.DictReader(open(sys.argv[1] + "/course_008/all_on/csv/walk.sim.ground_truth.csv")))[-1]
w, x, y, z = (float(last["base_pose.orientation." + k]) for k in "wxyz")
yaw = math.degrees(math.atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z)))
print(row["fell"], row["final_feet_error_m"], "%.2f" % yaw)
PY
}
read -r on_fell on_feet on_yaw < <(result "$dir/on")
read -r off_fell off_feet off_yaw < <(result "$dir/off")
echo "with the keeper: fell $on_fell, feet $on_feet m, heading $on_yaw deg; without: fell $off_fell, feet $off_feet m, heading $off_yaw deg"
check "both walks are kept (the comparison is of heading, not of falls)" test "$on_fell$off_fell" = FalseFalse
check "with the keeper the walk ends on the plan's heading (within 1 deg)" python3 -c "import sys; sys.exit(0 if abs($on_yaw) < 1.0 else 1)"
check "without it the spun foot's turn stays (over 2 deg)" python3 -c "import sys; sys.exit(0 if abs($off_yaw) > 2.0 else 1)"
check "the keeper ends the feet nearer the plan" python3 -c "import sys; sys.exit(0 if $on_feet < $off_feet else 1)"
echo "heading keeper test passed"
