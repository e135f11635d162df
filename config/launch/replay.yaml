# The controllers (config/launch/controllers.yaml) run again on a recorded walk: walk_replay publishes
# the recording's sensor ticks in lockstep, the planner, the layers and the commander answer them as in
# the run, and the recorder writes the replayed run. With the recorded run's configuration the commands
# are the recorded ones, tick for tick (tests/system/replay_test.sh); with a changed layer or gain, they
# show what that change would have commanded on the same sensor data.
#   walk_launch config/launch/replay.yaml --arg recording=runs/walk_full-X.mcap --arg output=runs/replay.mcap
args: {recording: , output: "runs/replay-{stamp}.mcap", correction_deadline_s: 0.5}
include: [controllers.yaml]
processes:
  - name: replay
    executable: walk_replay
    config: config/replay/replay.yaml
    set: {recording: $(var recording)}
    required: true
  - name: recorder
    executable: walk_record
    set: {output: $(var output)}
