#!/usr/bin/env bash
# Every process shape refuses a bad configuration the same way (issue 11, one lifecycle): it exits 2
# (the launcher does not restart that), prints the file, the key and what was expected, and reports it
# over DDS as its status (fault counted, the error as its message), where walkctl and the launcher see it.
source "$(dirname "$0")/lib.sh"
dir=$(mktemp -d)
refuses() {  # refuses NAME EXPECTED_TEXT EXECUTABLE ARGS...
  local name=$1 expected=$2; shift 2
  timeout 20 walkctl echo walk/node/status >"$dir/$name.status" 2>&1 &
  local echo_pid=$!
  sleep 2  # the echo has matched the status topic
  "$@" >"$dir/$name.out" 2>&1
  local rc=$?
  eventually "grep -q 'message: .*$expected' '$dir/$name.status'" 10
  kill "$echo_pid" 2>/dev/null
  wait "$echo_pid" 2>/dev/null
  check "$name: a refused configuration exits 2 (got $rc)" test "$rc" -eq 2
  check "$name: the error names the key and the expectation" grep -q "$expected" "$dir/$name.out"
  check "$name: the status over DDS carries the error and a fault" python3 - "$dir/$name.status" "$name" "$expected" <<'PY'
import re, sys
text, name, expected = open(sys.argv[1]).read(), sys.argv[2], sys.argv[3]
blocks = [b for b in text.split("---") if re.search(r"^name: %s$" % name, b, re.M)]
hits = [b for b in blocks if re.search(r"^message: .*" + expected, b, re.M) and re.search(r"^faults: [1-9]", b, re.M)]
sys.exit(0 if hits else 1)
PY
}
refuses sim "sim.yaml: max_sim_time_s: expected a number" walk_sim --config config/sim/sim.yaml --set max_sim_time_s=abc
refuses recorder "compression: expected one of" walk_record --set compression=bogus --set output="$dir/x.mcap"
refuses planner "walk_1kmh.yaml: gait.step_time_s: expected a number" walk_planner --config config/gait/walk_1kmh.yaml --set gait.step_time_s=-1
refuses commander "commander.yaml: blend_time_s: expected a number" walk_commander --config config/control/commander.yaml --set blend_time_s=x
refuses bump_layer "kp: expected a number in \\[" walk_bump_layer --config config/control/bump_layer.yaml --set kp=-5
# Two options that cannot both hold: named together, with what is expected.
refuses bump_layer "level_height and nearest_corner: expected at most one" walk_bump_layer \
  --config config/control/bump_layer.yaml --set level_height=true --set nearest_corner=true
echo "node config error test passed"
rm -rf "$dir"
