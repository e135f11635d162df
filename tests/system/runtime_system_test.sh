#!/usr/bin/env bash
# The runtime through real processes: a launch file starts a tick source and a relay; walkctl lists
# them, disables and re-enables the relay (its corrections follow), sets a parameter live (range
# checked), stops and restarts the relay through the launcher, and after a SIGKILL the launcher restarts
# it by policy. At the end nothing of ours is left in /dev/shm.
source "$(dirname "$0")/lib.sh"
shm_before=$(fastdds_shm)
# Numbers on walkctl's command line are checked, at once and before any DDS work.
refused() {  # refused OPTION ARGS...: exit 2, the shared error shape naming OPTION
  local option=$1 out; shift
  out=$(walkctl "$@" 2>&1); local rc=$?
  [ $rc -eq 2 ] && contains "$out" "walkctl: error: $option: expected a number" && contains "$out" "Run with --help"
}
check "walkctl refuses --count abc" refused --count echo walk/sensor/state --count abc
check "walkctl refuses walk step-length abc" refused METRES walk step-length abc
# A process that refuses its configuration (exit 2) is not restarted, even under restart: on_failure.
bad_log=$(mktemp)
walk_launch tests/system/echo_pair.launch.yaml --set relay.rate_hz=-5 --duration 3 >"$bad_log" 2>&1
check "a refused configuration is reported and not restarted" grep -q "relay refused its configuration (exit 2): not restarted" "$bad_log"
check "the misconfigured relay was started once" test "$(grep -c 'started relay' "$bad_log")" -eq 1
# A process that cannot stay up is retried restart_limit times (backing off), then given up on.
printf 'processes:\n  - {name: crashing, executable: false, restart: on_failure, restart_delay_s: 0.05, restart_limit: 2}\n' \
  >"$bad_log.launch.yaml"
walk_launch "$bad_log.launch.yaml" --duration 4 >"$bad_log" 2>&1
check "a process failing at once is given up after restart_limit restarts" \
  grep -q "crashing failed 3 times in a row within 10 s of its start: not restarted (restart_limit 2)" "$bad_log"
check "it was started 3 times (once, then 2 restarts)" test "$(grep -c 'started crashing' "$bad_log")" -eq 3
rm -f "$bad_log" "$bad_log.launch.yaml"
log=$(mktemp)
walk_launch tests/system/echo_pair.launch.yaml --duration 60 >"$log" 2>&1 &
launcher=$!
trap 'kill -INT $launcher 2>/dev/null; wait $launcher' EXIT

check "both nodes come up active" eventually "nodes_active relay source" $UP_TIMEOUT_S
# Bash completion (installed with walk_tools): commands, topics, and nodes and parameters from the graph.
check "completion: commands" completes "walkctl hz" hz
check "completion: topics" completes "walkctl echo walk/sensor/st" walk/sensor/state
check "completion: node names from the live graph" eventually 'completes "walkctl disable rel" relay' 10
check "completion: parameters of a node" eventually 'completes "walkctl set relay ga" gain' 10
# The rate is measured over each 0.5 s heartbeat window; the first window may predate the first tick.
near_100hz() { walkctl list | awk '/^source/ { exit !($3 > 80 && $3 < 120) }'; }
check "source runs near 100 Hz" eventually near_100hz 10

relay_answer() {  # echo prints path: value lines (the field walker's paths, as walk_export's columns)
  walkctl echo walk/control/correction --count 1 | awk -F': ' '
    $1 == "stamp.tick" { t = $2 } $1 == "feet[0].ankle_dz" { d = $2 } END { exit !(t > 0 && d == t * 0.001) }'
}
check "relay answers ticks with gain * tick" eventually relay_answer 10

