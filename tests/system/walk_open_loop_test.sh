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
check "export the recording" walk_export "$dir/walk.mcap" "$dir/csv"
# Final tolerance: open loop on this simulation the robot yaws a few degrees at touchdowns, which
# shows as lateral drift of the final feet (measured 0.02-0.26 m depending on the contact model);
# 0.35 m still fails on a fall or a walk that stops early. No joint-step bound here: at toe-off the
# rear leg stretches and the limiter moves it at the velocity limit (docs/decisions.md).
python3 tests/system/check_walk.py "$dir/csv" --final-tol 0.35 \
  || fail "walk checks (numbers above)"
echo "open-loop walk test passed"
rm -rf "$dir"
