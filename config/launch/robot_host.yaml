# The robot's side of the stack (docs/deployment.md, two hosts): the sensor driver, the planner, the four
# feedback layers and the commander, in real time as on hardware. The operator's side (walkctl, the
# recorder, the viewer) runs on another host and nothing here waits for it. config/launch/walk_full.yaml
# is this plus the recorder and the state publisher, in lockstep.
args: {timing: realtime, correction_deadline_s: 0.003}
processes:
  - name: sim
    executable: walk_sim
    config: config/sim/sim.yaml
    set: {max_sim_time_s: 16, timing: $(var timing)}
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
    set: {correction_deadline_s: $(var correction_deadline_s)}
    restart: on_failure  # a restarted commander holds the robot in double support (safe stop), it does not rejoin the walk
