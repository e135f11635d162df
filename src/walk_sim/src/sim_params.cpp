// The simulator's declared parameters where a config section is a flat struct of numbers (the ParamTable
// rows every process shares: walk_config/param_table.hpp). sim_config_yaml.cpp reads the sections through
// them and docs/parameters.md is rendered from them. None is live: the simulator's live parameters are
// its PD and compliance scales (docs/architecture.md).
#include "walk_sim/sim_config.hpp"

namespace walk_sim {

const walk::config::ParamTable<SensorNoise>& SensorNoise::describe() {
  static const walk::config::ParamTable<SensorNoise> table{
      {"joint_position_rad", "rad", &SensorNoise::joint_position_rad, 0.0, 0.1, false,
       "encoder noise, standard deviation"},
      {"joint_velocity_rad_s", "rad/s", &SensorNoise::joint_velocity_rad_s, 0.0, 10.0, false,
       "joint velocity noise, standard deviation"},
      {"force_n", "N", &SensorNoise::force_n, 0.0, 100.0, false, "F/T force noise, standard deviation"},
      {"torque_nm", "N m", &SensorNoise::torque_nm, 0.0, 10.0, false, "F/T torque noise, standard deviation"},
      {"bump_m", "m", &SensorNoise::bump_m, 0.0, 0.01, false, "bump plunger noise, standard deviation"},
      {"bump_quantisation_m", "m", &SensorNoise::bump_quantisation_m, 0.0, 0.005, false,
       "bump encoder step (one count of 2800 per metre); 0 = continuous"},
      {"bump_dropout_probability", "1", &SensorNoise::bump_dropout_probability, 0.0, 1.0, false,
       "chance per tick that a plunger reading is marked invalid"},
      {"imu_orientation_rad", "rad", &SensorNoise::imu_orientation_rad, 0.0, 0.1, false,
       "IMU orientation noise (rotation-vector components), standard deviation"},
      {"gyro_rad_s", "rad/s", &SensorNoise::gyro_rad_s, 0.0, 1.0, false, "gyro noise, standard deviation"},
      {"accelerometer_m_s2", "m/s^2", &SensorNoise::accelerometer_m_s2, 0.0, 10.0, false,
       "accelerometer noise, standard deviation"},
  };
  return table;
}

const walk::config::ParamTable<JointDynamics>& JointDynamics::describe() {
  static const walk::config::ParamTable<JointDynamics> table{
      {"armature_kgm2", "kg m^2", &JointDynamics::armature_kgm2, 0.0, 10.0, false,
       "reflected rotor inertia of a harmonic drive"},
      {"damping_nms_per_rad", "N m s/rad", &JointDynamics::damping_nms_per_rad, 0.0, 1000.0, false,
       "viscous friction of the gearbox"},
      {"limit_torque_to_urdf_effort", &JointDynamics::limit_torque_to_urdf_effort, false,
       "each drive's torque clamped to its URDF effort limit"},
      {"servo_tracks_velocity", &JointDynamics::servo_tracks_velocity, false,
       "the drive ramps to each setpoint over the tick and tracks the ramp's velocity (off: PD toward zero velocity)"},
  };
  return table;
}

const walk::config::ParamTable<Compliance>& Compliance::describe() {
  static const walk::config::ParamTable<Compliance> table{
      {"armature_kgm2", "kg m^2", &Compliance::armature_kgm2, 0.0, 1.0, false,
       "armature of each compliant hinge (keeps the stiff spring on the light foot stable at 1 kHz)"},
      {"foot_axial_stiffness_n_per_m", "N/m", &Compliance::foot_axial_stiffness_n_per_m, 0.0, 1e7, false,
       "axial spring of each foot between ankle and sole (F/T mount, sole rubber); 0 = rigid"},
      {"foot_axial_damping_ns_per_m", "N s/m", &Compliance::foot_axial_damping_ns_per_m, 0.0, 1e5, false,
       "damping of the foot's axial spring"},
      {"foot_axial_armature_kg", "kg", &Compliance::foot_axial_armature_kg, 0.0, 10.0, false,
       "armature of the foot's axial slide (numerical stability of the stiff spring at 1 kHz)"},
      {"scale", "1", &Compliance::scale, 0.0, 5.0, false,
       "divides every stiffness (1 = calibrated, 2 = the paper's 1-2 cm early touchdown; 0 = rigid); live as "
       "`walkctl set sim compliance_scale X`"},
  };
  return table;
}

const walk::config::ParamTable<ContactParams>& ContactParams::describe() {
  static const walk::config::ParamTable<ContactParams> table{
      {"solref_timeconst_s", "s", &ContactParams::solref_timeconst_s, 0.002, 0.1, false,
       "MuJoCo contact time constant (at least 2 physics steps)"},
      {"solref_dampratio", "1", &ContactParams::solref_dampratio, 0.1, 10.0, false,
       "MuJoCo contact damping ratio (1: critically damped, no bounce)"},
      {"torsional_friction_m", "m", &ContactParams::torsional_friction_m, 0.0, 0.2, false,
       "torsional friction of the sole's contact patch (yaw torque = this x normal force); 0 = none"},
      {"noslip_iterations", "1", &ContactParams::noslip_iterations, 0, 100, false,
       "MuJoCo's noslip post-solver iterations (removes soft-friction creep); 0 = off"},
  };
  return table;
}

const walk::config::ParamTable<GroundUnevenness>& GroundUnevenness::describe() {
  static const walk::config::ParamTable<GroundUnevenness> table{
      {"max_m", "m", &GroundUnevenness::max_m, 0.0, 0.02, false,
       "each strip is raised by a seeded random height in [0, max_m]; 0 = flat"},
      {"strip_m", "m", &GroundUnevenness::strip_m, 0.02, 2.0, false, "strip length along the path"},
      {"from_x_m", "m", &GroundUnevenness::from_x_m, -100.0, 100.0, false, "first strip's start (world x)"},
      {"to_x_m", "m", &GroundUnevenness::to_x_m, -100.0, 100.0, false, "last strip's end (world x)"},
  };
  return table;
}

const walk::config::ParamTable<SimProcessKeys>& SimProcessKeys::describe() {
  static const walk::config::ParamTable<SimProcessKeys> table{
      {"control_rate_hz", "Hz", &SimProcessKeys::control_rate_hz, 1, 1000, false,
       "control ticks per second; 1000 / rate must be a whole number (physics steps per tick)"},
      {"max_sim_time_s", "s", &SimProcessKeys::max_sim_time_s, 0.0, 1e6, false,
       "exit 0 once this sim time is published; 0 = run until stopped"},
      {"seed", "1", &SimProcessKeys::seed, 0, 2147483647, false,
       "seeds the sensor noise: the same seed and commands give bit-identical sensor streams"},
  };
  return table;
}

const walk::config::ParamTable<SensorFaultConfig>& SensorFaultConfig::describe() {
  static const walk::config::ParamTable<SensorFaultConfig> table{
      {"bump_noise_m", "m", &SensorFaultConfig::bump_noise_m, 0.0, 0.02, false,
       "extra noise of a `bump_noisy` plunger, standard deviation (clamped to the travel)"},
      {"bump_dropout_rate", "1", &SensorFaultConfig::bump_dropout_rate, 0.0, 1.0, false,
       "chance per tick that a `bump_dropping` plunger's reading is flagged invalid"},
      {"ft_spike_n", "N", &SensorFaultConfig::ft_spike_n, 0.0, 2000.0, false,
       "size of an F/T spike (`ft_spike_rate`), random sign, one tick"},
  };
  return table;
}

const walk::config::ParamTable<StancePose>& StancePose::describe() {
  static const walk::config::ParamTable<StancePose> table{
      {"hip_pitch_rad", "rad", &StancePose::hip_pitch_rad, -0.53, 0.56, false, "both hips' pitch (URDF limits)"},
      {"knee_rad", "rad", &StancePose::knee_rad, 0.0, 1.45, false, "both knees"},
      {"ankle_pitch_rad", "rad", &StancePose::ankle_pitch_rad, -0.87, 0.69, false,
       "both ankles' pitch; hip + knee + ankle pitch must be 0 (soles flat)"},
      {"feet_y_separation_m", "m", &StancePose::feet_y_separation_m, 0.1, 0.4, false,
       "ankle centres apart (0.195: legs vertical under the hips)"},
  };
  return table;
}

const walk::config::ParamTable<Terrain>& Terrain::describe() {
  static const walk::config::ParamTable<Terrain> table{
      {"ground_height_error_m", "m", &Terrain::ground_height_error_m, -0.05, 0.05, false,
       "true floor height under the later steps (the plan assumes 0; the robot starts on z = 0)"},
      {"ground_error_start_x_m", "m", &Terrain::ground_error_start_x_m, -100.0, 100.0, false,
       "world x where the floor starts to leave z = 0"},
      {"ground_error_ramp_m", "m", &Terrain::ground_error_ramp_m, 0.01, 100.0, false,
       "the run over which it reaches ground_height_error_m"},
  };
  return table;
}

}  // namespace walk_sim
