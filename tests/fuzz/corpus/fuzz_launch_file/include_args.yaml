args: {rate: "200", course: flat}
include: [b.yaml]
duration_s: 5
sigint_timeout_s: 2
processes:
  - name: sim
    executable: walk_sim
    set: {rate_hz: $(var rate), scenario: "course-$(var course).yaml", gait: {step: 0.2, list: [1, 2]}}
    restart: always
    restart_delay_s: 1
    autostart: false
    required: true
    args: [--extra, flag]
#arg course=wedge
#set sim.timing=lockstep
#set duration_s=3
#---
args: {extra: x}
include: [c.yaml]
processes:
  - name: planner
    executable: walk_planner
    config: $(var extra)
#---
processes:
  - name: commander
    executable: walk_commander
    restart: on_failure
