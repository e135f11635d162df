#!/usr/bin/env bash
# The doc test (issue 14 item 5): every command of the sh/bash/console blocks of README.md, docs/*.md and
# src/*/README.md (doc_examples.py extracts them) is run here, or skipped by the table below with a
# reason, so the examples stay true. A new example is run by default; one that fails, hangs or keeps a
# placeholder without a value fails the test, and so does a table entry that no example uses any more.
#
# Order: examples that need no stack, in doc order; then the README's walk_full launch in the
# background (real time, so the walk lasts while the examples run), and every walkctl / walk_record
# example against it; then walk_export / walk_play / the replay on the recording the walk_record example
# made.
source "$(dirname "$0")/lib.sh"
tmp=$(mktemp -d)
log=$tmp/launch.log
stack_pid=
trap '[ -n "$stack_pid" ] && kill -INT $stack_pid 2>/dev/null; wait; rm -rf "$tmp"' EXIT

# Examples not run, each with why. Keys are commands as extracted (comments dropped, blanks collapsed).
declare -A skip=(
  ["scripts/demo"]="the main job: about 10 minutes of experiments (its parts have their own system tests)"
  ["scripts/test"]="this suite itself"
  ["scripts/build"]="rebuilds install/, which this suite runs from (scripts/test runs it first)"
  ["scripts/courses"]="50 courses x 6 configurations, hours (courses_campaign runs a small campaign)"
  ["scripts/courses --courses 5 --configs all_on,ankle_orientation_off --set ankle_orientation.kr=3"]="10 walks after a build, minutes (courses_campaign runs a small campaign)"
  ["scripts/loop_bench"]="three rates x two real-time runs, about 2 minutes (loop_bench runs its --short mode)"
  ["walk_viewer --config config/sim/sim.yaml"]="needs a display"
  ["WALK_SECURITY_DIR=runs/certs scripts/launch config/launch/walk_full.yaml"]="a whole secured walk (the secure test runs it)"
)
# Placeholders and fixed paths, replaced by real values (paths into this test's folder).
declare -A value=(
  ["FILE.yaml"]="$tmp/course.launch.yaml"
  ["/tmp/course.yaml"]="$tmp/course.yaml"
  ["my_bump.yaml"]="$tmp/my_bump.yaml"
  ["runs/x"]="$tmp/x"
  ["runs/certs"]="$tmp/certs"
)
# Arguments added to a launch example: short runs, recordings into this test's folder.
stack="scripts/launch config/launch/walk_full.yaml"
declare -A extra=(
  ["scripts/launch config/launch/walk_open_loop.yaml"]="--set sim.max_sim_time_s=3 --set recorder.output=$tmp/open_loop.mcap"
  ["$stack"]="--set sim.timing=realtime --set sim.max_sim_time_s=0 --duration 120 --set recorder.output=$tmp/full.mcap"
)
# What an example's output must show (grep -E), beyond exit 0; an example run here with no entry
# needs only exit 0.
declare -A expect=(
  ["walk_launch --check config/launch/walk_full.yaml"]="^ok: commander "
  ["walkctl list"]="^bump_layer +active"
  ["scripts/make-certs runs/certs"]="^make-certs: 12 identities"
  ["walkctl disable bump_layer"]="state inactive"
  ["walkctl enable bump_layer"]="state active"
  ["walkctl set bump_layer kp 10"]="set kp"
  ["walkctl get ankle_orientation"]="^  kp_pitch = "
  ["walkctl params ankle_orientation"]="^kp_pitch +[0-9.]+ +1/s "
  ["walkctl stop zmp_admittance"]="stopping zmp_admittance"
  ["walkctl start zmp_admittance"]="start(ed|ing) zmp_admittance"
  ["walkctl echo walk/control/correction --once"]="^stamp.tick: [0-9]+$"
  ["walkctl echo walk/sensor/state --field imu.orientation --once"]="^imu.orientation.w: "
  ["walkctl echo walk/sensor/state --field joint_position.3 --once"]="^joint_position\[3\]: "
  ["walkctl topic info walk/sensor/state"]="^Type: walk::msg::SensorState$"
  ["walkctl hz walk/sensor/state"]="average rate (1[5-9]|2[0-4])[0-9]\.[0-9] Hz"
  ["walkctl walk step-length 0.2"]="sent"
  ["walkctl walk stop"]="sent"
  ["walkctl walk start"]="sent"
  ["walkctl topics"]="^walk/sensor/state +walk::msg::SensorState"
  ["walk_record --set output=runs/x.mcap --set 'topics.allow=[walk/sensor/*, walk/control/*]'"]="^walk_record: closed .*/x.mcap \\(0 dropped"
  ["walk_export runs/x.mcap runs/x-csv"]="walk/sensor/state +[1-9][0-9]* rows"
  ["walk_play runs/x.mcap --fast"]="[1-9][0-9]* messages written, 0 refused"
)
# Shell run after an example, in its shell: what the example claims beyond its output.
declare -A then=(
  ["walkctl param dump bump_layer > my_bump.yaml"]="walk_bump_layer --config $tmp/my_bump.yaml --check-config"
  ["source install/share/bash-completion/completions/walkctl"]="complete -p walkctl"
)
# Examples that run until Ctrl-C: seconds to let them run, then SIGINT, and they must exit 0.
declare -A until_ctrl_c=(
  ["walk_record --set output=runs/x.mcap --set 'topics.allow=[walk/sensor/*, walk/control/*]'"]=3
)

