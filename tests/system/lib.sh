# Helpers for the system tests: assertions that fail the test with a message, and shm bookkeeping.
set -u
# On failure, the launcher's log (when the test keeps one in $log) says what the processes said.
fail() {
  echo "FAIL: $*" >&2
  if [ -n "${log:-}" ] && [ -f "$log" ]; then echo "--- launcher log:" >&2; tail -40 "$log" >&2; fi
  exit 1
}
check() { local what="$1"; shift; "$@" || fail "$what"; echo "ok: $what"; }
contains() { grep -q -- "$2" <<<"$1" || { echo "  (got: $1)" >&2; return 1; }; }
fastdds_shm() { ls /dev/shm 2>/dev/null | grep -E '^(fastrtps_|fast_datasharing_|sem\.fastrtps_)' | sort; }
# Waits up to $2 seconds for command $1 (a string) to succeed.
eventually() {
  local deadline=$((SECONDS + $2))
  until eval "$1" >/dev/null 2>&1; do
    [ $SECONDS -ge $deadline ] && return 1
    sleep 0.3
  done
}
