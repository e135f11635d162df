#!/usr/bin/env bash
# A real walk recorded as Foxglove opens it (issue 14 item 1): the full stack in lockstep for 5 s of
# simulated time with the state publisher and the recorder of config/launch/walk_full.yaml. The official
# reader and Foxglove's decoder then check the robot model (robot_description + .urdf attachment), both
# frame trees (every URDF link; the truth tree's feet where the simulator puts them), the log channel,
# the CSV export of every channel, each layer's telemetry (walk/control/telemetry: its output equal to
# its correction at every tick), and config/foxglove/walk_layout.json against the file.
source "$(dirname "$0")/record_lib.sh"
require_conformance_tools
work=$(mktemp -d)
log="$work/launch.log"
check "the full stack walks 5 s and exits 0" walk_launch config/launch/walk_full.yaml \
  --set sim.max_sim_time_s=5 --set "recorder.output=$work/walk.mcap" --set recorder.overwrite=true >"$log" 2>&1
check "walk_export writes every channel" walk_export "$work/walk.mcap" "$work/csv"
walkctl topics >"$work/topics.txt"
check "official reader and decoder: model, frame trees, log, CSV" verify_recording "$work/walk.mcap" --foxglove \
  --csv "$work/csv" --topic-table "$work/topics.txt" --min walk/tf/ground_truth=100 --min walk/tf/estimated=100 --min walk/log=1
check "walk/log holds a line the planner printed" grep -q ',\[planner\] auto start: accepted,planner,' \
  "$work/csv/walk.log.csv"
check "every layer shows its law on walk/control/telemetry, its output equal to its correction" \
  python3 tests/system/check_telemetry.py "$work/csv"
check "the layout's panels all find their data" node "$conformance_dir/check_layout.mjs" "$work/walk.mcap" \
  config/foxglove/walk_layout.json
rm -rf "$work"
echo "foxglove recording test passed"
