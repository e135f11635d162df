#!/usr/bin/env bash
# Issue 15 item 3, the stack across two hosts (docs/deployment.md). The robot host runs
# config/launch/robot_host.yaml (driver, planner, layers, commander; real time) and a Fast DDS discovery
# server; the operator host (walk_record, walkctl) speaks UDP only and finds the robot through the
# server: no multicast. Shared memory stays within the robot host. Two setups, each with a fault on the
# operator's side while the robot walks:
#   loopback: both sides on this machine over 127.0.0.1 (no privilege needed); the operator's processes
#             are frozen for 2 s (SIGSTOP: they stop reading and acknowledging, as behind a dead link);
#   netns:    two network namespaces joined by a veth pair, the link down for 2 s (skipped, and said so,
#             where namespaces are not permitted).
# Each must show: the operator sees every robot node; the robot walks on through the fault (no fall, the
# walk ends on its plan: the operator's own recording); walkctl and the recorder recover after it; once
# the robot, the recorder and the server have stopped, no shared-memory file of theirs is left.
source "$(dirname "$0")/lib.sh"
dir=$(mktemp -d)
port=$((11000 + ${WALK_DOMAIN_ID:-0}))
unset WALK_SECURITY_DIR WALK_TRANSPORT ROS_DISCOVERY_SERVER
pids=()
netns=()
cleanup() {
  for pid in "${pids[@]}"; do kill -CONT "$pid" 2>/dev/null; kill -INT "$pid" 2>/dev/null; done
  wait 2>/dev/null
  for ns in "${netns[@]}"; do ip netns del "$ns" 2>/dev/null; done
  rm -rf "$dir"
}
trap cleanup EXIT

# variant NAME SERVER_IP FAULT ROBOT_PREFIX OPERATOR_PREFIX: the prefixes run a command on that side.
variant() {
  local name=$1 server_ip=$2 fault=$3 robot=$4 operator=$5 out="$dir/$1"
  local shm_before
  shm_before=$(fastdds_shm)
  mkdir -p "$out"
  export ROS_DISCOVERY_SERVER="$server_ip:$port"
  $robot walk_discovery_server --address "$server_ip" --port "$port" >"$out/server.log" 2>&1 &
  pids+=($!)
  log="$out/robot.log"
  $robot walk_launch config/launch/robot_host.yaml --set sim.max_sim_time_s=20 --duration 90 >"$log" 2>&1 &
  local robot_launch=$!
  pids+=($robot_launch)
  WALK_TRANSPORT=udp $operator walk_record --set output="$out/operator.mcap" --set overwrite=true \
    >"$out/recorder.log" 2>&1 &
  local recorder=$!
  pids+=($recorder)
  local sees="WALK_TRANSPORT=udp $operator walkctl list | grep -qE '^commander +active'"
  check "$name: the operator sees the robot's nodes through the discovery server" eventually "$sees" 40
  walking() { WALK_TRANSPORT=udp $operator walkctl echo walk/planner/reference --once --field step_index |
    grep -qE 'step_index: [2-9]'; }
  check "$name: the robot walks (second step)" eventually walking 40
  $fault 2
  check "$name: after the fault the operator sees the robot again" eventually "$sees" 20
  wait $robot_launch
  check "$name: the robot's run ended by the simulator's end time" grep -q "sim exited with code 0" "$log"
  kill -INT $recorder
  wait $recorder
  check "$name: the recorder closed its file" grep -q "walk_record: closed" "$out/recorder.log"
  grep "lost upstream" "$out/recorder.log" | tail -1
  check "$name: export the operator's recording" bash -c "walk_export '$out/operator.mcap' '$out/csv' >/dev/null"
  local last
  last=$(tail -1 "$out/csv/walk.sensor.state.csv" | cut -d, -f4)
  check "$name: the recorder recorded to the end of the run after the fault (last tick at $last s)" \
    python3 -c "import sys; sys.exit(float('$last') < 19.0)"
  # No fall, and the walk ended on its plan: the robot did not wait for the operator.
  python3 tests/system/check_walk.py "$out/csv" --final-tol 0.10 || fail "$name: walk checks (numbers above)"
  kill -INT "${pids[0]}" 2>/dev/null
  wait "${pids[0]}"
  pids=()
  # The server maps every client's port, so it is the one to remove them when it stops (the launcher
  # could not after its run): files a normal stop left behind are new, and used by no live process.
  local left
  left=$(comm -13 <(echo "$shm_before") <(fastdds_shm) | grep -v '^$' | unused_shm)
  check "$name: no shared-memory file is left after the stop" test -z "$left"
}

# Loopback: the operator side frozen for $1 s.
freeze_operator() {
  local recorder=${pids[2]}
  kill -STOP "$recorder"
  sleep "$1"
  kill -CONT "$recorder"
  echo "operator side frozen for $1 s"
}
variant loopback 127.0.0.1 freeze_operator "" ""

robot_ns=walk_robot_$$ operator_ns=walk_operator_$$
if ! ip netns add "$robot_ns" 2>/dev/null; then
  echo "skip: netns variant: network namespaces are not permitted here (ip netns add failed)"
  echo "two-hosts test passed (loopback only)"
  exit 0
fi
netns+=("$robot_ns")
ip netns add "$operator_ns" && netns+=("$operator_ns") || fail "a second network namespace"
subnet="10.77.$((${WALK_DOMAIN_ID:-0} % 250))"
check "a veth pair between the namespaces" ip link add "wr$$" type veth peer name "wo$$"
ip link set "wr$$" netns "$robot_ns" && ip link set "wo$$" netns "$operator_ns" || fail "move the veth ends"
ip -n "$robot_ns" addr add "$subnet.1/24" dev "wr$$" && ip -n "$operator_ns" addr add "$subnet.2/24" dev "wo$$" ||
  fail "addresses"
for ns in "$robot_ns" "$operator_ns"; do ip -n "$ns" link set lo up; done
ip -n "$robot_ns" link set "wr$$" up && ip -n "$operator_ns" link set "wo$$" up || fail "links up"
# The operator's link down for $1 s.
link_down() {
  ip -n "$operator_ns" link set "wo$$" down
  sleep "$1"
  ip -n "$operator_ns" link set "wo$$" up
  echo "operator link down for $1 s"
}
variant netns "$subnet.1" link_down "ip netns exec $robot_ns" "ip netns exec $operator_ns"
echo "two-hosts test passed (loopback and network namespaces)"
