#!/usr/bin/env bash
# Issue 15 item 2, secure mode through the real processes (docs/deployment.md): scripts/make-certs, then
# 1. the robot walks its 10 steps with every topic secured (walk_open_loop.yaml, lockstep, rigid robot as
#    in walk_open_loop_test.sh, recorded), and commands the same joints, tick for tick, as unsecured;
# 2. the whole stack (walk_full.yaml) standing in real time, while
#    - a participant without a certificate sees no node and cannot disable a layer;
#    - the operator identity sees every node and may disable one;
#    - an identity with the wrong permissions (a layer's) cannot send a node request or write joint
#      commands: DDS refuses the writer;
#    - a joint-command writer without a certificate is never matched by the simulator.
# Known (docs/deployment.md, "Start-up"): now and then a secured start misses a participant match that
# the lockstep roll call then names; each walk of step 1 (secured, then the unsecured one it is compared
# with, which must be complete too) starts again then (at most three times, each said), and the
# checks of step 2 ask again with a new walkctl (a new participant, new handshakes).
source "$(dirname "$0")/lib.sh"
dir=$(mktemp -d)
log="$dir/launch.log"
check "make the certificates" scripts/make-certs "$dir/sec"
export WALK_SECURITY_DIR="$dir/sec"
unset WALK_IDENTITY

open_loop() {  # open_loop NAME: one lockstep open-loop walk recorded to $dir/NAME.mcap, log $dir/NAME.log
  walk_launch config/launch/walk_open_loop.yaml --set recorder.output="$dir/$1.mcap" --set recorder.overwrite=true \
    --set sim.compliance.scale=0 --set sim.lockstep.roll_call_timeout_s=20 --duration 60 >"$dir/$1.log" 2>&1
}
# A missed match the roll call names, or a walk that stalls after it (once in a clean-clone run of 2026-12-24:
# the secured walk never reached its end; a walk takes about 10 s, so 60 s bound it).
walk_with_retries() {  # walk_with_retries NAME: open_loop NAME, again (at most three times) on a missed match
  local attempt
  for attempt in 1 2 3; do
    open_loop "$1"
    if grep -q "roll call timed out" "$dir/$1.log"; then
      echo "$1, start $attempt: $(grep -o 'roll call timed out.*' "$dir/$1.log"): starting again"
    elif ! grep -q "sim exited with code 0" "$dir/$1.log"; then
      echo "$1, start $attempt: the walk did not reach its end in 60 s; its log ends:"; tail -5 "$dir/$1.log"
      echo "starting again"
    else
      break
    fi
  done
}
walk_with_retries walk
log="$dir/walk.log"
check "secured: the roll call completed (every match made)" bash -c "! grep -q 'roll call timed out' '$log'"
check "secured: the walk ran to the simulator's end time" grep -q "sim exited with code 0" "$log"
check "secured: the recording is complete" grep -q "(0 dropped, 0 lost upstream)" "$log"
check "export the recording" bash -c "walk_export '$dir/walk.mcap' '$dir/csv' >/dev/null"
python3 tests/system/check_walk.py "$dir/csv" --final-tol 0.02 || fail "secured walk checks (numbers above)"
# Lockstep is deterministic: security must not change one joint command.
WALK_SECURITY_DIR="" walk_with_retries plain
log="$dir/plain.log"
check "unsecured: the walk ran to the simulator's end time, recorded completely" \
  bash -c "grep -q 'sim exited with code 0' '$log' && grep -q '(0 dropped, 0 lost upstream)' '$log'"
check "export the unsecured recording" bash -c "walk_export '$dir/plain.mcap' '$dir/plain' >/dev/null"
commands() { cut -d, -f3- "$1/walk.commander.joint_command.csv"; }
same_commands() {  # on a difference: how many ticks each has, the first lines that differ, the plain run's log
  cmp -s <(commands "$dir/csv") <(commands "$dir/plain") && return 0
  echo "joint commands: secured $(commands "$dir/csv" | wc -l) lines, unsecured $(commands "$dir/plain" | wc -l)"
  diff <(commands "$dir/csv") <(commands "$dir/plain") | head -4 | cut -c1-160
  echo "--- unsecured run's log:"; tail -20 "$dir/plain.log"
  return 1
}
check "secured and unsecured runs command the same joints, tick for tick" same_commands

log="$dir/standing.log"
walk_launch config/launch/walk_full.yaml --set sim.timing=realtime --set planner.auto_start_s=-1 \
  --set sim.max_sim_time_s=120 --set commander.correction_deadline_s=0.003 \
  --set recorder.output="$dir/standing.mcap" --set recorder.overwrite=true --duration 120 >"$log" 2>&1 &
launcher=$!
trap 'kill -INT $launcher 2>/dev/null; wait $launcher 2>/dev/null; rm -rf "$dir"' EXIT
operator() { WALK_IDENTITY=operator "$@"; }
check "the operator sees every node" eventually "operator walkctl list | grep -qE '^zmp_admittance +active'" 60
plain=$(env -u WALK_SECURITY_DIR walkctl list 2>&1)
check "without a certificate no node is seen" test "$(grep -cE ' (active|inactive) ' <<<"$plain")" -eq 0
check "without a certificate a layer cannot be disabled" \
  bash -c '! env -u WALK_SECURITY_DIR walkctl disable force_layer >/dev/null 2>&1'
refused=$(WALK_IDENTITY=bump_layer walkctl disable force_layer 2>&1)
check "a layer's identity may not send node requests" test $? -ne 0
check "... and says why" contains "$refused" "identity bump_layer's permissions"
played=$(WALK_IDENTITY=bump_layer walk_play "$dir/walk.mcap" --topics walk/commander/joint_command 2>&1)
check "a layer's identity may not write joint commands" test $? -ne 0
check "... DDS refuses the writer" contains "$played" "cannot create a writer on walk/commander/joint_command"
env -u WALK_SECURITY_DIR walk_play "$dir/walk.mcap" --topics walk/commander/joint_command --rate 0.2 \
  >"$dir/play.log" 2>&1 &
player=$!
sleep 3
unsecured=$(env -u WALK_SECURITY_DIR walkctl topic info walk/commander/joint_command)
check "the unauthenticated player does write joint commands (an unsecured tool sees it)" \
  contains "$unsecured" "walk_play"
check "... but the secured domain never matches it: the commander is the only writer" \
  eventually "operator walkctl topic info walk/commander/joint_command | grep -qx 'Writers: 1'" 20
kill $player 2>/dev/null
check "the operator may disable a layer" eventually "operator walkctl disable force_layer" 20
check "... and it is inactive" eventually "operator walkctl list | grep -qE '^force_layer +inactive'" 10
echo "secure mode test passed"
