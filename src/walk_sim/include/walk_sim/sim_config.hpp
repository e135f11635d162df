#pragma once
// Plain configuration structs of the simulator, with defaults; the integrator maps YAML onto them.
#include <array>
#include <cstdint>
#include <string>

#include "walk_config/param_table.hpp"
#include "walk_sim/robot_names.hpp"
#include "walk_sim/sensor_faults.hpp"
#include "walk_sim/terrain.hpp"

namespace walk_sim {

/// Joint-level PD of the motor drivers (finite stiffness: the legs deflect under load).
/// Actuator torque = kp * (q_target - q) + kd * (qdot_target - qdot), clamped to the URDF effort
/// limit, computed at every 1 kHz physics step (see JointDynamics::servo_tracks_velocity).
struct PdGains {
  std::array<double, kJointCount> kp_nm_per_rad{20000, 20000, 20000, 20000, 15000, 15000,
                                                20000, 20000, 20000, 20000, 15000, 15000};
  std::array<double, kJointCount> kd_nms_per_rad{100, 100, 100, 100, 80, 80, 100, 100, 100, 100, 80, 80};
};

/// Passive joint properties written into the MJCF.
struct JointDynamics {
  /// Reflected rotor inertia of a harmonic drive [kg m^2]; also keeps the explicit PD damping
  /// term stable at 1 kHz on the light ankle links (kd * dt / inertia << 2).
  double armature_kgm2 = 0.1;
  double damping_nms_per_rad = 0.5;  ///< viscous friction of the gearbox
  bool limit_torque_to_urdf_effort = true;
  /// The drive's interpolator, as on a harmonic-drive position servo fed at the control rate: each
  /// new setpoint is reached by a ramp over the tick's physics steps, and the ramp's velocity (at most
  /// the URDF velocity limit) is the servo's velocity target, so a moving target is tracked without
  /// the kd/kp lag of a PD that damps toward zero velocity. The driver derives the velocity from the
  /// command stream (two consecutive setpoints): the commander sends positions, as to real drives.
  /// false: the setpoint is applied at once with zero velocity target (the old model).
  bool servo_tracks_velocity = true;

  /// The `joint_dynamics:` section's rows (src/sim_params.cpp).
  static const walk::config::ParamTable<JointDynamics>& describe();
};

/// Structural compliance: an elastic element between each drive's output and its link (harmonic-drive
/// flex, bolted connections, link bending lumped into one torsional spring on the joint axis). The
/// encoders sit on the motor side and do not see it; the ground truth does. A joint with stiffness 0 is
/// rigid. Stiffness is divided by `scale` (1 = calibrated, 2 = twice as compliant); scale 0 builds no
/// compliance at all; a live change rescales the springs (walkctl set sim compliance_scale X).
struct Compliance {
  std::array<double, kJointCount> stiffness_nm_per_rad{0, 1500, 8000, 8000, 6000, 0, 0, 1500, 8000, 8000, 6000, 0};
  std::array<double, kJointCount> damping_nms_per_rad{0, 30, 40, 40, 20, 0, 0, 30, 40, 40, 20, 0};
  double armature_kgm2 = 0.01;  ///< keeps the stiff spring on the light foot stable at 1 kHz
  /// Axial spring of each foot between its ankle and its sole (the F/T mount, the sole's rubber and bolted
  /// plates): a slide along the ankle frame's z, below the last drive, out of the encoders' view [N/m];
  /// 0 = rigid. Divided by `scale` like the hinges.
  double foot_axial_stiffness_n_per_m = 0.0;
  double foot_axial_damping_ns_per_m = 0.0;
  double foot_axial_armature_kg = 0.05;  ///< keeps the stiff slide on the light foot stable at 1 kHz
  double scale = 1.0;

