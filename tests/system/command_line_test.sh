#!/usr/bin/env bash
# Every installed executable of the stack shares one command line (walk_runtime/command_line.hpp):
# --help exits 0 with its usage and options, --version prints "NAME VERSION", an unknown option exits 2
# in the shared error shape, and its man page was generated at build time. No DDS work is done, except
# by the last part: a launch file with include: and args: runs for a few seconds.
source "$(dirname "$0")/lib.sh"
man_dir="$(dirname "$(command -v walkctl)")/../share/man/man1"
programs=(walk_sim walk_planner walk_force_layer walk_bump_layer walk_ankle_orientation walk_zmp_admittance
          walk_commander walk_record walk_play walk_export walk_launch walkctl walk_loop_bench walk_param_doc walk_replay
          walk_layer_container)
command -v walk_viewer >/dev/null && programs+=(walk_viewer)
for p in "${programs[@]}"; do
  help=$("$p" --help 2>&1); rc=$?
  check "$p --help exits 0" test $rc -eq 0
  check "$p --help shows the usage and --version" eval 'contains "$help" "Usage: $p" && contains "$help" "--version"'
  version=$("$p" --version 2>&1)
  check "$p --version names it" contains "$version" "^$p [0-9]"
  err=$("$p" --no-such-option 2>&1); rc=$?
  check "$p refuses an unknown option with exit 2" test $rc -eq 2
  check "$p's error has the shared shape" eval 'contains "$err" "^$p: error: " && contains "$err" "Run with --help"'
  check "$p has a man page" grep -q "^\.TH" "$man_dir/$p.1"
done
# The node processes document their shared options, with defaults.
help=$(walk_bump_layer --help)
for option in --name --config --set --inactive; do check "node --help lists $option" contains "$help" "$option"; done
check "walk_bump_layer --help shows the default name" contains "$help" "bump_layer"
# Subcommands have their own help; numbers are checked with the option named.
check "walkctl set --help lists VALUE" contains "$(walkctl set --help)" "VALUE"
check "walkctl echo --help lists --field" contains "$(walkctl echo --help)" "--field PATH"
check "walkctl topic info --help lists TOPIC" contains "$(walkctl topic info --help)" "TOPIC"
err=$(walk_play some.mcap --rate fast 2>&1)
check "walk_play names --rate in a bad number" contains "$err" "walk_play: error: --rate: expected a number > 0, got 'fast'"
err=$(walk_launch config/launch/walk_full.yaml --duration -3 2>&1)
check "walk_launch refuses a negative --duration" contains "$err" "walk_launch: error: --duration: expected a number >= 0"
err=$(walk_bump_layer --set no_equals_sign 2>&1); rc=$?
check "a malformed --set is a usage error (exit 2), not a crash" test $rc -eq 2
check "the malformed --set is named" contains "$err" "walk_bump_layer: error: --set"
err=$(walk_launch config/launch/walk_full.yaml --set no_equals_sign 2>&1); rc=$?
check "walk_launch: a malformed --set is a usage error" eval '[ $rc -eq 2 ] && contains "$err" "walk_launch: error: --set"'
err=$(walkctl set bump_layer kp nan 2>&1); rc=$?
check "walkctl set refuses a value that is not finite" eval '[ $rc -eq 2 ] && contains "$err" "VALUE: expected a number"'

# walk_launch --check: every process checks its own config and set: keys (--check-config), and none
# joins DDS: with an impossible domain id, any participant would fail the check.
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# process_count FILE: the processes of a launch file and of the files it includes (relative to it).
process_count() {
  python3 - "$1" <<'PY'
import os, sys, yaml
def count(path):
    spec = yaml.safe_load(open(path)) or {}
    here = os.path.dirname(path)
    return len(spec.get("processes") or []) + sum(count(os.path.join(here, f)) for f in spec.get("include") or [])
print(count(sys.argv[1]))
PY
}
# config/launch/replay.yaml needs a recording to replay: a tenth of a second of the full stack.
walk_launch config/launch/walk_full.yaml --set recorder.output="$tmp/run.mcap" --set sim.max_sim_time_s=0.1 \
  --skip state_publisher --duration 120 >"$tmp/run.log" 2>&1 || { cat "$tmp/run.log"; fail "no recording to replay"; }
