#!/usr/bin/env bash
# The planner or the commander dies mid-step (issue 13: "the robot must stop safely: a held posture in
# double support"). Usage: safe_stop_test.sh planner|commander.
# Lockstep walk of the full stack; mid-swing the simulator is frozen (SIGSTOP), the victim is
# killed (SIGKILL) and the simulator resumes. The planner has no restart policy: the commander, with no
# reference, begins its safe stop from its last target. The commander is restarted by the launcher
# (restart: on_failure) and, hearing a plan that is already walking, begins the safe stop from the
# measured posture instead of rejoining the walk. Either way the foot in the air is lowered, the CoM
# centred and the posture held: at the end both feet are on the ground and loaded, and the robot has
# not fallen.
source "$(dirname "$0")/lib.sh"
victim=${1:?usage: safe_stop_test.sh planner|commander}
case "$victim" in
  planner) why="no plan \\((the planner is gone|no reference within reference_deadline_s)\\)" ;;
  commander) why="started mid-walk \\(a running plan is not taken over\\)" ;;
  *) fail "unknown victim '$victim' (planner or commander)" ;;
esac
out=$(mktemp -d)
log="$out/launch.log"
walk_launch config/launch/walk_full.yaml --set sim.max_sim_time_s=18 --set "recorder.output=$out/run.mcap" \
  --set recorder.overwrite=true --inactive state_publisher >"$log" 2>&1 &
launcher=$!
trap 'kill -INT $launcher 2>/dev/null; wait $launcher; rm -rf "$out"' EXIT
# The reference stream is read from the start (a reader that joins late could find the walk past step
# 6): the walk is frozen (SIGSTOP of the lockstep simulator, which every other process waits for)
# within a few ticks of the first reference at 0.3-0.5 of the single support (PHASE_SINGLE_SUPPORT = 3)
# of steps 3-6, so the foot is in the air when the plan stops: its sole 10-20 mm up. (Earlier, at 0.15-0.35,
# a freeze that landed right after lift-off found the sole 2 mm up with its plungers still pressed, and the
# commander's safe stop rightly saw two feet on the ground: a CI run failed on that.) Pids from the launcher's children (no DDS
# round trip between the match and the freeze).
child_pid() { pgrep -P "$launcher" -x "$1"; }
mid_swing() {
  timeout 90 walkctl echo walk/planner/reference | awk '
    /^step_index: / { step = $2 } /^phase: / { phase = $2 } /^phase_progress: / { progress = $2 }
    /^---$/ { if (step >= 3 && step <= 6 && phase == 3 && progress > 0.3 && progress < 0.5) { found = 1; exit } }
    END { exit !found }' && kill -STOP "$(child_pid walk_sim)"
}
check "the walk is frozen mid-swing" mid_swing
sim_pid=$(child_pid walk_sim)
victim_pid=$(child_pid "walk_$victim")
check "the simulator's and the $victim's pids are known" test -n "$sim_pid" -a -n "$victim_pid"
kill -9 "$victim_pid"
kill -CONT "$sim_pid"
wait $launcher
trap 'rm -rf "$out"' EXIT
check "the commander began a safe stop with a foot in the air" \
  grep -qE "\[commander\] safe stop at tick [0-9]+: $why, lowering the foot in the air" "$log"
check "... and reached the held double support" grep -q "\[commander\] safe stop: held in double support" "$log"
check "export the recording" walk_export "$out/run.mcap" "$out/csv"
check "the end state: held in double support" python3 tests/system/check_double_support.py "$out/csv"
echo "safe stop test ($victim killed) passed"
