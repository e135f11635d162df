# walk_sim: the simulator process (src/walk_sim/README.md). Every key is optional (defaults shown
# where it matters); unknown keys are errors. Paths are relative to the working directory (the
# repository root under walk_launch and the system tests). SI units, radians.

control_rate_hz: 200          # control ticks per second; physics runs at 1 kHz, so 1000 / rate must be
                              # an integer (physics steps per tick): 1..1000, e.g. 100, 200, 500, 1000
timing: lockstep              # lockstep: step only when JointCommand k arrived (reproducible);
                              # realtime: wall-clock paced, the newest command applied each tick
urdf: config/robot/surena_v.urdf
scenario: config/scenarios/flat.yaml   # terrain and robot placement (config/scenarios/*.yaml)
max_sim_time_s: 0             # 0 = run until stopped; else exit 0 once this sim time is published
republish_period_s: 2.0       # lockstep: re-publish the current tick this often while waiting (a safety
                              # net only: control-loop topics are TRANSIENT_LOCAL, so late readers get it)
lockstep:                     # the lockstep start and the recorder's back-pressure (docs/timing.md)
  roll_call_timeout_s: 60     # tick 0 waits until every launched process is configured, at most this long
  roll_call_launcher_wait_s: 3  # not started by walk_launch: start after this long without its table
  recorder_window_ticks: 8    # never step more than this many ticks ahead of the recorder's progress
realtime:
  hold_after_missed_ticks: 20 # no new command for this many ticks: hold the measured position (once)

# Joint drivers (motor side): torque = kp (q_target - q) + kd (qdot_target - qdot), clamped to the URDF
# effort, with the drive's interpolator giving qdot_target (joint_dynamics.servo_tracks_velocity). Stiff,
# as a harmonic-drive position loop is at the motor; the legs' compliance is in `compliance:` below, in
# series and out of the encoders' view. Joint order r_hip_yaw r_hip_roll r_hip_pitch r_knee r_ankle_pitch
# r_ankle_roll, then l_*. Live: walkctl set sim stiffness_scale X.
pd_gains:
  kp_nm_per_rad: [20000, 20000, 20000, 20000, 15000, 15000, 20000, 20000, 20000, 20000, 15000, 15000]
  kd_nms_per_rad: [100, 100, 100, 100, 80, 80, 100, 100, 100, 100, 80, 80]
joint_dynamics:
  armature_kgm2: 0.1          # reflected rotor inertia (harmonic drive); keeps kd stable at 1 kHz
  damping_nms_per_rad: 0.5    # gearbox viscous friction
  limit_torque_to_urdf_effort: true
  servo_tracks_velocity: true # the drive ramps to each setpoint over the tick with that ramp's velocity as
                              # its velocity target (kd (qdot* - qdot)); false: PD toward zero velocity
compliance:                   # series elastic elements between each drive and its link (docs/decisions.md):
                              # the encoders (motor side) do not see them, the ground truth does. 0 = rigid.
  stiffness_nm_per_rad: [0, 1500, 8000, 8000, 6000, 0, 0, 1500, 8000, 8000, 6000, 0]
  damping_nms_per_rad: [0, 30, 40, 40, 20, 0, 0, 30, 40, 40, 20, 0]
  armature_kgm2: 0.01
  foot_axial_stiffness_n_per_m: 0.0  # each foot's axial spring below the ankle (F/T mount, sole rubber): the sole
  foot_axial_damping_ns_per_m: 0.0   # nears the ankle under load by F / k, unseen by the encoders; 0 = rigid
                                     # (an option: with 30000 the default stack falls, docs/decisions.md)
  scale: 1.0                  # stiffness / scale; live: walkctl set sim compliance_scale X; 0 = build rigid
