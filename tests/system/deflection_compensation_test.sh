#!/usr/bin/env bash
# The commander's deflection compensation (an option, off by default: docs/decisions.md, "Deflection
# compensation") through the real processes: course 20 of scripts/course_gen.py (a flat approach) walked
# twice in lockstep for 6 s, as it is and with the identified joint stiffness given to the commander and to
# the ZMP layer's estimator. Without it the stance hip's roll deflection (unseen by the encoders) rolls the
# pelvis and carries the left swing foot about 2 cm inward of its foothold; with it the pelvis stays level
# and the foot lands on the plan. Judged from the simulator's ground truth; the controllers never see it.
# (Domains WALK_DOMAIN_ID and WALK_DOMAIN_ID + 1.)
source "$(dirname "$0")/lib.sh"
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
domain=${WALK_DOMAIN_ID:-54}
k="[0, 1500, 8000, 8000, 6000, 0, 0, 1500, 8000, 8000, 6000, 0]"  # config/sim/sim.yaml's compliance
run() {  # run NAME DOMAIN [--set ...]
  local name=$1 d=$2; shift 2
  WALK_DOMAIN_ID=$d python3 scripts/courses.py --courses 1 --first-seed 20 --configs all_on --keep --sim-time-s 6 \
    --out "$dir/$name" "$@" >"$dir/$name.log" 2>&1
}
run on "$domain" --set "commander.deflection_stiffness_nm_per_rad=$k" \
  --set "zmp_admittance.joint_stiffness_nm_per_rad=$k" &
on=$!
run off $((domain + 1)) || { cat "$dir/off.log"; fail "courses.py without the compensation"; }
wait $on || { cat "$dir/on.log"; fail "courses.py with the compensation"; }
# run DIR -> "pelvis roll RMS in single support [deg], mean inward landing error of the left foot [m]"
result() {
  python3 - "$1/course_020/all_on/csv" <<'PY'
import csv, math, sys
truth = {r["stamp.tick"]: r for r in csv.DictReader(open(sys.argv[1] + "/walk.sim.ground_truth.csv"))}
reference = list(csv.DictReader(open(sys.argv[1] + "/walk.planner.reference.csv")))
rolls, inward, before = [], [], None
for r in reference:
    g = truth.get(r["stamp.tick"])
    if g is None:
        continue
    w, x, y, z = (float(g["base_pose.orientation." + k]) for k in "wxyz")
    if r["support"] != "0":
        rolls.append(math.atan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y)))
    if before == "1" and r["support"] == "0":  # the left swing's planned touchdown; judged 0.1 s later
        inward.append(int(r["stamp.tick"]) + 20)
    before = r["support"]
errors = [float(reference[0]["ankle_pose[1].position.y"]) - float(truth[str(t)]["foot_pose[1].position.y"])
          for t in inward if str(t) in truth]
print("%.3f %.4f %d" % (math.degrees(math.sqrt(sum(a * a for a in rolls) / len(rolls))), sum(errors) / len(errors), len(errors)))
PY
}
read -r on_roll on_inward on_n < <(result "$dir/on")
read -r off_roll off_inward off_n < <(result "$dir/off")
echo "with the compensation: pelvis roll RMS $on_roll deg, left foot $on_inward m inward ($on_n landings);" \
  "without: $off_roll deg, $off_inward m ($off_n landings)"
check "both runs land the left foot at least once" test "$on_n" -ge 1 -a "$off_n" -ge 1
check "without it the left foot lands over 1.5 cm inward" python3 -c "import sys; sys.exit(0 if $off_inward > 0.015 else 1)"
check "with it the left foot lands within 1 cm of its foothold" python3 -c "import sys; sys.exit(0 if abs($on_inward) < 0.01 else 1)"
check "with it the pelvis rolls less than half as much" python3 -c "import sys; sys.exit(0 if $on_roll < 0.5 * $off_roll else 1)"
echo "deflection compensation test passed"
