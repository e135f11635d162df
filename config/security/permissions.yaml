# Secure mode (docs/deployment.md): what each identity may write and read. scripts/make-certs signs one
# permissions document per identity from this table; everything not listed is denied. An identity is
# named after the launch file's process name (or its `identity:` key); walk_launch itself is
# `launcher`, the operator's tools (walkctl, the viewer, walk_play) are `operator`.
# Every identity also speaks the node protocol: writes walk/node/status and walk/node/reply, reads
# walk/node/request (`node_protocol` below).
node_protocol:
  publish: [walk/node/status, walk/node/reply]
  subscribe: [walk/node/request]
identities:
  sim:                 # the sensor driver (the simulator, or a hardware driver under the same name)
    publish: [walk/sensor/state, walk/sim/ground_truth]
    subscribe: [walk/commander/joint_command, walk/record/progress, walk/launcher/status, walk/node/status]
  planner:
    publish: [walk/planner/reference]
    subscribe: [walk/sensor/state, walk/planner/command]
  force_layer: &layer  # a feedback layer: its correction and telemetry; never the ground truth
    publish: [walk/control/correction, walk/control/telemetry]
    subscribe: [walk/sensor/state, walk/planner/reference]
  bump_layer: *layer
  ankle_orientation: *layer
  zmp_admittance: *layer
  commander:           # the only identity that may command the joints
    publish: [walk/commander/joint_command, walk/commander/applied_correction]
    subscribe: [walk/sensor/state, walk/planner/reference, walk/control/correction, walk/node/status]
  state_publisher:
    publish: [walk/tf/ground_truth, walk/tf/estimated]
    subscribe: [walk/sensor/state, walk/planner/reference, walk/sim/ground_truth]
  recorder:            # reads everything; writes only its progress (the lockstep back-pressure)
    publish: [walk/record/progress]
    subscribe: ["walk/*"]
  launcher:            # node requests only to a component container: walkctl start/stop of one of its nodes
    publish: [walk/launcher/status, walk/log, walk/node/request]
    subscribe: [walk/node/status]
  operator:            # walkctl, the viewer: the only identity that may send node requests (but for the
                       # launcher's to its containers) and walk commands
    publish: [walk/node/request, walk/planner/command]
    subscribe: ["walk/*"]
  discovery_server:    # walk_discovery_server, of two hosts (docs/deployment.md): no topic of its own
    publish: []
    subscribe: []
