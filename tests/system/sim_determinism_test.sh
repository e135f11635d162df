#!/usr/bin/env bash
# (c) Two lockstep runs of the same scenario (sensor noise on, same seed) give bit-identical sensor
# streams: the hold commander, which by the protocol sees every tick, hashes the raw bits of every
# field of every tick (the hashes must be equal), and the probe CSVs (%.17g, sensor and ground truth)
# agree on every tick both recorded (the probe may miss some: KEEP_LAST 1).
source "$(dirname "$0")/sim_lib.sh"
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
for run in 1 2; do
  run_launch "$dir/launch$run.log" tests/system/sim_standing.launch.yaml --duration 120 \
    --set sim.max_sim_time_s=3 --set sim.scenario=config/scenarios/two_wedges.yaml --set probe.csv="$dir/run$run.csv" \
    --set hold_commander.stream_hash_file="$dir/hash$run.txt"
  cat "$dir/hash$run.txt"
done
# Join on the tick column; print the number of common ticks and of differing rows.
read -r common differing < <(awk -F, 'FNR == 1 { next } NR == FNR { row[$1] = $0; next }
  ($1 in row) { n++; if (row[$1] != $0) d++ } END { print n + 0, d + 0 }' "$dir/run1.csv" "$dir/run2.csv")
echo "common ticks: $common, differing: $differing"
check "the commander saw all 601 ticks in run 1" grep -q "ticks=601 last_tick=600 " "$dir/hash1.txt"
check "the two sensor streams hash the same (every tick, every field, bit for bit)" cmp "$dir/hash1.txt" "$dir/hash2.txt"
check "the probe CSVs have at least 100 ticks in common" test "$common" -ge 100
check "every common tick is bit-identical" test "$differing" -eq 0
check "the streams carry noise (consecutive knee readings differ)" \
  csv_awk "$dir/run1.csv" '{ if (NR > 2 && $c["q3"] != prev) changed++; prev = $c["q3"] } END { exit changed < 100 }'
run_launch "$dir/launch3.log" tests/system/sim_standing.launch.yaml --duration 120 \
  --set sim.max_sim_time_s=3 --set sim.scenario=config/scenarios/two_wedges.yaml --set sim.seed=2 \
  --set probe.csv="$dir/run3.csv" --set hold_commander.stream_hash_file="$dir/hash3.txt"
check "another noise seed gives another hash (the comparison can fail)" bash -c "! cmp -s '$dir/hash1.txt' '$dir/hash3.txt'"
echo "sim determinism system test passed"
