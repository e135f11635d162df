#!/usr/bin/env bash
# (d) A NaN command and an out-of-range command are rejected as a whole and counted (walkctl shows
# rejected_inputs), and the robot keeps standing (pelvis height band from the ground truth). The run
# is stopped with Ctrl-C once the checks are done. Also: the PD stiffness scale is a live parameter.
source "$(dirname "$0")/sim_lib.sh"
dir=$(mktemp -d)
csv="$dir/reject.csv"
log="$dir/launch.log"  # shown by fail()
walk_launch tests/system/sim_reject.launch.yaml --duration 120 --set probe.csv="$csv" >"$log" 2>&1 &
launcher=$!
trap 'kill -INT $launcher 2>/dev/null; wait $launcher; rm -rf "$dir"' EXIT
check "sim is listed active" eventually "walkctl list | tee /dev/stderr | grep -E '^sim +active'" 40
check "both bad commands counted as rejected inputs (walkctl get)" eventually "walkctl get sim | grep -q 'rejected 2 '" 40
check "walkctl list shows them in the REJECTED column" eventually "walkctl list | awk '/^sim / { exit !(\$5 == 2) }'" 10
walkctl get sim
# walkctl discovers nodes within a settle time; on a loaded machine a call can miss the busy sim, so
# each check may retry.
check "sim parameters are live over DDS" eventually "walkctl get sim | grep -q 'stiffness_scale = 1 '" 10
check "stiffness scale set live" eventually "walkctl set sim stiffness_scale 0.5 | grep -q 'set stiffness_scale'" 10
check "out-of-range stiffness scale refused" \
  eventually "walkctl set sim stiffness_scale 10 2>&1 | grep -q 'outside \[0.2, 5\]'" 10
check "status shows the new scale" eventually "walkctl get sim | grep -q 'stiffness_scale = 0.5 '" 10
check "sim keeps ticking after the rejections" eventually "walkctl list | awk '/^sim / { exit !(\$4 > 800) }'" 40
kill -INT $launcher
wait $launcher
trap 'rm -rf "$dir"' EXIT
grep -q "sim exited with code 0" "$dir/launch.log" || { cat "$dir/launch.log" >&2; fail "sim did not finish"; }
check "the sim logged why it refused them" grep -q "rejected a command: joint command is not finite" "$dir/launch.log"
check "... and the range violation" grep -q "outside the URDF joint range" "$dir/launch.log"
cat "$csv.summary"
check "probe recorded past both bad ticks" test "$(summary_value "$csv" last_tick)" -ge 800
check "pelvis height stays within 0.7383 +- 0.01 m throughout" \
  csv_awk "$csv" '{ z = $c["base_z"]; if (z < 0.7283 || z > 0.7483) bad++ } END { exit bad > 0 }'
check "no NaN reached a joint" csv_awk "$csv" '{ for (j = 0; j < 12; j++) if ($c["q" j] != $c["q" j] + 0) bad++ } END { exit bad > 0 }'
echo "sim reject system test passed"
