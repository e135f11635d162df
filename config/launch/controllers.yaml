# The controllers' side of the stack: the planner, the four feedback layers and the commander, without a
# sensor driver. Included by config/launch/robot_host.yaml (with the simulator) and
# config/launch/replay.yaml (with a recording's replay, walk_replay).
# layer_container: "" runs each layer as its own process (the default); --arg layer_container=layers runs
# the four as nodes of one process, walk_layer_container (each still its own node: walkctl enable/disable
# NAME and walkctl stop/start NAME one node; walkctl stop/start layers all four; docs/timing.md,
# "Component container").
args: {correction_deadline_s: 0.003, layer_container: ""}
processes:
  - name: planner
    executable: walk_planner
    config: config/gait/walk_1kmh.yaml
  - name: force_layer
    executable: walk_force_layer
    config: config/control/force_layer.yaml
    restart: on_failure
    container: $(var layer_container)
  - name: bump_layer
    executable: walk_bump_layer
    config: config/control/bump_layer.yaml
    restart: on_failure
    container: $(var layer_container)
  - name: ankle_orientation
    executable: walk_ankle_orientation
    config: config/control/ankle_orientation.yaml
    restart: on_failure
    container: $(var layer_container)
  - name: zmp_admittance
    executable: walk_zmp_admittance
    config: config/control/zmp_admittance.yaml
    restart: on_failure
    container: $(var layer_container)
  - name: layers   # started only when a layer names it (walk_tools/launch_file.hpp)
    executable: walk_layer_container
    restart: on_failure
  - name: commander
    executable: walk_commander
    config: config/control/commander.yaml
    set: {correction_deadline_s: $(var correction_deadline_s)}
    restart: on_failure  # a restarted commander holds the robot in double support (safe stop), it does not rejoin the walk
