#!/usr/bin/env bash
# Issue 4 through the real processes, lockstep: simulator, planner and commander only (no feedback
# layer), recorded. The robot lowers its CoM, walks 10 steps of 0.25 m at 0.9 s on flat ground and
# stops: the pelvis never leaves its band (no fall) and the feet end near their planned places.
# The robot is rigid here (compliance.scale 0): this is the feedforward half's accuracy; the
# structural compliance is a disturbance only the feedback layers see (walk_compliance_test.sh).
source "$(dirname "$0")/lib.sh"
dir=$(mktemp -d)
log="$dir/launch.log"
walk_launch config/launch/walk_open_loop.yaml --set recorder.output="$dir/walk.mcap" \
  --set recorder.overwrite=true --set sim.compliance.scale=0 --duration 600 >"$log" 2>&1
check "the run ended by the simulator reaching its end time" grep -q "sim exited with code 0" "$log"
check "the recording is complete (nothing dropped, nothing lost upstream)" grep -q "(0 dropped, 0 lost upstream)" "$log"
check "export the recording" walk_export "$dir/walk.mcap" "$dir/csv"
# The issue's targets: both feet within 2 cm of their planned final positions (measured 1-3 mm over
# three noise seeds), and no joint command step that the velocity limiter had to cut (its limit is
# 0.03 rad per 5 ms tick; measured largest 0.025, the swing knee at lift-off).
# Joint tracking (command k vs encoder k+1), issue 9: stiff drives with the interpolator's velocity
# target, measured 1.4 mrad RMS and 5.0 mrad at worst (the old PD toward zero velocity: knee 8.2 / 33).
python3 tests/system/check_walk.py "$dir/csv" --final-tol 0.02 --max-joint-step 0.028 \
  --max-tracking-rms 0.003 --max-tracking 0.010 \
  || fail "walk checks (numbers above)"
echo "open-loop walk test passed"
rm -rf "$dir"