  /// The `compliance:` section's numbers (src/sim_params.cpp; the per-joint arrays are read beside them).
  static const walk::config::ParamTable<Compliance>& describe();
};

/// Name of the compliant hinge in series with actuated joint `joint` (MJCF; not a URDF joint).
inline std::string flex_joint_name(const char* joint) { return std::string(joint) + "_flex"; }
/// Name of the axial slide below actuated joint `joint` (an ankle roll; MJCF; not a URDF joint).
inline std::string axial_joint_name(const char* joint) { return std::string(joint) + "_axial"; }

/// Sole-ground contact, MuJoCo soft-constraint parameters.
struct ContactParams {
  double solref_timeconst_s = 0.004;                ///< >= 2 timesteps at 1 kHz (MuJoCo's stability rule)
  double solref_dampratio = 1.0;                    ///< critically damped: no bounce
  std::array<double, 3> solimp{0.95, 0.99, 0.001};  ///< dmin, dmax, width [m]
  /// MuJoCo's soft friction lets a loaded sole creep under a torque well inside the friction cone
  /// (measured: 1-3 deg of stance-foot yaw per step from the swing leg's reaction); the noslip
  /// post-solver removes that creep, as a rubber sole on a floor does not creep. 0 disables.
  int noslip_iterations = 0;
  /// Torsional friction of the sole's contact patch [m] (MuJoCo condim 4: yaw torque limit = this x
  /// normal force per contact). A point contact has none; a 0.25 x 0.17 m rubber patch resists about
  /// mu x its mean radius. 0 = condim 3 (no torsional friction).
  double torsional_friction_m = 0.0;

  /// The `contact:` section's rows (src/sim_params.cpp; `solimp` is read beside them).
  static const walk::config::ParamTable<ContactParams>& describe();
  // Friction comes from the terrain (Terrain::ground_friction, per obstacle): MuJoCo takes the
  // larger of the two geoms' friction, and the soles carry a negligible one.
};

/// Measurement errors of the hardware-like SensorSample. Standard deviations; 0 disables.
struct SensorNoise {
  double joint_position_rad = 0.0;
  double joint_velocity_rad_s = 0.0;
  double force_n = 0.0;
  double torque_nm = 0.0;
  double bump_m = 0.0;
  double bump_quantisation_m = 1.0 / 2800.0;  ///< one encoder count; 0 = continuous
  double bump_dropout_probability = 0.0;
  double imu_orientation_rad = 0.0;  ///< small rotation noise (rotation-vector components)
  double gyro_rad_s = 0.0;
  double accelerometer_m_s2 = 0.0;

  /// The `noise:` section's rows (src/sim_params.cpp; docs/parameters.md).
  static const walk::config::ParamTable<SensorNoise>& describe();
};

/// Symmetric slightly bent stance, soles flat: hip pitch + knee + ankle pitch = 0 per leg, the feet
/// `feet_y_separation_m` apart (ankle centres), found by the leg IK (initial_pose.cpp).
struct StancePose {
  double hip_pitch_rad = -0.275;
  double knee_rad = 0.55;
  double ankle_pitch_rad = -0.275;
  double feet_y_separation_m = 0.195;  ///< 0.195: legs vertical under the hips at +-0.0975

  /// The `initial_pose:` section's rows (src/sim_params.cpp); the soles-flat sum is checked beside them.
  static const walk::config::ParamTable<StancePose>& describe();
};

/// The simulator config's own top-level numbers (beside the drivers' shared keys, walk_runtime/driver_process.hpp,
/// and the text keys `timing`, `urdf`, `scenario`); src/sim_params.cpp, docs/parameters.md.
struct SimProcessKeys {
  int control_rate_hz = 200;  ///< a divisor of the 1 kHz physics rate (checked beside the row)
  double max_sim_time_s = 0.0;
  int seed = 1;

  static const walk::config::ParamTable<SimProcessKeys>& describe();
};

struct SimConfig {
  double timestep_s = 0.001;
  PdGains gains;
  JointDynamics joints;
  Compliance compliance;
  ContactParams contact;
  SensorNoise noise;
  SensorFaultConfig faults;  ///< injected faults, after the noise (all off by default)
  /// Unmodelled encoder error: encoder = q_true + offset. The driver servos the encoder onto the
  /// target, so the true joint settles at target - offset while the reading says target.
  std::array<double, kJointCount> encoder_offset_rad{};
  std::uint64_t noise_seed = 1;
  Terrain terrain;
};

}  // namespace walk_sim
