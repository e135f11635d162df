# The paper's whole architecture: simulator, planner, the four feedback layers, commander. The run
# ends when the simulator reaches max_sim_time_s. Switch layers live with walkctl enable/disable NAME.
# Every topic is recorded to runs/ (MCAP: open it in Foxglove or PlotJuggler; walk_export for CSV).
processes:
  - name: recorder
    executable: walk_record
    set: {output: "runs/walk_full-{stamp}.mcap"}
  - name: state_publisher   # the frame trees for Foxglove's 3D panel (walk/tf/*)
    executable: walk_state_publisher
    restart: on_failure
  - name: sim
    executable: walk_sim
    config: config/sim/sim.yaml
    set: {max_sim_time_s: 16}
    required: true
  - name: planner
    executable: walk_planner
    config: config/gait/walk_1kmh.yaml
  - name: force_layer
    executable: walk_force_layer
    config: config/control/force_layer.yaml
    restart: on_failure
  - name: bump_layer
    executable: walk_bump_layer
    config: config/control/bump_layer.yaml
    restart: on_failure
  - name: ankle_orientation
    executable: walk_ankle_orientation
    config: config/control/ankle_orientation.yaml
    restart: on_failure
  - name: zmp_admittance
    executable: walk_zmp_admittance
    config: config/control/zmp_admittance.yaml
    restart: on_failure
  - name: commander
    executable: walk_commander
    config: config/control/commander.yaml
    restart: on_failure  # a restarted commander holds the robot in double support (safe stop), it does not rejoin the walk
