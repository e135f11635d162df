# The full stack walking in lockstep (recorded) with a rogue process: a controller node that floods the
# correction topic at 10x with NaN and out-of-range values, poses as the bump layer, and writes joint
# commands as a second commander, then floods the sensor topic at 10x as a second sensor driver
# (src/walk_tools/test/rogue_writer_main.cpp). The sim runs until the
# test stops it, so walkctl can read every node's counters after the walk.
processes:
  - name: recorder
    executable: walk_record
  - name: sim
    executable: walk_sim
    config: config/sim/sim.yaml
    set: {timing: lockstep, max_sim_time_s: 0}
    required: true
  - name: planner
    executable: walk_planner
    config: config/gait/walk_1kmh.yaml
  - name: force_layer
    executable: walk_force_layer
    config: config/control/force_layer.yaml
  - name: bump_layer
    executable: walk_bump_layer
    config: config/control/bump_layer.yaml
  - name: ankle_orientation
    executable: walk_ankle_orientation
    config: config/control/ankle_orientation.yaml
  - name: zmp_admittance
    executable: walk_zmp_admittance
    config: config/control/zmp_admittance.yaml
  - name: commander
    executable: walk_commander
    config: config/control/commander.yaml
  - name: rogue
    executable: walk_rogue_writer
    set: {impersonate: bump_layer, start_tick: 200, stop_tick: 3000, flood: 10, sensor_flood_ticks: 400}
