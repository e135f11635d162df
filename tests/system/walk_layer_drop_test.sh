#!/usr/bin/env bash
# The paper's architecture, every layer live, in real time (so the tools can act mid-step), recorded.
# Mid-walk the bump layer's process is stopped through the launcher (as if it died) while its
# correction is large, then started again; the ankle orientation layer is disabled and
# re-enabled live. The commander must drop the dead layer without a step (its last correction
# decays), take it back by blending in, and the robot must walk on. The bump layer runs the paper's
# symmetric law here (max_lower 0.02): its correction stays large through stance, so the drop of a
# layer with a large correction is what is tested (the default lift-only law is brief at touchdown).
# A parameter without the live flag is refused while the ankle layer runs and set while it is disabled.
# Its leak is slowed to kr 0.2 /s (paper 1): in real time, under load, a second or two pass between
# seeing the correction large and the stop landing, and the check needs it still large at the drop.
source "$(dirname "$0")/lib.sh"
dir=$(mktemp -d)
log="$dir/launch.log"
walk_launch config/launch/walk_full.yaml --set recorder.output="$dir/walk.mcap" --set recorder.overwrite=true \
  --set sim.max_sim_time_s=20 --set sim.timing=realtime --set commander.correction_deadline_s=0.004 \
  --set bump_layer.max_lower=0.02 --set bump_layer.kr=0.2 \
  --duration 900 >"$log" 2>&1 &
launcher=$!
trap 'kill -INT $launcher 2>/dev/null; wait $launcher' EXIT
all_up() {
  [ "$(walkctl list | sed '/^$/q' | grep -cE '^(sim|planner|commander|force_layer|bump_layer|ankle_orientation|zmp_admittance|recorder) ')" -eq 8 ]
}
check "all eight nodes come up" eventually all_up $UP_TIMEOUT_S
check "a non-live parameter is refused while the layer is active" \
  contains "$(walkctl set ankle_orientation max_angle 0.24 2>&1)" "not live-tunable"

# Wait until the bump layer's correction is large (at least 5 mm), then stop its process at once.
big_bump() {
  timeout 5 walkctl echo walk/control/correction --count 24 | awk '
    /^source: / { src = $2 }
    /^feet\[[01]\]\.ankle_dz: / && src == "bump_layer" { v = $2 < 0 ? -$2 : $2; if (v > 0.005) found = 1 }
    END { exit !found }'
}
# In real time the stop lands a second or so after the correction was seen large, and once in a while it
# has shrunk by then; so a second stop follows if the walk still has steps left. Every drop is checked for
# steps, and at least one must have landed large (check_layer_drop.py).
check "the bump layer's correction grows above 5 mm" eventually big_bump 20
check "stop the bump layer through the launcher" contains "$(walkctl stop bump_layer)" "stopping bump_layer"
check "disable the ankle orientation layer live" contains "$(walkctl disable ankle_orientation)" "state inactive"
check "a non-live parameter is set while the layer is inactive" \
  contains "$(walkctl set ankle_orientation max_angle 0.24)" "set max_angle"
sleep 1
check "start the bump layer again" contains "$(walkctl start bump_layer)" "started bump_layer"
check "enable the ankle orientation layer again" contains "$(walkctl enable ankle_orientation)" "state active"
if eventually big_bump 6 2>/dev/null; then
  check "second stop of the bump layer" contains "$(walkctl stop bump_layer)" "stopping bump_layer"
  sleep 1
  check "second start of the bump layer" contains "$(walkctl start bump_layer)" "started bump_layer"
else
  echo "note: no second stop (the walk had no large bump correction left)"
fi
wait $launcher
trap - EXIT
check "the run ended by the simulator reaching its end time" grep -q "sim exited with code 0" "$log"
check "export the recording" walk_export "$dir/walk.mcap" "$dir/csv"
python3 tests/system/check_layer_drop.py "$dir/csv" bump_layer --fields "feet[0].ankle_dz" "feet[1].ankle_dz" \
  --min-last 0.002 --max-step 0.0015 \
  || fail "layer drop checks (numbers above)"
python3 tests/system/check_walk.py "$dir/csv" --final-tol 0.35 || fail "walk checks (numbers above)"
echo "layer drop test passed"
rm -rf "$dir"
