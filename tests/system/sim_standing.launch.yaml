# Lockstep standing: the simulator, the hold commander answering every tick with the initial pose,
# and the probe recording both sim topics. The sim ends the run at max_sim_time_s (required).
processes:
  - name: sim
    executable: walk_sim
    config: config/sim/sim.yaml
    set: {timing: lockstep, max_sim_time_s: 10, start_after_readers: 2}
    required: true
  - name: hold_commander
    executable: walk_sim_hold_commander
    set: {sim_config: config/sim/sim.yaml}
  - name: probe
    executable: walk_sim_probe
    set: {csv: /tmp/walk_sim_standing.csv}
