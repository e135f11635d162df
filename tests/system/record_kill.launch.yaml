# A recorder with small chunks (a crash loses at most one) that the launcher restarts after a crash,
# and a tick source. The system test kills the recorder with SIGKILL: the restarted one recovers the
# .tmp file the first one left.
processes:
  - name: recorder
    executable: walk_record
    set: {output: runs/record_kill.mcap, chunk_kib: 8}
    restart: on_failure
  - name: source
    executable: walk_echo_node
    set: {role: source, rate_hz: 200}
