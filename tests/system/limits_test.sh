#!/usr/bin/env bash
# Limits (issue 13, item 4): while the full stack walks in lockstep, a rogue process with the right types
# (limits.launch.yaml) floods the correction topic at 10x with NaN / out-of-range values under its own
# controller name, poses as the bump layer, writes out-of-range, NaN, future-tick and in-range joint
# commands as a second commander on ticks 200-2999; then on ticks 3000-3399 it floods the sensor topic
# at 10x as a second sensor driver (copies of tick k stamped k + 1). The receivers must drop or reject every one of them
# and count it (walkctl list: REJECTED, DROPPED), no NaN or foreign target may reach a joint (the sim
# rejects nothing: none even reached its validation), and the walk must finish as without the rogue.
source "$(dirname "$0")/lib.sh"
dir=$(mktemp -d)
log="$dir/launch.log"  # shown by fail()
walk_launch tests/system/limits.launch.yaml --set recorder.output="$dir/walk.mcap" --set recorder.overwrite=true \
  --duration 300 >"$log" 2>&1 &
launcher=$!
trap 'kill -INT $launcher 2>/dev/null; wait $launcher; rm -rf "$dir"' EXIT
# 18 s simulated: the walk (16 s) is over and the rogue stopped at tick 3000, so the counters are final.
check "the stack walks past 18 s simulated" eventually "walkctl list | awk '/^sim / { exit !(\$4 >= 3600) }'" 60
table=$(walkctl list)
echo "$table"
rogue=$(walkctl get rogue)
echo "$rogue"
# column NODE N: field N of NODE's row of the node table (the process table follows an empty line).
column() { sed '/^$/q' <<<"$table" | awk -v n="$1" -v c="$2" '$1 == n { print $c }'; }
sent() { awk -v p="$1" '$1 == p && $2 == "=" { print $3 }' <<<"$rogue"; }
commands=$(sent sent_commands)
corrections=$(sent sent_corrections)
impersonations=$(sent sent_impersonations)
sensors=$(sent sent_sensors)
ticks=$((commands / 4))
echo "rogue: $ticks ticks, $commands joint commands, $corrections flooded corrections, $impersonations" \
  "impersonations, $sensors sensor states"
check "the rogue misbehaved on 2800 ticks" test "$ticks" -eq 2800
check "the sim rejected nothing: no rogue command reached its validation" test "$(column sim 5)" -eq 0
check "the sim dropped every rogue joint command (a second writer)" test "$(column sim 8)" -eq "$commands"
# Per rogue tick: its first correction answers the tick (NaN on even ticks: rejected), the other nine are
# a flood (dropped), and the ten posing as the bump layer come from a writer the bump layer's stream is
# not bound to (dropped). Exact: no sample of these streams is lost.
exact=$((corrections - ticks + impersonations))
check "the commander rejected the rogue's NaN answers (one per even tick)" test "$(column commander 5)" -eq $((ticks / 2))
# The sensor flood shares one keyless instance with the sim's samples, and a reader's history keeps 32:
# a receiver whose listener falls behind loses some flood samples (and may lose a real one, which the
# loop recovers through the commander's deadline). So: at least 90 % of them dropped, none taken.
most() { [ "$1" -ge $(($2 * 9 / 10)) ] && [ "$1" -le $(($2 + ${3:-0})) ]; }  # most COUNT SENT [SLACK]
# The commander dropped one sample more than this in 2 of about 12 runs (cause not found): slack 2.
check "the commander dropped the flood, the impersonations and most sensor copies" \
  most $(($(column commander 8) - exact)) "$sensors" 2
for node in force_layer bump_layer ankle_orientation zmp_admittance planner; do
  check "$node rejected nothing and dropped the rogue's sensor copies" \
    eval 'test "$(column $node 5)" -eq 0 && most "$(column $node 8)" "$sensors"'
done
echo "missed deadlines: $(sed '/^$/q' <<<"$table" | awk 'NR > 1 { printf "%s %s  ", $1, $6 }')"
kill -INT $launcher
wait $launcher
trap 'rm -rf "$dir"' EXIT
check "the sim was stopped cleanly" grep -q "sim exited with code 0" "$log"
check "export the recording" walk_export "$dir/walk.mcap" "$dir/csv" >/dev/null
commands_csv="$dir/csv/walk.commander.joint_command.csv"
truth_csv="$dir/csv/walk.sim.ground_truth.csv"
# The rogue's commands were on the wire (the recorder records every writer): the test can fail.
check "the recording holds the rogue's out-of-range knee command" \
  awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "position[3]") c = i; next } $c == 3.5 { n++ } END { exit !(n > 0) }' \
  "$commands_csv"
# Ground truth against the URDF ranges (revolute joints in file order = joint order), with 0.02 rad for
# the soft joint limits of the physics.
check "no joint of the robot ever held a NaN or left its URDF range (ground truth)" \
  python3 - "$truth_csv" config/robot/surena_v.urdf <<'PY'
import csv, math, sys
import xml.etree.ElementTree as ET
limits = [(float(j.find("limit").get("lower")), float(j.find("limit").get("upper")))
          for j in ET.parse(sys.argv[2]).getroot().iter("joint") if j.get("type") == "revolute"]
rows = list(csv.DictReader(open(sys.argv[1])))
bad = [(r["stamp.tick"], j) for r in rows for j, (lo, hi) in enumerate(limits)
       if not lo - 0.02 <= float(r["joint_position[%d]" % j]) <= hi + 0.02]  # NaN fails both
print("ground truth: %d ticks, %d joints, %d samples outside their range or NaN" % (len(rows), len(limits), len(bad)))
sys.exit(len(limits) != 12 or len(rows) < 3600 or bad != [])
PY
python3 tests/system/check_walk.py "$dir/csv" --final-tol 0.35 || fail "walk checks (numbers above)"
echo "limits test passed"
