#!/usr/bin/env bash
# The loop benchmark's short mode (scripts/loop_bench --short): the bare Fast DDS chain and the real stack
# in real time at 200 Hz, 3 s each. It prints numbers; this checks that both runs happened and measured
# something (ticks, a latency, every process's CPU), never how fast: the machines are shared.
source "$(dirname "$0")/lib.sh"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
check "scripts/loop_bench --short exits 0" scripts/loop_bench --short --out "$work/bench.md"
table=$(cat "$work/bench.md")
echo "$table"
check "the bare chain measured a latency" contains "$table" '^| 200 Hz | bare chain | [0-9.]* % | [0-9][0-9]* |'
check "the stack ran in real time and measured a latency" \
  contains "$table" '^| 200 Hz | stack ([1-9][0-9]* ticks) | [0-9.]* % ([0-9.]* %) | [0-9][0-9]* |'
stack_ticks=$(grep -o 'stack ([0-9]* ticks)' <<<"$table" | grep -o '[0-9]*')
check "the stack's window holds at least half of its 600 ticks (got $stack_ticks; a loaded machine may lose some in real time)" test "$stack_ticks" -ge 300
for process in sim planner force_layer bump_layer ankle_orientation zmp_admittance commander recorder; do
  check "the stack's CPU line names $process" contains "$(grep '200 Hz, stack' <<<"$table")" " $process [0-9]"
done
check "the bare chain's CPU line names its six processes" \
  contains "$(grep '200 Hz, bare chain' <<<"$table")" "commander [0-9.]*, driver [0-9.]*, layer_0 .*layer_3 [0-9]"
echo "loop bench test passed"
