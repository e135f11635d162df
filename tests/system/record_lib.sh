# Helpers for the recorder's system tests.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
conformance_dir="$(cd "$(dirname "${BASH_SOURCE[0]}")/../mcap_conformance" && pwd)"
# Exit 77 (skipped) when node is missing; install the conformance packages once when needed.
require_conformance_tools() {
  if ! command -v node >/dev/null 2>&1; then
    echo "SKIPPED: node is not installed, so the official MCAP reader cannot check the recordings"
    exit 77
  fi
  if [ ! -d "$conformance_dir/node_modules/@mcap/core" ]; then
    (flock 9; [ -d "$conformance_dir/node_modules/@mcap/core" ] || (cd "$conformance_dir" && npm ci --no-audit --no-fund)) \
      9>"$conformance_dir/.npm-install.lock"
  fi
}
# node verify_recording.mjs / compare.mjs with its output kept in the log.
verify_recording() { node "$conformance_dir/verify_recording.mjs" "$@"; }
compare_recordings() { node "$conformance_dir/compare.mjs" "$@"; }
