#!/usr/bin/env bash
# The driver boundary's second back-end (docs/architecture.md): a lockstep walk of the full stack is
# recorded, then replayed by walk_replay to the same controllers (config/launch/replay.yaml). On recorded
# sensor data in closed timing the planner's references, the four layers' corrections and the commander's
# joint commands are the recorded ones, tick for tick, bit for bit; with a layer's gain changed the
# commands differ (so the comparison can fail). A recording that is not there is a configuration error.
source "$(dirname "$0")/record_lib.sh"
require_conformance_tools
dir=$(mktemp -d)
ticks=1000  # 5 s at 200 Hz: the lowering, then the first steps with every layer acting
walk_launch config/launch/walk_full.yaml --set recorder.output="$dir/run.mcap" --set recorder.overwrite=true \
  --set sim.max_sim_time_s=5 --skip state_publisher --duration 600 >"$dir/run.log" 2>&1
log="$dir/run.log"  # shown by fail()
check "the recorded run ended by the simulator reaching its end time" grep -q "sim exited with code 0" "$log"
for variant in same changed; do
  log="$dir/replay_$variant.log"
  extra=()
  [ $variant = changed ] && extra=(--set bump_layer.kp=20)
  walk_launch config/launch/replay.yaml --arg recording="$dir/run.mcap" --arg output="$dir/replay_$variant.mcap" \
    "${extra[@]}" --duration 600 >"$log" 2>&1
  check "replay ($variant): every recorded tick replayed at the recorded rate" grep -q "1001 ticks at 200 Hz" "$log"
  check "replay ($variant): the driver ended with the recording" grep -q "replay exited with code 0" "$log"
  check "replay ($variant): the replayed run's recording is complete" grep -q "(0 dropped, 0 lost upstream)" "$log"
done
topics="walk/sensor/state,walk/planner/reference,walk/control/correction,walk/commander/joint_command"
node "$conformance_dir/compare_ticks.mjs" "$dir/run.mcap" "$dir/replay_same.mcap" --topics "$topics" \
  --until-tick $((ticks - 1)) | tee "$dir/compare.log" | tail -8
log="$dir/compare.log"
check "replayed: sensor ticks, references, the four layers' corrections and the commands bit-identical" \
  grep -q " 0 failed" "$log"
check "the four layers each have their own stream" \
  test "$(grep -c '^walk/control/correction \[.*ticks compared' "$log")" -eq 4
node "$conformance_dir/compare_ticks.mjs" "$dir/run.mcap" "$dir/replay_changed.mcap" \
  --topics walk/commander/joint_command --until-tick $((ticks - 1)) >"$dir/compare_changed.log" 2>&1 || true
log="$dir/compare_changed.log"
check "with the bump layer's gain changed the replayed commands differ (the comparison can fail)" \
  grep -q "FAIL.*walk/commander/joint_command" "$log"
log="$dir/missing.log"
set +e
walk_replay --config config/replay/replay.yaml --set recording="$dir/none.mcap" >"$log" 2>&1
code=$?
set -e
check "a recording that is not there: exit 2" test "$code" -eq 2
check "... naming the config key and the file" grep -q "recording: .*none.mcap" "$log"
echo "replay test passed"
rm -rf "$dir"
