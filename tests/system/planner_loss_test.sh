#!/usr/bin/env bash
# The planner dies mid-step (issue 13: "the robot must stop safely: a held posture in double support").
# Lockstep walk of the full stack; early in a swing the simulator is frozen (SIGSTOP), the planner is
# killed (SIGKILL; it has no restart policy) and the simulator resumes. The commander must begin its
# safe stop with the foot in the air, lower it, centre the CoM and hold: at the end both feet are on
# the ground and loaded, and the robot has not fallen.
source "$(dirname "$0")/lib.sh"
out=$(mktemp -d)
log="$out/launch.log"
walk_launch config/launch/walk_full.yaml --set sim.max_sim_time_s=14 --set "recorder.output=$out/run.mcap" \
  --set recorder.overwrite=true --inactive state_publisher >"$log" 2>&1 &
launcher=$!
trap 'kill -INT $launcher 2>/dev/null; wait $launcher; rm -rf "$out"' EXIT
nodes_up() { walkctl list | awk '$1 == "sim" && $2 == "running" {s = 1} $1 == "planner" && $2 == "running" {p = 1} END { exit !(s && p) }'; }
check "the simulator and the planner run" eventually nodes_up 60
sim_pid=$(walkctl list | awk '$1 == "sim" && $2 == "running" {print $3}')
planner_pid=$(walkctl list | awk '$1 == "planner" && $2 == "running" {print $3}')
check "their pids are known" test -n "$sim_pid" -a -n "$planner_pid"
# The reference stream, read as it comes: the walk is frozen (SIGSTOP of the lockstep simulator, which
# every other process waits for) within a few ticks of the first reference early in the single support
# (PHASE_SINGLE_SUPPORT = 3) of step 3 or later, so the foot is in the air when the plan stops.
early_in_swing() {
  timeout 90 walkctl echo walk/planner/reference | awk '
    /^step_index: / { step = $2 } /^phase: / { phase = $2 } /^phase_progress: / { progress = $2 }
    /^---$/ { if (step >= 3 && phase == 3 && progress > 0.15 && progress < 0.35) { found = 1; exit } }
    END { exit !found }' && kill -STOP "$sim_pid"
}
check "the walk is frozen early in a swing" early_in_swing
kill -9 "$planner_pid"
kill -CONT "$sim_pid"
wait $launcher
trap 'rm -rf "$out"' EXIT
check "the commander began a safe stop with a foot in the air" \
  grep -qE "\[commander\] safe stop at tick [0-9]+: no plan .*lowering the foot in the air" "$log"
check "... and reached the held double support" grep -q "\[commander\] safe stop: held in double support" "$log"
check "export the recording" walk_export "$out/run.mcap" "$out/csv"
python3 - "$out/csv" <<'PY' || fail "the safe stop's end state (numbers above)"
import csv, os, sys
sys.path.insert(0, "scripts")
import walk_metrics
m = walk_metrics.evaluate(sys.argv[1], "config/robot/surena_v.urdf")
last = list(csv.DictReader(open(os.path.join(sys.argv[1], "walk.sim.ground_truth.csv"))))[-1]
forces = [float(last["contact_wrench[%d].force.z" % f]) for f in (0, 1)]
heights = [float(last["foot_pose[%d].position.z" % f]) for f in (0, 1)]
print("fell: %s; at the end: contact force %.0f / %.0f N (weight %.0f N), ankles %.4f / %.4f m up"
      % (m["fell"], forces[0], forces[1], m["weight_n"], heights[0], heights[1]))
problems = []
if m["fell"]: problems.append("the robot fell at %.2f s" % m["fell_at_s"])
if min(forces) < 0.2 * m["weight_n"]: problems.append("a foot carries less than 20 % of the weight")
if max(abs(h - 0.055) for h in heights) > 0.005: problems.append("an ankle is not at standing height (0.055 m)")
print("\n".join("FAIL: " + p for p in problems) or "held in double support")
sys.exit(1 if problems else 0)
PY
echo "planner loss test passed"
