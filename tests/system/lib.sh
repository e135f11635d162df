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
# shm_ports_of PID: the Fast DDS shared-memory ports the process listens on (the locks it holds), sorted.
shm_ports_of() { ls -l "/proc/$1/fd" 2>/dev/null | grep -o 'fastrtps_port[0-9]*_el' | sort -u; }
# Filters names of /dev/shm files down to those no process maps or holds open.
unused_shm() {
  local used
  used=$( (cat /proc/[0-9]*/maps; ls -l /proc/[0-9]*/fd) 2>/dev/null | grep -o '/dev/shm/[^ ]*' | sort -u)
  while read -r name; do grep -qxF "/dev/shm/$name" <<<"$used" || echo "$name"; done
}
# Waits up to $2 seconds for command $1 (a string) to succeed.
# On time-out it shows what the last attempt printed.
eventually() {
  local deadline=$((SECONDS + $2)) out
  until out=$(eval "$1" 2>&1); do
    if [ $SECONDS -ge $deadline ]; then
      echo "  (last attempt of: $1)" >&2; sed 's/^/  | /' <<<"$out" | tail -20 >&2
      return 1
    fi
    sleep 0.3
  done
}
# nodes_active NAME...: one `walkctl list` shows every NAME active (one call: each waits for discovery).
nodes_active() {
  local table name
  table=$(walkctl list) || return 1
  for name in "$@"; do grep -qE "^$name +active" <<<"$table" || { echo "$table"; return 1; }; done
}
# completes "WORDS..." EXPECTED: completing the last word (the installed walkctl completion) offers EXPECTED.
completes() {
  local words=($1)
  source "$(dirname "$(command -v walkctl)")/../share/bash-completion/completions/walkctl"
  COMP_WORDS=("${words[@]}"); COMP_CWORD=$((${#words[@]} - 1)); _walkctl
  printf '%s\n' "${COMPREPLY[@]}" | grep -qx -- "$2"
}
# Process start-up and discovery are wall-clock: on a loaded 2-core machine (scripts/test --load 2)
# a start takes seconds and each walkctl call up to 5 s, so waits for a process to come up allow this.
UP_TIMEOUT_S=40