# The README's FILE.yaml: a short walk (2 s of sim time) over the course given as --arg course.
cat >"$tmp/course.launch.yaml" <<'EOF'
args: {course: config/scenarios/flat.yaml}
processes:
  - {name: sim, executable: walk_sim, config: config/sim/sim.yaml, required: true,
     set: {scenario: $(var course), max_sim_time_s: 2}}
  - {name: planner, executable: walk_planner, config: config/gait/walk_1kmh.yaml}
  - {name: commander, executable: walk_commander, config: config/control/commander.yaml}
EOF
# The --arg course example reads the course that the README's course_gen example, further down, writes.
python3 scripts/course_gen.py 12 "$tmp/course.yaml" >/dev/null || fail "course_gen for the launch example"

mapfile -t examples < <(python3 tests/system/doc_examples.py README.md docs/*.md src/*/README.md)
[ ${#examples[@]} -gt 20 ] || fail "only ${#examples[@]} examples extracted"

# Every table entry must still name an example (the value table: a word in one), so the tables stay small.
all=$(printf '%s\n' "${examples[@]}" | cut -f2-)
for key in "${!skip[@]}" "${!extra[@]}" "${!expect[@]}" "${!then[@]}" "${!until_ctrl_c[@]}"; do
  grep -qxF -- "$key" <<<"$all" || fail "the test's tables name '$key', which no doc example is"
done
for key in "${!value[@]}"; do grep -qF -- "$key" <<<"$all" || fail "no doc example uses '$key'"; done

# run WHERE COMMAND: runs one example (placeholders replaced) in its own shell, checks exit, output
# and its claims.
ran=0 skipped=0
run() {
  local where=$1 cmd=$2 real=$2 key out rc
  for key in "${!value[@]}"; do real=${real//"$key"/${value[$key]}}; done
  real+=${extra[$cmd]:+ ${extra[$cmd]}}
  grep -qE '(^|[ =])[A-Z][A-Z0-9_]*(\.[a-z]+)?( |$)' <<<"$real" &&
    fail "$where: a placeholder without a value in the test: $real"
  if [ -n "${until_ctrl_c[$cmd]:-}" ]; then
    bash -c "$real" >"$tmp/out" 2>&1 &
    local pid=$!
    sleep "${until_ctrl_c[$cmd]}"
    kill -INT $pid; wait $pid; rc=$?
  else
    timeout 60 bash -c "$real${then[$cmd]:+ && ${then[$cmd]}}" >"$tmp/out" 2>&1; rc=$?
  fi
  out=$(cat "$tmp/out")
  [ $rc -eq 0 ] || { sed 's/^/  | /' <<<"$out" | tail -20 >&2; fail "$where: '$cmd' exited $rc"; }
  if [ -n "${expect[$cmd]:-}" ] && ! grep -qE -- "${expect[$cmd]}" <<<"$out"; then
    sed 's/^/  | /' <<<"$out" | tail -20 >&2; fail "$where: '$cmd' printed no line matching ${expect[$cmd]}"
  fi
  echo "ok: $where: $cmd"
  ran=$((ran + 1))
}
# phase COMMAND: when it runs: 1 without a stack, 2 against it, 3 on its recording.
phase() {
  case $1 in
    walkctl* | walk_record* | "source install/share/bash-completion/"*) echo 2 ;;
    walk_export* | walk_play* | "walk_launch config/launch/replay.yaml"*) echo 3 ;;
    *) echo 1 ;;
  esac
}
each() {
  local line where cmd
  for line in "${examples[@]}"; do
    where=${line%%$'\t'*} cmd=${line#*$'\t'}
    [ "$cmd" = "$stack" ] && continue
    if [ -n "${skip[$cmd]:-}" ]; then
      [ "$1" = 1 ] && { echo "skip: $where: $cmd: ${skip[$cmd]}"; skipped=$((skipped + 1)); }
      continue
    fi
    [ "$(phase "$cmd")" = "$1" ] && run "$where" "$cmd"
  done
}

each 1
grep -qxF "$stack" <<<"$all" || fail "the docs no longer launch '$stack', which the walkctl examples run against"
bash -c "$stack ${extra[$stack]}" >"$log" 2>&1 &
stack_pid=$!
check "the README's walk_full launch comes up" eventually \
  "nodes_active sim planner force_layer bump_layer ankle_orientation zmp_admittance commander recorder" $UP_TIMEOUT_S
each 2
kill -INT $stack_pid; wait $stack_pid; rc=$?; stack_pid=
check "the walk_full launch stops cleanly on Ctrl-C" test $rc -eq 0
ran=$((ran + 1))
# walk_play re-publishes the recording: a reader gets its samples.
timeout 30 walkctl echo walk/sensor/state --field stamp.tick --once >"$tmp/played" 2>&1 &
echo_pid=$!
each 3
wait $echo_pid
check "a reader got a tick that walk_play played" grep -qE "^stamp.tick: [0-9]+$" "$tmp/played"
echo "doc_examples: $ran examples run, $skipped skipped (of ${#examples[@]})"
