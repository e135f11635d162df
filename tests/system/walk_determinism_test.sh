#!/usr/bin/env bash
# Issue 8: two lockstep runs of the full stack (all eight processes: recorder, sim, planner, the four
# layers, commander) give bit-identical recordings of every control topic from tick 0, message by
# message, and each recording is complete (every tick of every stream, nothing lost upstream). What
# makes it hold: the lockstep roll call before tick 0, TRANSIENT_LOCAL control-loop topics, and the
# simulator keeping within a few ticks of the recorder (docs/timing.md).
source "$(dirname "$0")/record_lib.sh"
require_conformance_tools
dir=$(mktemp -d)
ticks=1000  # 5 s at 200 Hz: lowering, then the first steps with every layer acting
# Runs 1 and 2: the same scenario, run 2 with every node's logic on its DDS listener threads
# (WALK_TICK_ON_ARRIVAL=1, docs/timing.md lever 4), which must not change a lockstep run; run 3: another
# sensor-noise seed, so the comparison is shown to fail.
for run in 1 2 3; do
  log="$dir/launch$run.log"  # shown by fail()
  seed=1; [ $run -eq 3 ] && seed=2
  arrival=0; [ $run -eq 2 ] && arrival=1
  WALK_TICK_ON_ARRIVAL=$arrival walk_launch config/launch/walk_full.yaml --set recorder.output="$dir/run$run.mcap" --set recorder.overwrite=true \
    --set sim.max_sim_time_s=5 --set sim.seed=$seed --duration 600 >"$dir/launch$run.log" 2>&1
  check "run $run ended by the simulator reaching its end time" grep -q "sim exited with code 0" "$dir/launch$run.log"
  check "run $run: the recording is complete (nothing dropped, nothing lost upstream)" \
    grep -q "(0 dropped, 0 lost upstream)" "$dir/launch$run.log"
  grep -E "lockstep start|real-time factor" "$dir/launch$run.log" || true
done
for name in sim planner bump_layer commander; do
  check "run 2: the $name ran its logic on the listener threads" \
    grep -q "^\[$name\] logic on the listener threads" "$dir/launch2.log"
done
check "run 1: no node ran its logic on the listener threads" \
  test "$(grep -c 'logic on the listener threads' "$dir/launch1.log")" -eq 0
topics="walk/sensor/state,walk/sim/ground_truth,walk/planner/reference,walk/control/correction"
topics="$topics,walk/commander/joint_command,walk/commander/applied_correction"
node "$conformance_dir/compare_ticks.mjs" "$dir/run1.mcap" "$dir/run2.mcap" --topics "$topics" \
  --until-tick $((ticks - 1)) | tee "$dir/compare.log" | tail -12
check "every control stream is complete and bit-identical from tick 0" grep -q " 0 failed" "$dir/compare.log"
check "the four layers each have their own stream" \
  test "$(grep -c '^walk/control/correction \[.*ticks compared' "$dir/compare.log")" -eq 4
node "$conformance_dir/compare_ticks.mjs" "$dir/run1.mcap" "$dir/run3.mcap" --topics walk/sensor/state \
  --until-tick $((ticks - 1)) >"$dir/compare3.log" 2>&1 || true
check "another noise seed gives other sensor streams (the comparison can fail)" \
  grep -q "FAIL.*walk/sensor/state: ticks 0..$((ticks - 1)) bit-identical" "$dir/compare3.log"
echo "walk determinism test passed"
rm -rf "$dir"
