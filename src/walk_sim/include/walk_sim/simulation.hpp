#pragma once
// MuJoCo simulation of the Surena V lower limb, driven like the real position-controlled robot.
#include <array>
#include <memory>
#include <string>

#include "walk_sim/sensor_faults.hpp"
#include "walk_sim/sensor_sample.hpp"
#include "walk_sim/sim_config.hpp"

struct mjModel_;
struct mjData_;

namespace walk_sim {

class SensorReadout;

enum class StepStatus {
  kOk,
  kDiverged,  ///< MuJoCo flagged a bad acceleration (it reset its data): call reset()
};

/// The physics: a MuJoCo model built from the URDF (MjcfBuilder) on the configured terrain, joint
/// PD drivers of finite stiffness, hardware-like sensors and ground truth.
///
/// Timing: step() runs mj_step2 then mj_step1, so after it positions, velocities and the
/// position/velocity-stage sensors (encoders, bump rangefinders, IMU orientation and gyro) are at
/// time_s(), while acceleration-stage quantities (ankle F/T, accelerometer, contact forces in the
/// ground truth) belong to the start of the last step, one timestep earlier.
class Simulation {
 public:
  /// Builds and compiles the model; throws std::runtime_error with the URDF or MuJoCo message.
  Simulation(const std::string& urdf_path, const SimConfig& config);
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  /// Places the robot at rest in `standing_pose` (joint targets too), base upright above (x, y),
  /// lowered so that the lowest sole point touches the true ground plane (obstacles ignored).
  /// Re-seeds the sensor noise, so runs after reset() are reproducible.
  void reset(const std::array<double, kJointCount>& standing_pose_rad, double base_x_m = 0.0, double base_y_m = 0.0);
  /// Teleports the robot to a base pose and true joint angles, at rest, with the drivers holding
  /// them (for tests and scenario set-up; the physics resumes from there).
  void place(const Pose& base_in_world, const std::array<double, kJointCount>& joint_true_rad);
  /// Targets of the joint drivers, as the encoder sees them (the driver servos the encoder). With
  /// servo_tracks_velocity the next step(n) ramps from the previous setpoint to this one over its n
  /// physics steps, the ramp's velocity being the servo's velocity target.
  void set_joint_targets(const std::array<double, kJointCount>& target_rad);
  /// Live gain change of the drivers (no recompile).
  void set_pd_gains(const PdGains& gains);
  /// Live rescale of the structural compliance (stiffness = calibrated / scale, scale > 0). No effect
  /// when the model was built without compliance (scale 0 in the config).
  void set_compliance_scale(double scale);
  /// Live change of the injected sensor faults (walkctl set sim fault_...).
  void set_sensor_faults(const SensorFaultConfig& faults) { faults_.set_config(faults); }
  const SensorFaults& sensor_faults() const { return faults_; }
  /// Deflection of each joint's elastic element [rad] (0 where rigid): ground truth, never a sensor.
  std::array<double, kJointCount> deflection_rad() const;
  /// Advances n physics steps; no allocation.
  StepStatus step(int n = 1);

  /// Draws this sample's noise from the seeded generator: one call per published sample.
  void read_sensors(SensorSample& out);
  void read_ground_truth(GroundTruth& out) const;

  double time_s() const;
  double timestep_s() const;
  double total_mass_kg() const;
  const std::string& mjcf() const { return mjcf_; }
  const mjModel_* model() const { return model_; }
  const mjData_* data() const { return data_; }

 private:
  void record_contact_wrenches();
  /// The actuators' ctrl for physics step i of n of the current ramp (servo_tracks_velocity).
  void apply_servo_setpoint(int i, int n);

  SimConfig config_;
  std::string mjcf_;
  mjModel_* model_ = nullptr;
  mjData_* data_ = nullptr;
  std::unique_ptr<SensorReadout> readout_;
  SensorFaults faults_;
  std::array<int, kJointCount> joint_qpos_adr_{};
  std::array<int, kJointCount> joint_dof_adr_{};
  std::array<int, kJointCount> actuator_id_{};
  std::array<int, kJointCount> flex_joint_{};   // -1: rigid
  std::array<int, kJointCount> axial_joint_{};  // the foot's axial slide, on the ankle rolls' entries; -1: none
  // The drive's interpolator: from the previous to the new setpoint (motor side, encoder offset removed).
  std::array<double, kJointCount> setpoint_from_rad_{};
  std::array<double, kJointCount> setpoint_to_rad_{};
  std::array<double, kJointCount> velocity_limit_rad_s_{};
  bool ramp_pending_ = false;
  std::array<int, kFootCount> foot_body_{};
  std::array<int, kFootCount> sole_site_{};
  std::array<std::array<int, kCornerCount>, kFootCount> corner_site_{};
  int pelvis_body_ = -1;
  std::uint64_t tick_ = 0;
  std::array<Wrench, kFootCount> contact_wrench_world_{};
  std::array<double, kFootCount> contact_force_peak_n_{};  ///< over the last step() call
  std::array<bool, kFootCount> in_contact_{};
};

}  // namespace walk_sim
