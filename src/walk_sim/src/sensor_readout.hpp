#pragma once
// Turns MuJoCo sensordata into a SensorSample with the configured hardware errors.
#include <mujoco/mujoco.h>

#include <array>
#include <random>

#include "walk_sim/sensor_sample.hpp"
#include "walk_sim/sim_config.hpp"

namespace walk_sim {

/// Bump plunger model: distance d from the corner along the sole's -z to whatever is below,
/// compression = clamp(travel - d, 0, travel); then Gaussian noise, quantisation to the encoder
/// step, clamp, and dropout (flagged invalid, value NaN).
/// Ankle F/T: MuJoCo's force/torque sensor at the ankle site gives the wrench the ankle pitch link
/// applies to the foot (foot frame, about the ankle). The ground's wrench on the foot is minus that,
/// minus the foot's own weight (a static tare using the true foot orientation, as a calibrated
/// driver would). The foot's inertial term m*a is not removed: it shows during swing (1.81 kg).
class SensorReadout {
 public:
  static constexpr double kBumpTravelM = 0.02;

  SensorReadout(const mjModel* model, const SensorNoise& noise,
                const std::array<double, kJointCount>& encoder_offset_rad, std::uint64_t seed,
                double bump_ray_offset_m);

  void reseed();
  void read(const mjModel* model, const mjData* data, SensorSample& out);

 private:
  double gaussian(double sigma);
  void read_joints(const mjData* data, SensorSample& out);
  void read_ankle_wrench(const mjModel* model, const mjData* data, std::size_t foot, Wrench& out);
  void read_bumps(const mjData* data, std::size_t foot, SensorSample& out);
  void read_imu(const mjData* data, SensorSample& out);

  SensorNoise noise_;
  std::array<double, kJointCount> encoder_offset_rad_;
  std::uint64_t seed_;
  double bump_ray_offset_m_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> unit_normal_{0.0, 1.0};
  std::uniform_real_distribution<double> unit_uniform_{0.0, 1.0};
  std::array<int, kJointCount> joint_pos_adr_{}, joint_vel_adr_{};
  std::array<int, kFootCount> force_adr_{}, torque_adr_{}, foot_body_{};
  std::array<std::array<int, kCornerCount>, kFootCount> range_adr_{};
  int quat_adr_ = 0, gyro_adr_ = 0, accel_adr_ = 0;
};

}  // namespace walk_sim
