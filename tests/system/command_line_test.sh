#!/usr/bin/env bash
# Every installed executable of the stack shares one command line (walk_runtime/command_line.hpp):
# --help exits 0 with its usage and options, --version prints "NAME VERSION", an unknown option exits 2
# in the shared error shape, and its man page was generated at build time. No DDS work is done.
source "$(dirname "$0")/lib.sh"
man_dir="$(dirname "$(command -v walkctl)")/../share/man/man1"
programs=(walk_sim walk_planner walk_force_layer walk_bump_layer walk_ankle_orientation walk_zmp_admittance
          walk_commander walk_record walk_play walk_export walk_launch walkctl)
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
echo "command_line: all checks passed"
