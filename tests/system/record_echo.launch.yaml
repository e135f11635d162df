# The runtime's two test nodes and a recorder of every topic. The system test sets the output:
#   walk_launch tests/system/record_echo.launch.yaml --set recorder.output=DIR/echo.mcap
processes:
  - name: recorder
    executable: walk_record
    set: {output: runs/record_echo.mcap, chunk_kib: 64}
  - name: source
    executable: walk_echo_node
    set: {role: source, rate_hz: 100}
  - name: relay
    executable: walk_echo_node
    set: {role: relay, gain: 0.001}
