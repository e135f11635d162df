#!/usr/bin/env bash
# (b) Both feet come down onto a 2.5 cm 10 deg wedge (lockstep, 1 kHz): every published bump
# compression matches the terrain geometry (ideal ramp + ground, computed by the probe from the
# ground-truth foot pose alone) within 1 mm, including readings in travel over the incline.
source "$(dirname "$0")/sim_lib.sh"
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
csv="$dir/wedge.csv"
run_launch "$dir/launch.log" tests/system/sim_wedge.launch.yaml --duration 120 --set probe.csv="$csv"
cat "$csv.summary"
check "probe saw the run (1501 ticks)" test "$(summary_value "$csv" rows)" -ge 1450
check "readings in travel (corner 0.5-19.5 mm from the surface) were compared" \
  test "$(summary_value "$csv" bump_in_travel)" -ge 50
check "some of them over the incline (differ from flat ground by > 1 mm)" \
  test "$(summary_value "$csv" bump_on_obstacle)" -ge 20
check "published bump compressions match the geometry within 1 mm" \
  awk -v e="$(summary_value "$csv" bump_max_error_m)" 'BEGIN { exit !(e <= 0.001) }'
check "the feet end up on the wedge: front corners pressed less than fully, toe up" \
  csv_awk "$csv" 'END { exit !($c["f1_bA"] > 0.0 && $c["foot1_qy"] < -0.01) }'
echo "sim bump wedge system test passed"
