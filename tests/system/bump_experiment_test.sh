#!/usr/bin/env bash
# Issue 10, item 1 through the real processes: the default stack (config/launch/walk_full.yaml) walks the
# paper's flat 1 km/h plan twice in lockstep, with the bump layer disabled and with every layer on, on the
# compliant robot, for each noise seed in SEEDS; tests/system/check_bump_experiment.py judges the pair from
# ground truth (the paper's Figs. 7-8 with numbers). (Domains WALK_DOMAIN_ID and WALK_DOMAIN_ID + 1.)
source "$(dirname "$0")/lib.sh"
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
domain=${WALK_DOMAIN_ID:-61}
run() {  # run NAME DOMAIN SEED [walk_launch args...]
  local name=$1 run_domain=$2 seed=$3; shift 3
  WALK_DOMAIN_ID=$run_domain walk_launch config/launch/walk_full.yaml --set recorder.output="$dir/$name.mcap" \
    --set recorder.overwrite=true --set sim.seed="$seed" --duration 600 "$@" >"$dir/$name.log" 2>&1 &&
    grep -q "sim exited with code 0" "$dir/$name.log" && walk_export "$dir/$name.mcap" "$dir/$name" >/dev/null
}
for seed in ${SEEDS:-1 2 3}; do
  run "off_$seed" $((domain + 1)) "$seed" --inactive bump_layer &
  off=$!
  log="$dir/on_$seed.log"
  run "on_$seed" "$domain" "$seed" || fail "seed $seed: the walk with every layer on did not end by its end time"
  log="$dir/off_$seed.log"
  wait $off || fail "seed $seed: the walk with the bump layer off did not end by its end time"
  check "seed $seed: item 1's bounds hold" \
    python3 tests/system/check_bump_experiment.py "$dir/off_$seed" "$dir/on_$seed" config/robot/surena_v.urdf
done
echo "bump experiment test passed"