hz_near_100() {  # walkctl hz: the average and the period's spread, as ros2 topic hz prints them
  walkctl hz walk/control/correction --window 1 | awk '
    /average rate/ { rate = $4 } /period min/ { min = $3; max = $6 }
    END { exit !(rate > 80 && rate < 120 && min > 0 && max >= min) }'
}
check "walkctl hz reports the rate and the period's min and max" eventually hz_near_100 10
check "walkctl echo --once prints one message" eventually "[ \$(walkctl echo walk/control/correction --once | grep -c '^stamp.tick: ') -eq 1 ]" 10

check "disable is acknowledged" contains "$(walkctl disable relay)" "state inactive"
check "an inactive relay sends zero" eventually "walkctl echo walk/control/correction --count 1 | grep -q '^feet\[0\]\.ankle_dz: 0$'" 5
check "status reads back inactive" contains "$(walkctl get relay)" "relay: inactive"
check "enable is acknowledged" contains "$(walkctl enable relay)" "state active"

out=$(walkctl set relay gain 500; echo "rc=$?")
check "out-of-range set is refused with the range" contains "$out" "gain: 500 is outside \[0, 100\]"
check "refused set exits non-zero" contains "$out" "rc=1"
check "live set is applied" contains "$(walkctl set relay gain 0.002)" "set gain"
check "status shows the new value" contains "$(walkctl get relay)" "gain = 0.002 m per tick"
check "walkctl params shows unit, range, live and description" \
  contains "$(walkctl params relay)" "gain *0.002 *m per tick *\[0, 100\] *yes *ankle_dz per tick"
dump="$(mktemp).yaml"
walkctl param dump relay >"$dump"
check "walkctl param dump writes the value as YAML" grep -q "^gain: 0.002  # m per tick" "$dump"
walk_echo_node --name relay_copy --config "$dump" --set role=relay >/dev/null 2>&1 &
copy=$!
check "a node started from the dump has the dumped value" \
  eventually "walkctl get relay_copy | grep -q 'gain = 0.002'" $UP_TIMEOUT_S
kill -INT $copy; wait $copy; rm -f "$dump"

out=$(walkctl enable nobody 2>&1; echo "rc=$?")
check "unknown node: clear message" contains "$out" "no node named 'nobody'"
check "unknown node: exit 2" contains "$out" "rc=2"

check "stop through the launcher" contains "$(walkctl stop relay)" "stopping relay"
check "relay is gone from the node list" eventually "! walkctl list | sed '/^$/q' | grep -q '^relay '" 10
check "launcher reports it stopped" contains "$(walkctl list)" "relay            stopped"
check "start through the launcher" contains "$(walkctl start relay)" "started relay"
check "relay is back" eventually "nodes_active relay" $UP_TIMEOUT_S

# The launcher's process table (published every 0.2 s) may lag the node table.
relay_pid_now() { walkctl list | awk '/^relay +running/ {print $3; exit}'; }
check "the launcher lists the relay as running" eventually '[ -n "$(relay_pid_now)" ]' 10
relay_pid=$(relay_pid_now)
kill -KILL "$relay_pid"
check "a killed relay is restarted by policy" eventually "walkctl list | grep -E '^relay +running +[0-9]+ +1 +137'" $UP_TIMEOUT_S

kill -INT $launcher
wait $launcher
trap - EXIT
check "launcher stopped its processes in order" grep -q "stopping all processes" "$log"
# A process still exiting removes its own files a moment later: allow it 5 s, then nothing may be left.
# Files some live process uses (another run on the same machine) are not left behind.
new_shm() { comm -13 <(echo "$shm_before") <(fastdds_shm) | grep -v '^$' | unused_shm; }
no_new_shm() { [ -z "$(new_shm)" ]; }
if ! eventually no_new_shm 5; then
  echo "left behind:" >&2; new_shm | sed 's/^/  /' >&2
  ls -l --time-style=+%T.%N /dev/shm >&2
  fail "no Fast DDS shared memory left behind (even after the SIGKILL)"
fi
echo "ok: no Fast DDS shared memory left behind (even after the SIGKILL)"
echo "runtime system test passed"