contact:                      # MuJoCo soft contact of the soles
  solref_timeconst_s: 0.004
  solref_dampratio: 1.0
  solimp: [0.95, 0.99, 0.001]
  noslip_iterations: 0        # MuJoCo noslip post-solver (removes soft-friction creep); 0 = off
  torsional_friction_m: 0.0   # > 0: condim 4 with this torsional friction; 0 = condim 3
                              # (both measured on the open-loop walk: docs/decisions.md)

# Sensor errors (standard deviations; 0 disables), drawn once per tick from one generator seeded by
# `seed`: the same seed and commands give bit-identical sensor streams.
seed: 1
noise:
  joint_position_rad: 0.0001
  joint_velocity_rad_s: 0.002
  force_n: 0.5
  torque_nm: 0.05
  bump_m: 0.0001
  bump_quantisation_m: 0.000357142857142857   # one count of the real encoder: 1/2800 m
  bump_dropout_probability: 0.0
  imu_orientation_rad: 0.0005
  gyro_rad_s: 0.002
  accelerometer_m_s2: 0.02
# Injected sensor faults (docs/decisions.md, "Sensor faults"), after the noise, from their own generator
# (so the noise above draws the same numbers with or without them). All off here. Corners are named
# r_A .. r_D, l_A .. l_D (docs/conventions.md); the sim's status message lists what is injected. Live:
# walkctl set sim fault_bump_dead MASK (and fault_bump_stuck, _noisy, _dropping; MASK: bits r_A 1, r_B 2,
# r_C 4, r_D 8, l_A 16, l_B 32, l_C 64, l_D 128; 0 = none), fault_bump_noise_m, fault_bump_dropout_rate,
# fault_r_ft_spike_rate, fault_l_ft_spike_rate, fault_ft_spike_n, fault_r_ft_bias_n, fault_l_ft_bias_n,
# fault_imu_drift_x / _y / _z.
faults:
  seed: 1
  bump_dead: []               # read 0 (and valid): look like a corner in the air
  bump_stuck: []              # hold the reading they had when the fault began
  bump_noisy: []              # extra gaussian noise of bump_noise_m, clamped to the travel
  bump_noise_m: 0.003
  bump_dropping: []           # flagged invalid (bump_valid false, NaN) with probability bump_dropout_rate per tick
  bump_dropout_rate: 0.3
  ft_spike_rate: [0, 0]       # right, left: probability per tick of a one-tick Fz spike of +-ft_spike_n
  ft_spike_n: 400
  ft_bias_n: [0, 0]           # right, left: constant offset on Fz [N]
  imu_drift_rad_per_s: [0, 0, 0]  # the IMU orientation's error grows at this rate (pelvis axes); gyro true
encoder_offset_rad: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]  # encoder = true + offset (unmodelled error)
ground_height_error_m: 0.0    # true ground z under the later steps; the robot starts on z = 0 (the plan)
ground_error_start_x_m: 0.2   # world x where the floor starts to leave z = 0 ...
ground_error_ramp_m: 0.5      # ... and the run over which it reaches ground_height_error_m
ground_unevenness:            # strips across the path raised by a seeded random height in [0, max_m]
  max_m: 0.0                  # 0 = flat; a few mm for the course campaigns (at most 0.02)
  strip_m: 0.25
  from_x_m: 0.2
  to_x_m: 3.0
  seed: 1

# Initial stance: both legs bent the same, soles flat (hip_pitch + knee + ankle_pitch = 0). These
# angles put the whole-body CoM 0.616 m above the ground, 0.018 m ahead of the ankles
# (test/initial_pose_test.cpp). Before the first command the sim holds this pose.
initial_pose:
  hip_pitch_rad: -0.275
  knee_rad: 0.55
  ankle_pitch_rad: -0.275
  feet_y_separation_m: 0.195  # ankle centres; 0.195 = legs vertical under the hips at +-0.0975

# PNG snapshots (walk_sim_render, OSMesa) when the sim time passes time_s; skipped with a warning
# when walk_sim_render is not built. Example: - {time_s: 1.0, file: /tmp/sim_1s.png}
snapshots: []
