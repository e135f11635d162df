# The paper's whole architecture: simulator, planner, the four feedback layers, commander
# (config/launch/robot_host.yaml), here in lockstep, with the recorder and the state publisher. The run
# ends when the simulator reaches max_sim_time_s. Switch layers live with walkctl enable/disable NAME.
# Every topic is recorded to runs/ (MCAP: open it in Foxglove or PlotJuggler; walk_export for CSV).
args: {timing: lockstep, correction_deadline_s: 0.5}
include: [robot_host.yaml]
processes:
  - name: recorder
    executable: walk_record
    set: {output: "runs/walk_full-{stamp}.mcap"}
  - name: state_publisher   # the frame trees for Foxglove's 3D panel (walk/tf/*)
    executable: walk_state_publisher
    restart: on_failure
