#!/usr/bin/env bash
# (c) Two lockstep runs of the same scenario (sensor noise on, same seed) give bit-identical sensor
# and ground-truth streams: the probe CSVs (%.17g, every field) agree on every tick both recorded.
source "$(dirname "$0")/sim_lib.sh"
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
for run in 1 2; do
  run_launch "$dir/launch$run.log" tests/system/sim_standing.launch.yaml --duration 120 \
    --set sim.max_sim_time_s=3 --set sim.scenario=config/scenarios/two_wedges.yaml --set probe.csv="$dir/run$run.csv"
  cat "$dir/run$run.csv.summary"
done
# Join on the tick column; print the number of common ticks and of differing rows.
read -r common differing < <(awk -F, 'FNR == 1 { next } NR == FNR { row[$1] = $0; next }
  ($1 in row) { n++; if (row[$1] != $0) d++ } END { print n + 0, d + 0 }' "$dir/run1.csv" "$dir/run2.csv")
echo "common ticks: $common, differing: $differing"
check "both runs recorded nearly all 601 ticks in common" test "$common" -ge 590
check "every common tick is bit-identical" test "$differing" -eq 0
check "the streams carry noise (consecutive knee readings differ)" \
  csv_awk "$dir/run1.csv" '{ if (NR > 2 && $c["q3"] != prev) changed++; prev = $c["q3"] } END { exit changed < 100 }'
echo "sim determinism system test passed"
