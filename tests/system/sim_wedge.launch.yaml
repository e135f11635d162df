# Both feet come down heel first onto a 2.5 cm 10 deg wedge (config/scenarios/wedge_drop.yaml),
# lockstep at 1 kHz for the 0.3 s of the touchdown, bump noise off (1/2800 m quantisation kept), the
# probe checking the published bump compressions against the terrain geometry. The sim waits for
# the probe's reader before the first step, so the probe sees the whole descent.
processes:
  - name: sim
    executable: walk_sim
    config: config/sim/sim.yaml
    set: {timing: lockstep, control_rate_hz: 1000, max_sim_time_s: 0.3, scenario: config/scenarios/wedge_drop.yaml,
          noise.bump_m: 0,
          start_after_readers: 2}
    required: true
  - name: hold_commander
    executable: walk_sim_hold_commander
    set: {sim_config: config/sim/sim.yaml}
  - name: probe
    executable: walk_sim_probe
    set: {csv: /tmp/walk_sim_wedge.csv, bump_check_scenario: config/scenarios/wedge_drop.yaml}
