#!/usr/bin/env bash
# The recorder, player and exporter through real processes:
#  (a) a launch file runs the echo source and relay with walk_record; the official reader checks the
#      file and Foxglove's decoder decodes every message (ticks, relay's ankle_dz == gain * tick,
#      node names), and walk_export's CSV files hold exactly the decoded fields;
#  (b) every tick the source sent after the recorder joined is in the file (contiguous up to the
#      source's final last_tick) and the recorder's drop counter is 0;
#  (c) walk_play replays the file while a second recorder records: same payloads, topic by topic;
#  (d) a recorder killed with SIGKILL leaves a .tmp that its restarted successor recovers into a
#      file the official reader accepts.
source "$(dirname "$0")/record_lib.sh"
require_conformance_tools
work=$(mktemp -d)
pids=()
cleanup() { for p in "${pids[@]}"; do kill -INT "$p" 2>/dev/null; wait "$p" 2>/dev/null; done; }
trap cleanup EXIT
# launch_recorded NAME FILE: walk_launch FILE in the background, recording into $work/NAME.mcap; $launcher
# and $pids follow it, $log (shown by fail()) is its output.
launch_recorded() {
  log="$work/$1_launch.log"
  walk_launch "$2" --duration 120 --set recorder.output="$work/$1.mcap" >"$log" 2>&1 &
  launcher=$!
  pids=($launcher)
}

# --- (a) + (b): record the echo pair ---------------------------------------------------------------
launch_recorded echo tests/system/record_echo.launch.yaml
check "recorder, source and relay come up active" eventually "nodes_active recorder source relay" $UP_TIMEOUT_S
sleep 3
check "the source is stopped through the launcher" contains "$(walkctl stop source)" "stopping source"
check "the source is gone" eventually "! walkctl list | sed '/^$/q' | grep -q '^source '" 10
sleep 1  # the relay's last corrections and the source's final status reach the recorder
out=$(walkctl get recorder)
echo "$out" | head -3
check "the recorder's drop counter is 0" grep -Eq '^recorder: active .*rejected 0 ' <<<"$out"
check "the recorder counts SensorState messages" grep -Eq 'n/sensor/state = [1-9][0-9]+ ' <<<"$out"
kill -INT $launcher
wait $launcher
pids=()
cat "$work/echo_launch.log"
check "the recording was closed (renamed from .tmp)" test -f "$work/echo.mcap" -a ! -e "$work/echo.mcap.tmp"
check "walk_export writes CSV files" walk_export "$work/echo.mcap" "$work/echo_csv"
walkctl topics >"$work/topics.txt"
check "official reader: structure, every message decoded, values, CSV" verify_recording "$work/echo.mcap" \
  --nodes launcher,recorder,source,relay --recorder recorder --source source --relay relay --gain 0.001 \
  --csv "$work/echo_csv" --min walk/launcher/status=5 --topic-table "$work/topics.txt"

# --- (c): round trip through walk_play --------------------------------------------------------------
walk_record --name recorder2 --set output="$work/replay.mcap" >"$work/recorder2.log" 2>&1 &
recorder2=$!
pids=($recorder2)
check "the second recorder comes up" eventually "nodes_active recorder2" $UP_TIMEOUT_S
sleep 1
check "walk_play --fast replays every message, acknowledged" walk_play "$work/echo.mcap" --fast --topics '*'
kill -INT $recorder2
wait $recorder2
pids=()
cat "$work/recorder2.log"
check "the replay's recording reads back" verify_recording "$work/replay.mcap" --recorder recorder2
check "replayed payloads equal the recorded ones, per topic and in order" compare_recordings \
  "$work/echo.mcap" "$work/replay.mcap" --ignore-status-of recorder2

# --- (d): SIGKILL, then recovery by the next recorder ------------------------------------------------
launch_recorded killed tests/system/record_kill.launch.yaml
check "recorder and source come up" eventually "nodes_active recorder source" $UP_TIMEOUT_S
sleep 3
recorder_pid=$(walkctl list | awk '/^recorder +running/ {print $3}')
check "the recorder's pid is known" test -n "$recorder_pid"
check "a recording in progress is a .tmp file" test -f "$work/killed.mcap.tmp" -a ! -e "$work/killed.mcap"
killed_ports=$(shm_ports_of "$recorder_pid")
check "the recorder holds shared-memory ports" test -n "$killed_ports"
kill -KILL "$recorder_pid"
check "the launcher restarts the killed recorder" eventually "walkctl list | grep -E '^recorder +running +[0-9]+ +1 +137'" $UP_TIMEOUT_S
check "the restarted recorder recovered the killed one's file" eventually "test -f '$work/killed.mcap'" 10
check "and records to the next free name" eventually "test -f '$work/killed-1.mcap.tmp'" 10
successor_pid=$(walkctl list | awk '/^recorder +running/ {print $3}')
# A process that takes a dead one's port stays deaf to every peer still mapping the old segment
# (src/walk_runtime/include/walk_runtime/participant_id.hpp): the successor must take fresh ports.
check "the successor takes none of the killed recorder's shared-memory ports" \
  test -z "$(comm -12 <(echo "$killed_ports") <(shm_ports_of "$successor_pid"))"
check "the successor records the source" eventually \
  "walkctl get recorder | grep -Eq 'n/sensor/state = [0-9]{3,} '" 30
kill -INT $launcher
wait $launcher
pids=()
cat "$work/killed_launch.log"
check "no .tmp is left" test ! -e "$work/killed.mcap.tmp" -a ! -e "$work/killed-1.mcap.tmp"
check "the recovered file passes the official reader" verify_recording "$work/killed.mcap" --min walk/sensor/state=100
check "the successor's file passes too" verify_recording "$work/killed-1.mcap" --min walk/sensor/state=50
rm -rf "$work"
echo "record system test passed"
