#!/usr/bin/env bash
# walkctl topic info and echo --field through real processes: the echo pair (a tick source writing
# walk/sensor/state, a relay reading it and writing corrections) under walk_launch. topic info names the
# type, the QoS profile and each writer and reader as DDS discovery sees them; echo --field --once prints
# exactly the asked fields of one message; an unknown topic or field is a usage error (exit 2) that
# names the valid ones.
source "$(dirname "$0")/lib.sh"
log=$(mktemp)
walk_launch tests/system/echo_pair.launch.yaml --duration 120 >"$log" 2>&1 &
launcher=$!
trap 'kill -INT $launcher 2>/dev/null; wait $launcher; rm -f "$log"' EXIT
check "both nodes come up active" eventually "nodes_active relay source" $UP_TIMEOUT_S

# --- topic info -----------------------------------------------------------------------------------
# The participant a writer or reader belongs to, with its host and process, from discovery.
source_pid=$(walkctl list | awk '/^source +running/ {print $3}')
info_shows_endpoints() {
  local info
  info=$(walkctl topic info walk/sensor/state) || return 1
  echo "$info"
  contains "$info" "^Type: walk::msg::SensorState$" &&
    contains "$info" "^QoS profile: control loop: RELIABLE, TRANSIENT_LOCAL, KEEP_LAST 32" &&
    contains "$info" "^Writers: 1$" && contains "$info" "^  source .* pid $source_pid " &&
    contains "$info" "^Readers: [1-9]" && contains "$info" "^  relay .*guid prefix [0-9a-f.]* *host [^?]"
}
check "topic info: type, QoS and the source's writer and the relay's reader on walk/sensor/state" \
  eventually info_shows_endpoints 20
# A reader that asks only for new samples (walkctl echo) is listed with the durability it announced.
walkctl echo walk/sensor/state >/dev/null &
echo_pid=$!
trap 'kill -INT $echo_pid $launcher 2>/dev/null; wait; rm -f "$log"' EXIT
check "topic info lists a walkctl echo reader as VOLATILE" \
  eventually "walkctl topic info walk/sensor/state | grep -E '^  walkctl_$echo_pid .*\(RELIABLE, VOLATILE\)'" 20
kill -INT $echo_pid; wait $echo_pid
trap 'kill -INT $launcher 2>/dev/null; wait $launcher; rm -f "$log"' EXIT
check "topic info of a latched topic: its profile" \
  contains "$(walkctl topic info walk/node/status)" "^QoS profile: state (latched): RELIABLE, TRANSIENT_LOCAL, KEEP_LAST 1"
check "topic list is walkctl topics" test "$(walkctl topic list)" = "$(walkctl topics)"
out=$(walkctl topic info walk/no/such 2>&1); rc=$?
check "topic info: an unknown topic exits 2" test $rc -eq 2
check "topic info: the unknown topic is named with the known ones" \
  contains "$out" "unknown topic 'walk/no/such' (known: walk/sensor/state, .*walk/node/status"

# --- echo --field -------------------------------------------------------------------------------
out=$(walkctl echo walk/sensor/state --field stamp.tick --once); rc=$?
check "echo --field --once exits 0" test $rc -eq 0
check "echo --field LEAF prints exactly that field and one separator" \
  eval '[ "$(wc -l <<<"$out")" -eq 2 ] && contains "$out" "^stamp.tick: [0-9][0-9]*$" && contains "$out" "^---$"'
out=$(walkctl echo walk/sensor/state --field imu.orientation --once)
check "echo --field STRUCT prints the fields below it, in order" \
  test "$(sed -n '1,4s/:.*//p' <<<"$out" | tr '\n' ' ')" = "imu.orientation.w imu.orientation.x imu.orientation.y imu.orientation.z "
check "echo --field STRUCT prints nothing else" test "$(wc -l <<<"$out")" -eq 5
out=$(walkctl echo walk/sensor/state --field joint_position.3 --once)
check "echo --field with a dotted index is that array item" contains "$out" "^joint_position\[3\]: "
check "echo --field with an index prints only that item" test "$(wc -l <<<"$out")" -eq 2
# The relay's correction is gain * tick in feet[0].ankle_dz (gain 0.001): the fields of one message agree.
out=$(walkctl echo walk/control/correction --once)
check "echo without --field prints every field as path: value" \
  awk -F': ' '$1 == "stamp.tick" { t = $2 } $1 == "feet[0].ankle_dz" { d = $2 } $1 == "com_offset.z" { z = 1 }
              END { exit !(t > 0 && d == t * 0.001 && z) }' <<<"$out"
out=$(walkctl echo walk/sensor/state --field imu.orient --once 2>&1); rc=$?
check "echo: an unknown field exits 2" test $rc -eq 2
check "echo: the unknown field is named with the fields next to it" \
  contains "$out" "no field 'imu.orient' in walk/sensor/state (walk::msg::SensorState); fields there: imu.orientation, imu.angular_velocity"
out=$(walkctl echo walk/no/such --once 2>&1); rc=$?
check "echo: an unknown topic exits 2" eval '[ $rc -eq 2 ] && contains "$out" "unknown topic '"'"'walk/no/such'"'"'"'

# --- completion ---------------------------------------------------------------------------------
check "completion: topic subcommands" completes "walkctl topic in" info
check "completion: topic info TOPIC" completes "walkctl topic info walk/sensor/st" walk/sensor/state
check "completion: echo --field" completes "walkctl echo walk/sensor/state --fi" --field
check "completion: the fields of a live topic" completes "walkctl echo walk/sensor/state --field imu.orientation." \
  imu.orientation.w
echo "walkctl_topic: all checks passed"
