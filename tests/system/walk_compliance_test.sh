#!/usr/bin/env bash
# Issue 9 through the real processes, lockstep, recorded:
#  1. the full stack walks on the compliant robot: the links deflect (ground truth joint_deflection)
#     while the encoders track the commands within 3 mrad RMS and 10 mrad (the drives are stiff, the
#     compliance is out of their view);
#  2. compliance.scale 0 builds a rigid robot: no deflection at all;
#  3. ground_height_error_m takes effect: the robot starts at the planned height and ends 1 cm lower;
#  4. ground_unevenness takes effect: with 6 mm strips a later stance foot stands flat on the floor
#     (sole within 2 mm of the terrain under it) at least 3 mm above the planned height.
source "$(dirname "$0")/lib.sh"
dir=$(mktemp -d)
run() {  # run NAME LAUNCH [walk_launch args...]
  local name=$1 launch=$2; shift 2
  log="$dir/$name.log"
  walk_launch "$launch" --set recorder.output="$dir/$name.mcap" --set recorder.overwrite=true --duration 600 "$@" >"$log" 2>&1
  check "$name: the run ended by the simulator reaching its end time" grep -q "sim exited with code 0" "$log"
  walk_export "$dir/$name.mcap" "$dir/$name" >/dev/null
}
deflection_rms() {  # deflection_rms CSV_DIR JOINT -> RMS [rad] of the ground truth's deflection
  python3 - "$1" "$2" <<'PY'
import csv, math, sys
rows = list(csv.DictReader(open(sys.argv[1] + "/walk.sim.ground_truth.csv")))
v = [float(r["joint_deflection[%s]" % sys.argv[2]]) for r in rows]
print("%.6f" % math.sqrt(sum(x * x for x in v) / len(v)))
PY
}
run compliant config/launch/walk_full.yaml
python3 tests/system/check_walk.py "$dir/compliant" --final-tol 0.10 --max-tracking-rms 0.003 \
  --max-tracking 0.010 || fail "walk and tracking checks (numbers above)"
hip_roll=$(deflection_rms "$dir/compliant" 1)
knee=$(deflection_rms "$dir/compliant" 3)
echo "ground-truth deflection RMS: right hip roll $hip_roll rad, right knee $knee rad"
check "the right hip roll deflects under load (RMS above 5 mrad)" awk -v v="$hip_roll" 'BEGIN { exit !(v > 0.005) }'
check "the right knee deflects (RMS above 0.5 mrad)" awk -v v="$knee" 'BEGIN { exit !(v > 0.0005) }'

run rigid config/launch/walk_open_loop.yaml --set sim.max_sim_time_s=3 --set sim.compliance.scale=0
check "compliance.scale 0: nothing deflects" awk -v v="$(deflection_rms "$dir/rigid" 1)" 'BEGIN { exit !(v == 0) }'

run lower_floor config/launch/walk_open_loop.yaml --set sim.compliance.scale=0 --set sim.ground_height_error_m=-0.01
read -r start_z end_z < <(python3 - "$dir/lower_floor" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1] + "/walk.sim.ground_truth.csv")))
print(rows[0]["foot_pose[0].position.z"], rows[-1]["foot_pose[0].position.z"])
PY
)
echo "right ankle height: start $start_z m, end $end_z m (plan 0.055 m throughout)"
check "the robot starts at the planned height" awk -v z="$start_z" 'BEGIN { exit !(z > 0.053 && z < 0.057) }'
check "and ends on the floor 1 cm lower" awk -v z="$end_z" 'BEGIN { exit !(z > 0.042 && z < 0.048) }'
run uneven config/launch/walk_open_loop.yaml --set sim.compliance.scale=0 --set sim.max_sim_time_s=6.5 \
  --set sim.ground_unevenness.max_m=0.006 --set sim.ground_unevenness.seed=3
read -r first_z highest_z < <(python3 - "$dir/uneven" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1] + "/walk.sim.ground_truth.csv")))
stances = []  # per loaded contact (> 150 N) with the sole flat on the terrain: the ankle's lowest height
for foot in (0, 1):
    contact = []
    for r in rows + [None]:
        if r is not None and float(r["contact_wrench[%d].force.z" % foot]) > 150:
            contact.append((float(r["foot_pose[%d].position.z" % foot]), abs(float(r["sole_height_m[%d]" % foot]))))
        elif contact:
            if max(h for _, h in contact) < 0.002:
                stances.append(min(z for z, _ in contact))
            contact = []
print(min(stances), max(stances))
PY
)
echo "uneven floor: flat stance ankles from $first_z m to $highest_z m (plan 0.055 m)"
check "the robot starts at the planned height" awk -v z="$first_z" 'BEGIN { exit !(z > 0.054 && z < 0.056) }'
check "and later stands flat on a strip at least 3 mm higher" awk -v z="$highest_z" 'BEGIN { exit !(z > 0.058 && z < 0.062) }'
echo "walk compliance test passed"
rm -rf "$dir"
