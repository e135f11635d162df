#!/usr/bin/env bash
# The ZMP layer's step adjuster (an option, off by default: docs/decisions.md, "Step adjustment") through the
# real processes: course 20 of scripts/course_gen.py walked twice in lockstep, with step_gain 0 (the default)
# and with step_gain 1 (deadband 1 cm). The layer's foothold offsets travel on walk/control/correction, the
# commander applies them, and the robot's foot (ground truth) moves by them; until the first offset the two
# runs are bit-identical. The walk with the adjuster is cut at 6 s: this tests the mechanism, not the
# campaign (which it does not improve: docs/decisions.md). (Domains WALK_DOMAIN_ID and WALK_DOMAIN_ID + 1.)
source "$(dirname "$0")/lib.sh"
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
domain=${WALK_DOMAIN_ID:-52}
run() {  # run NAME DOMAIN STEP_GAIN
  WALK_DOMAIN_ID=$2 python3 scripts/courses.py --courses 1 --first-seed 20 --configs all_on --keep --sim-time-s 6 \
    --set zmp_admittance.step_gain="$3" --set zmp_admittance.step_deadband=0.01 --set zmp_admittance.keep_gain=0 \
    --out "$dir/$1" >"$dir/$1.log" 2>&1
}
run on "$domain" 1 &
on=$!
run off $((domain + 1)) 0 || { cat "$dir/off.log"; fail "courses.py with step_gain 0"; }
wait $on || { cat "$dir/on.log"; fail "courses.py with step_gain 1"; }
check "the offsets travel through the layer, the commander and the robot" \
  python3 tests/system/check_step_adjuster.py "$dir/off/course_020/all_on/csv" "$dir/on/course_020/all_on/csv"
echo "step adjuster test passed"
