# walk_replay: a recording replayed as the sensor driver (docs/architecture.md, "The driver boundary").
# The control rate comes from the recording's stamps; every other key is the simulator's of the same
# name (config/sim/sim.yaml).
recording: runs/walk_full.mcap  # an MCAP written by walk_record; its walk/sensor/state (and
                                # walk/sim/ground_truth) are replayed, the n-th recorded tick as tick n
timing: lockstep                # lockstep: each tick waits for its command, as the recorded run did
republish_period_s: 2.0
start_after_readers: 0
lockstep:
  roll_call_timeout_s: 60
  roll_call_launcher_wait_s: 3
  recorder_window_ticks: 8