for file in config/launch/*.yaml; do
  args=()
  [ "$file" = config/launch/replay.yaml ] && args=(--arg recording="$tmp/run.mcap")
  out=$(WALK_DOMAIN_ID=999 walk_launch --check "$file" "${args[@]}" 2>&1); rc=$?
  check "walk_launch --check $file exits 0 without DDS" eval '[ $rc -eq 0 ] || { echo "$out"; false; }'
  check "walk_launch --check $file: one ok line per process (its own and its includes')" \
    test "$(grep -c '^ok: ' <<<"$out")" -eq "$(process_count "$file")"
done
{ cat config/control/bump_layer.yaml; echo "kp_per_s: 10"; } >"$tmp/bump.yaml"
cat >"$tmp/broken.launch.yaml" <<END
processes:
  - {name: planner, executable: walk_planner, config: config/gait/walk_1kmh.yaml}
  - {name: bump_layer, executable: walk_bump_layer, config: $tmp/bump.yaml}
  - {name: sim, executable: walk_sim, config: config/sim/sim.yaml, set: {max_sim_time_s: -4}}
END
out=$(WALK_DOMAIN_ID=999 walk_launch --check "$tmp/broken.launch.yaml" 2>&1); rc=$?
check "walk_launch --check exits 2 on a refused config" eval '[ $rc -eq 2 ] || { echo "$out"; false; }'
check "--check: the valid process is ok" contains "$out" "^ok: planner (walk_planner --config config/gait/walk_1kmh.yaml)"
check "--check names the launch file, the config file and the unknown key" contains "$out" \
  "^walk_launch: error: $tmp/broken.launch.yaml: process bump_layer: .*$tmp/bump.yaml: unknown key(s): kp_per_s"
check "--check names the set: key out of range" contains "$out" \
  "^walk_launch: error: $tmp/broken.launch.yaml: process sim: .*max_sim_time_s: expected a number in"
out=$(walk_launch --check config/launch/walk_full.yaml --set zmp_admittance.no_such_gain=1 2>&1); rc=$?
check "--check: a command-line --set is checked by its process" eval '[ $rc -eq 2 ] &&
  contains "$out" "process zmp_admittance: .*unknown key(s): no_such_gain"'

# include: and args: ($(var NAME)), launched: the recorder writes where --arg out says, the included
# source publishes at the includer's rate; a value the source refuses shows the process saw it.
cat >"$tmp/source.launch.yaml" <<'END'
args: {rate: 100}
processes:
  - {name: source, executable: walk_echo_node, set: {role: source, rate_hz: $(var rate)}}
END
cat >"$tmp/main.launch.yaml" <<'END'
args: {out: runs/never-written.mcap, rate: 50}
include: [source.launch.yaml]
processes:
  - {name: recorder, executable: walk_record, set: {output: "$(var out)", chunk_kib: 64}}
END
out=$(walk_launch --check "$tmp/main.launch.yaml" --arg rate=5000 2>&1); rc=$?
check "--check: the included process refuses the substituted value" eval '[ $rc -eq 2 ] &&
  contains "$out" "process source: .*rate_hz: expected a number in \[1, 1000\], got \"5000\""'
err=$(walk_launch "$tmp/main.launch.yaml" --arg colour=red 2>&1); rc=$?
check "an --arg no file declares is refused (exit 2)" eval '[ $rc -eq 2 ] && contains "$err" "--arg colour: expected an arg"'
log="$tmp/launch.log"
walk_launch "$tmp/main.launch.yaml" --arg out="$tmp/args.mcap" --duration 6 >"$log" 2>&1
check "the launch with include: and args: ends cleanly" test $? -eq 0
check "the recorder wrote to the --arg path" test -s "$tmp/args.mcap"
walk_export "$tmp/args.mcap" "$tmp/csv" >/dev/null 2>&1
check "the included source's ticks were recorded" test "$(wc -l <"$tmp/csv/walk.sensor.state.csv")" -gt 2
# The echo source stamps tick k at k / rate_hz: 50 Hz, the includer's rate, not the included default.
at_50_hz() {
  awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) col[$i] = i; next }
           { n++; d = $col["stamp.time_s"] * 50 - $col["stamp.tick"]; if (d > 1e-6 || d < -1e-6) bad++ }
           END { exit !(n > 0 && bad == 0) }' "$1"
}
check "the included source ran at the includer's rate (\$(var rate) = 50)" at_50_hz "$tmp/csv/walk.sensor.state.csv"
echo "command_line: all checks passed"
