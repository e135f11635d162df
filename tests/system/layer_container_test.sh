#!/usr/bin/env bash
# Issue 12, the component container: the four layers as nodes of one process (walk_layer_container,
# chosen in the launch file: --arg layer_container=layers). A lockstep walk with it gives the same control
# streams, tick for tick and bit for bit, as with a process per layer; in real time each layer is still
# its own node (listed, disabled and enabled, stopped and started on its own) while the others act, and the
# container ends on the launcher's SIGINT.
source "$(dirname "$0")/record_lib.sh"
require_conformance_tools
dir=$(mktemp -d)
ticks=1000  # 5 s at 200 Hz: lowering, then the first steps with every layer acting
for run in separate container; do
  arg=""; [ $run = container ] && arg="--arg layer_container=layers"
  # shellcheck disable=SC2086
  walk_launch config/launch/walk_full.yaml $arg --set recorder.output="$dir/$run.mcap" --set recorder.overwrite=true \
    --set sim.max_sim_time_s=5 --duration 600 >"$dir/launch_$run.log" 2>&1
  check "$run: the run ended by the simulator reaching its end time" grep -q "sim exited with code 0" "$dir/launch_$run.log"
done
check "container: one process for the four layers" grep -q "started layers (pid" "$dir/launch_container.log"
check "container: no layer started as a process of its own" \
  test "$(grep -cE 'started (force_layer|bump_layer|ankle_orientation|zmp_admittance) ' "$dir/launch_container.log")" -eq 0
check "container: it exited on the launcher's stop" grep -q "layers exited with code 0" "$dir/launch_container.log"
# The sim's and the commander's messages byte for byte; the layers' by value (--decoded: writers sharing a
# process leave other bytes in CDR's unwritten alignment padding, compare_ticks.mjs).
node "$conformance_dir/compare_ticks.mjs" "$dir/separate.mcap" "$dir/container.mcap" \
  --topics walk/sensor/state,walk/sim/ground_truth,walk/commander/joint_command --until-tick $((ticks - 1)) \
  | tee "$dir/compare.log" | tail -4
check "the sensor, ground-truth and joint-command streams are bit-identical from tick 0" grep -q " 0 failed" "$dir/compare.log"
node "$conformance_dir/compare_ticks.mjs" "$dir/separate.mcap" "$dir/container.mcap" --topics walk/control/correction \
  --until-tick $((ticks - 1)) --decoded | tee "$dir/compare_decoded.log" | tail -5
check "each layer's corrections are the same to the last bit from tick 0" grep -q " 0 failed" "$dir/compare_decoded.log"
check "the four layers each have their own stream" \
  test "$(grep -c '^walk/control/correction \[.*ticks compared' "$dir/compare_decoded.log")" -eq 4

log="$dir/launch_realtime.log"
walk_launch config/launch/walk_full.yaml --arg layer_container=layers --set recorder.output="$dir/rt.mcap" \
  --set recorder.overwrite=true --set sim.max_sim_time_s=12 --set sim.timing=realtime \
  --set commander.correction_deadline_s=0.004 --duration 600 >"$log" 2>&1 &
launcher=$!
trap 'kill -INT $launcher 2>/dev/null; wait $launcher' EXIT
layers_up() {
  [ "$(walkctl list | sed '/^$/q' | grep -cE '^(force_layer|bump_layer|ankle_orientation|zmp_admittance) ')" -eq 4 ]
}
check "the four layers are listed as nodes" eventually layers_up $UP_TIMEOUT_S
check "disable one layer of the container live" contains "$(walkctl disable bump_layer)" "state inactive"
check "the others stay active" contains "$(walkctl list | grep '^force_layer ')" "active"
check "enable it again" contains "$(walkctl enable bump_layer)" "state active"
node_listed() { walkctl list | sed '/^$/q' | grep -qE "^$1 +active"; }
process_is() { walkctl list | sed '1,/^$/d' | grep -qE "^$1 +$2 "; }
bump_stopped() { ! node_listed bump_layer && process_is bump_layer stopped; }
bump_back() { node_listed bump_layer && process_is bump_layer running; }
check "stop one layer of the container on its own" contains "$(walkctl stop bump_layer)" "stopping bump_layer in layers"
check "its node ends and the launcher lists it stopped" eventually bump_stopped $UP_TIMEOUT_S
check "the container's other nodes keep running" node_listed force_layer
check "a second stop is refused" contains "$(walkctl stop bump_layer 2>&1)" "bump_layer is not running"
check "start it again in the container" contains "$(walkctl start bump_layer)" "starting bump_layer in layers"
check "it is back as an active node" eventually bump_back $UP_TIMEOUT_S
wait $launcher
trap - EXIT
check "real time: the run ended by the simulator reaching its end time" grep -q "sim exited with code 0" "$log"
check "real time: the container exited on the launcher's stop" grep -q "layers exited with code 0" "$log"
check "export the real-time recording" walk_export "$dir/rt.mcap" "$dir/csv"
python3 tests/system/check_walk.py "$dir/csv" --final-tol 0.35 || fail "walk checks (numbers above)"
echo "layer container test passed"
rm -rf "$dir"
