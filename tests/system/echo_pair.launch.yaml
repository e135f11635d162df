# Two runtime test nodes: a tick source and a relay that answers every tick with a Correction.
processes:
  - name: source
    executable: walk_echo_node
    set: {role: source, rate_hz: 100}
  - name: relay
    executable: walk_echo_node
    set: {role: relay, gain: 0.001}
    restart: on_failure
