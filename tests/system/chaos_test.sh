#!/usr/bin/env bash
# The chaos campaign's short seeded form (issue 13 item 1): one real-time walk on flat ground with five
# faults (SIGKILL, SIGSTOP/SIGCONT, walkctl disable/enable of the layers and the state publisher). The
# robot must walk on, no joint target may step by more than the limiter's cut, the recorder must drop
# nothing and /dev/shm must be clean afterwards.
source "$(dirname "$0")/lib.sh"
out=$(mktemp -d)
check "the campaign runs" python3 scripts/chaos.py --walks 1 --faults-per-walk 5 --seed 3 --sim-time-s 16 --out "$out"
cat "$out/summary.md"
python3 - "$out/walks.csv" <<'PY' || fail "chaos checks (numbers above)"
import csv, sys
walk = next(csv.DictReader(open(sys.argv[1])))
problems = []
if walk["fell"] != "False": problems.append("the robot fell at %s s" % walk["fell_at_s"])
if float(walk["largest_joint_step_rad"]) > float(walk["limiter_cut_rad"]) + 1e-9:
    problems.append("a joint target stepped %s rad (cut %s)" % (walk["largest_joint_step_rad"], walk["limiter_cut_rad"]))
if int(walk["recorder_dropped"]) != 0: problems.append("the recorder dropped %s" % walk["recorder_dropped"])
if int(walk["stale_shm_files"]) != 0: problems.append("%s stale /dev/shm files" % walk["stale_shm_files"])
print("\n".join("FAIL: " + p for p in problems) or "walked on; joint steps within the cut; no drops; /dev/shm clean")
sys.exit(1 if problems else 0)
PY

# The commander dies mid-walk, in real time. The simulator (the driver) holds the measured joint
# positions after hold_after_missed_ticks; the launcher restarts the commander (restart: on_failure),
# which finds the plan walking and begins its safe stop instead of rejoining. The robot must stay up.
log="$out/commander_kill.log"
walk_launch config/launch/walk_full.yaml --set sim.timing=realtime --set commander.correction_deadline_s=0.003 \
  --set sim.max_sim_time_s=14 --set "recorder.output=$out/kill.mcap" --set recorder.overwrite=true >"$log" 2>&1 &
launcher=$!
trap 'kill -INT $launcher 2>/dev/null; wait $launcher' EXIT
walking() { walkctl echo walk/planner/reference --once --field step_index | grep -qE 'step_index: [3-9]'; }
check "the walk reaches its third step" eventually walking 40
commander_pid=$(walkctl list | awk '$1 == "commander" && $2 == "running" {print $3}')
check "the commander's pid is known" test -n "$commander_pid"
kill -9 "$commander_pid"
wait $launcher
trap - EXIT
check "the driver holds the measured joints" grep -q "no new command: holding the measured joint positions" "$log"
check "the restarted commander stops safely" grep -qE "\[commander\] safe stop at tick [0-9]+: started mid-walk" "$log"
grep "\[commander\] safe stop: " "$log" | tail -1  # where it ended (shown, not asserted: see below)
check "export the recording" walk_export "$out/kill.mcap" "$out/kill_csv"
# The end state is printed (six runs: five in double support, docs/decisions.md "Chaos"), but only a
# fall fails here: real time is timing-dependent; the lockstep test commander_loss asserts the double
# support.
check "after the commander died: no fall" python3 tests/system/check_double_support.py "$out/kill_csv" --no-fall-only
rm -rf "$out"
echo "chaos test passed"
