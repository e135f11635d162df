#!/usr/bin/env bash
# CTest driver: write a conformance file with the C++ writer, then check it with the official
# TypeScript MCAP reader (tests/mcap_conformance/verify.mjs). Exit 77 (skipped) only when node is
# not installed.
# usage: run_conformance.sh WRITER COMPRESSION OUT_DIR CONFORMANCE_DIR
set -euo pipefail
writer="$1" compression="$2" out_dir="$3" conformance_dir="$4"

if ! command -v node >/dev/null 2>&1; then
  echo "SKIPPED: node is not installed, so the JavaScript MCAP conformance check cannot run"
  exit 77
fi
if [ ! -d "$conformance_dir/node_modules/@mcap/core" ]; then
  # One install at a time when ctest runs these tests in parallel.
  (
    flock 9
    if [ ! -d "$conformance_dir/node_modules/@mcap/core" ]; then
      (cd "$conformance_dir" && npm ci --no-audit --no-fund)
    fi
  ) 9>"$conformance_dir/.npm-install.lock"
fi

mkdir -p "$out_dir"
"$writer" "$out_dir/conformance.mcap" "$out_dir/expected.json" "$compression"
node "$conformance_dir/verify.mjs" "$out_dir/conformance.mcap" "$out_dir/expected.json"
