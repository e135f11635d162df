#!/usr/bin/env bash
# (b) Both feet come down onto a 2.5 cm 10 deg wedge (lockstep, 1 kHz): every published bump
# compression matches the terrain geometry (ideal ramp + ground, computed by the probe from the
# ground-truth foot pose alone) within 1 mm, including readings in travel over the incline.
source "$(dirname "$0")/sim_lib.sh"
run_probe wedge tests/system/sim_wedge.launch.yaml 120
# KEEP_LAST 1 control-loop QoS: at 1 kHz lockstep (several thousand ticks per wall second) a reader
# that does not gate the sim misses some ticks; half of them is plenty for the check.
check "probe saw the touchdown from its start" test "$(summary_value "$csv" first_tick)" -le 10
check "... and at least half of its 301 ticks" test "$(summary_value "$csv" rows)" -ge 150
check "readings in travel (corner 0.5-19.5 mm from the surface) were compared" \
  test "$(summary_value "$csv" bump_in_travel)" -ge 100
check "some of them over the incline (differ from flat ground by > 1 mm)" \
  test "$(summary_value "$csv" bump_on_obstacle)" -ge 20
check "published bump compressions match the geometry within 1 mm" \
  awk -v e="$(summary_value "$csv" bump_max_error_m)" 'BEGIN { exit !(e <= 0.001) }'
check "after 0.3 s the feet are toe down 3-7 deg, heels on the incline (rear corners partly pressed)" \
  csv_awk "$csv" 'END { a = 2 * atan2($c["foot1_qy"], $c["foot1_qw"]) * 57.2958; exit !($c["f1_bC"] > 0.001 && $c["f1_bC"] < 0.0195 && a > 3 && a < 7 && $c["f1_bA"] > 0.019) }'
echo "sim bump wedge system test passed"
