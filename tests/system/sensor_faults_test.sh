#!/usr/bin/env bash
# Sensor faults injected by the simulator (issue 13 item 2; docs/decisions.md "Sensor faults"), through
# the full stack in lockstep (deterministic), recorded and judged from the recording:
#  A: r_B dead, l_C stuck, spikes on both F/T;  B: r_A noisy, l_B dropping out, a left F/T bias, IMU drift.
# Each set walks on flat ground (no fall, 10 steps) and on a wedge course (tests/system/sensor_faults_wedge.yaml:
# the faulted stack must not fall earlier than the healthy one by more than 1 s, or than 11 s of the 12 s
# walk where the healthy one does not fall, as since the landing settle (2026-12-25); set B there without
# its IMU drift and F/T bias, see below). Each
# layer must have reported what it can see: the bump and ankle layers the corners, the force layer spikes
# and the bias, the ZMP and ankle layers the IMU drift. With no fault, until the healthy robot falls, no
# layer reports one. Last, a live fault: walkctl set sim fault_bump_stuck 2 (r_B) mid-walk.
source "$(dirname "$0")/lib.sh"
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
A=(--set 'sim.faults.bump_dead=[r_B]' --set 'sim.faults.bump_stuck=[l_C]' --set 'sim.faults.ft_spike_rate=[0.05,0.05]'
   --set force_layer.hold_ft_spikes=true)  # held (off by default: docs/decisions.md, "Sensor faults")
B_HANDLED=(--set 'sim.faults.bump_noisy=[r_A]' --set 'sim.faults.bump_dropping=[l_B]')
B=("${B_HANDLED[@]}" --set 'sim.faults.ft_bias_n=[0,100]' --set 'sim.faults.imu_drift_rad_per_s=[0,0.01,0]')
WEDGE=(--set sim.scenario=tests/system/sensor_faults_wedge.yaml)
# walk NAME ARGS...: one lockstep walk of 12 s, recorded and exported to $dir/NAME.
walk() {
  local name=$1; shift
  log="$dir/$name.log"
  walk_launch config/launch/walk_full.yaml --set recorder.output="$dir/$name.mcap" --set recorder.overwrite=true \
    --set sim.max_sim_time_s=12 --duration 300 "$@" >"$log" 2>&1 || fail "$name: walk_launch"
  grep -q "sim exited with code 0" "$log" || fail "$name: the simulator did not reach its end time"
  walk_export "$dir/$name.mcap" "$dir/$name" >/dev/null || fail "$name: export"
}
judge() { local name=$1; shift; echo "-- $name"; python3 tests/system/check_sensor_faults.py "$dir/$name" "$@"; }
BUMP_A=(--reports bump_layer "r_B frozen" --reports bump_layer "l_C frozen" --reports ankle_orientation "r_B frozen")
FORCE_A=(--reports force_layer "r_ft spikes" --reports force_layer "l_ft spikes")
BUMP_B=(--reports bump_layer "r_A noisy" --reports bump_layer "l_B dropping out" --reports ankle_orientation "r_A noisy")
OTHER_B=(--reports force_layer "l_ft bias (not removed)" --reports zmp_admittance "imu drift"
         --reports ankle_orientation "imu drift")

walk wedge_healthy "${WEDGE[@]}"
healthy_fall=$(python3 scripts/walk_metrics.py "$dir/wedge_healthy" --json | python3 -c 'import json,sys; print(json.load(sys.stdin)["fell_at_s"] or 12)')
# (The force layer is not asked: its spike check fires while the healthy robot stumbles before its fall.)
check "no fault, wedge: the bump, ankle and ZMP layers report no sensor fault" judge wedge_healthy --not-before-s 0 \
  --quiet bump_layer --quiet ankle_orientation --quiet zmp_admittance
# 1 s of margin. Set B's IMU drift (4 deg of pitch by 7 s) is reported, not corrected, and costs this course
# by itself (alone it falls at 7.8 s, the healthy stack at 9.6 s; 2026-12-22): so on the wedge set B runs
# without it, the faults the layers work around, and the drift is judged on flat ground. So is the left F/T's
# 100 N bias (reported, not removed): since the stance law (2026-12-24) the healthy stack crosses more of
# this course (falls at 11.2 s; no fall since the landing settle) and the bias alone costs it (8.4-8.7 s);
# noisy and dropping corners alone do not (no fall).
not_before=$(python3 -c "print($healthy_fall - 1.0)")
walk flat_a "${A[@]}"
check "A on flat ground: walks on, dead and stuck corners excluded, spikes held" judge flat_a "${BUMP_A[@]}" "${FORCE_A[@]}"
walk wedge_a "${A[@]}" "${WEDGE[@]}"
check "A on the wedge course: no earlier fall than without faults ($healthy_fall s)" judge wedge_a \
  --not-before-s "$not_before" "${BUMP_A[@]}" "${FORCE_A[@]}"
walk flat_b "${B[@]}"
check "B on flat ground: walks on, noisy and dropping corners excluded, bias and drift reported" judge flat_b \
  "${BUMP_B[@]}" "${OTHER_B[@]}"
walk wedge_b "${B_HANDLED[@]}" "${WEDGE[@]}"
check "B without the IMU drift and the F/T bias on the wedge course: no earlier fall than without faults" \
  judge wedge_b --not-before-s "$not_before" "${BUMP_B[@]}"

# Live: a corner sticks mid-walk (lockstep, so the walk waits for nobody; 16 s leave time for walkctl).
log="$dir/live.log"
walk_launch config/launch/walk_full.yaml --set recorder.output="$dir/live.mcap" --set recorder.overwrite=true \
  --set sim.max_sim_time_s=16 --duration 300 >"$log" 2>&1 &
launcher=$!
trap 'kill -INT $launcher 2>/dev/null; wait $launcher; rm -rf "$dir"' EXIT
walking() { [ "$(walkctl echo walk/sensor/state --field stamp.tick --once | awk '{print $2}')" -gt 400 ]; }
check "live: the walk is under way" eventually walking $UP_TIMEOUT_S
check "live: walkctl set sim fault_bump_stuck 2 (r_B)" contains "$(walkctl set sim fault_bump_stuck 2)" "set fault_bump_stuck"
wait $launcher
trap 'rm -rf "$dir"' EXIT
grep -q "sim exited with code 0" "$log" || fail "live: the simulator did not reach its end time"
walk_export "$dir/live.mcap" "$dir/live" >/dev/null || fail "live: export"
check "live: walks on, the sim shows the fault, the bump layer excludes the corner" judge live \
  --shows sim "injected faults: r_B stuck" --reports bump_layer "r_B frozen"
echo "sensor faults test passed"
