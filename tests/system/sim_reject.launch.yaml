# Lockstep standing with the hold commander injecting one NaN and one out-of-range command; the
# sim runs long enough for walkctl to read its status (the test stops it earlier).
processes:
  - name: sim
    executable: walk_sim
    config: config/sim/sim.yaml
    set: {timing: lockstep, max_sim_time_s: 600, start_after_readers: 2}
    required: true
  - name: hold_commander
    executable: walk_sim_hold_commander
    set: {sim_config: config/sim/sim.yaml, nan_at_tick: 200, out_of_limit_at_tick: 400}
  - name: probe
    executable: walk_sim_probe
    set: {csv: /tmp/walk_sim_reject.csv}
