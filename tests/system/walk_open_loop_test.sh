#!/usr/bin/env bash
# Issue 4 through the real processes, lockstep: simulator, planner and commander only (no feedback
# layer, default joint stiffness), recorded. The robot lowers its CoM, walks 10 steps of 0.25 m at
# 0.9 s on flat ground and stops: the pelvis never leaves its band (no fall) and the feet end near
# their planned places.
source "$(dirname "$0")/lib.sh"
dir=$(mktemp -d)
log="$dir/launch.log"
walk_launch config/launch/walk_open_loop.yaml --set recorder.output="$dir/walk.mcap" \
  --set recorder.overwrite=true --duration 600 >"$log" 2>&1
check "the run ended by the simulator reaching its end time" grep -q "sim exited with code 0" "$log"
check "the recording is complete (nothing dropped, nothing lost upstream)" grep -q "(0 dropped, 0 lost upstream)" "$log"
check "export the recording" walk_export "$dir/walk.mcap" "$dir/csv"
# The issue's targets: both feet within 2 cm of their planned final positions (measured 1-3 mm over
# three noise seeds), and no joint command step that the velocity limiter had to cut (its limit is
# 0.03 rad per 5 ms tick; measured largest 0.025, the swing knee at lift-off).
# Joint tracking (command k vs encoder k+1), issue 9: with the drive's interpolator and velocity target
# the worst joint is 6.1 mrad RMS, 18 mrad max (hip roll and ankle pitch: the PD's static error under
# load); the old PD toward zero velocity gave the knee 8.2 / 33 mrad. The bound catches a return to it.
python3 tests/system/check_walk.py "$dir/csv" --final-tol 0.02 --max-joint-step 0.028 \
  --max-tracking-rms 0.008 --max-tracking 0.025 \
  || fail "walk checks (numbers above)"
echo "open-loop walk test passed"
rm -rf "$dir"
