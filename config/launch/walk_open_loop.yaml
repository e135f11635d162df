# The feedforward half alone: simulator, planner, commander; no feedback layer. The robot lowers its
# CoM, walks 10 steps of 0.25 m at 0.9 s (1 km/h) on flat ground and stops; the run ends when the
# simulator reaches max_sim_time_s.
processes:
  - name: recorder
    executable: walk_record
    set: {output: "runs/walk_open_loop-{stamp}.mcap"}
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
  - name: commander
    executable: walk_commander
    config: config/control/commander.yaml
    restart: on_failure  # a restarted commander holds the robot in double support (safe stop), it does not rejoin the walk
