# The robot's side of the stack (docs/deployment.md, two hosts): the sensor driver, the planner, the four
# feedback layers and the commander (config/launch/controllers.yaml), in real time as on hardware. The
# operator's side (walkctl, the recorder, the viewer) runs on another host and nothing here waits for it.
# config/launch/walk_full.yaml is this plus the recorder and the state publisher, in lockstep.
args: {timing: realtime, correction_deadline_s: 0.003}
include: [controllers.yaml]
processes:
  - name: sim
    executable: walk_sim
    config: config/sim/sim.yaml
    set: {max_sim_time_s: 16, timing: $(var timing)}
    required: true
