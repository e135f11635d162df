#include "sensor_readout.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "model_loader.hpp"

namespace walk_sim {
namespace {

int sensor_adr(const mjModel* model, const std::string& name) {
  return model->sensor_adr[require_id(model, mjOBJ_SENSOR, name)];
}

}  // namespace

SensorReadout::SensorReadout(const mjModel* model, const SensorNoise& noise,
                             const std::array<double, kJointCount>& encoder_offset_rad, std::uint64_t seed,
                             double bump_ray_offset_m)
    : noise_(noise),
      encoder_offset_rad_(encoder_offset_rad),
      seed_(seed),
      bump_ray_offset_m_(bump_ray_offset_m),
      rng_(seed) {
  for (std::size_t j = 0; j < kJointCount; ++j) {
    joint_pos_adr_[j] = sensor_adr(model, std::string(kJointNames[j]) + "_pos");
    joint_vel_adr_[j] = sensor_adr(model, std::string(kJointNames[j]) + "_vel");
  }
  for (std::size_t f = 0; f < kFootCount; ++f) {
    force_adr_[f] = sensor_adr(model, std::string(kFtFrames[f]) + "_force");
    torque_adr_[f] = sensor_adr(model, std::string(kFtFrames[f]) + "_torque");
    foot_body_[f] = require_id(model, mjOBJ_BODY, kFootLinks[f]);
    for (std::size_t c = 0; c < kCornerCount; ++c) {
      range_adr_[f][c] = sensor_adr(model, std::string(kBumpFrames[f][c]) + "_range");
    }
  }
  quat_adr_ = sensor_adr(model, "imu_quat");
  gyro_adr_ = sensor_adr(model, "imu_gyro");
  accel_adr_ = sensor_adr(model, "imu_accel");
}

void SensorReadout::reseed() {
  rng_.seed(seed_);
  unit_normal_.reset();
  unit_uniform_.reset();
}

double SensorReadout::gaussian(double sigma) { return sigma > 0.0 ? sigma * unit_normal_(rng_) : 0.0; }

void SensorReadout::read(const mjModel* model, const mjData* data, SensorSample& out) {
  read_joints(data, out);
  for (std::size_t f = 0; f < kFootCount; ++f) {
    read_ankle_wrench(model, data, f, out.ankle_wrench[f]);
    read_bumps(data, f, out);
  }
  read_imu(data, out);
}

void SensorReadout::read_joints(const mjData* data, SensorSample& out) {
  for (std::size_t j = 0; j < kJointCount; ++j) {
    out.joint_position_rad[j] =
        data->sensordata[joint_pos_adr_[j]] + encoder_offset_rad_[j] + gaussian(noise_.joint_position_rad);
    out.joint_velocity_rad_s[j] = data->sensordata[joint_vel_adr_[j]] + gaussian(noise_.joint_velocity_rad_s);
  }
}

void SensorReadout::read_ankle_wrench(const mjModel* model, const mjData* data, std::size_t foot, Wrench& out) {
  const int body = foot_body_[foot];
  // Foot weight in foot axes: R^T * (0, 0, -m g).
  const mjtNum* r = data->xmat + 9 * body;
  const double weight = model->body_mass[body] * -model->opt.gravity[2];
  const double weight_foot[3] = {-weight * r[6], -weight * r[7], -weight * r[8]};
  const mjtNum* com = model->body_ipos + 3 * body;  // foot CoM in the foot (= ankle) frame
  double weight_moment[3];
  mju_cross(weight_moment, com, weight_foot);
  const mjtNum* force = data->sensordata + force_adr_[foot];
  const mjtNum* torque = data->sensordata + torque_adr_[foot];
  for (int i = 0; i < 3; ++i) {
    out.force_n[i] = -force[i] - weight_foot[i] + gaussian(noise_.force_n);
    out.torque_nm[i] = -torque[i] - weight_moment[i] + gaussian(noise_.torque_nm);
  }
}

void SensorReadout::read_bumps(const mjData* data, std::size_t foot, SensorSample& out) {
  for (std::size_t c = 0; c < kCornerCount; ++c) {
    const double range = data->sensordata[range_adr_[foot][c]];
    const double distance = range < 0.0 ? std::numeric_limits<double>::infinity() : range - bump_ray_offset_m_;
    double compression = std::clamp(kBumpTravelM - distance, 0.0, kBumpTravelM);
    compression += gaussian(noise_.bump_m);
    if (noise_.bump_quantisation_m > 0.0) {
      compression = std::round(compression / noise_.bump_quantisation_m) * noise_.bump_quantisation_m;
    }
    compression = std::clamp(compression, 0.0, kBumpTravelM);
    const bool dropped = noise_.bump_dropout_probability > 0.0 && unit_uniform_(rng_) < noise_.bump_dropout_probability;
    out.bump_valid[foot][c] = !dropped;
    out.bump_compression_m[foot][c] = dropped ? std::numeric_limits<double>::quiet_NaN() : compression;
  }
}

void SensorReadout::read_imu(const mjData* data, SensorSample& out) {
  const mjtNum* quat = data->sensordata + quat_adr_;
  double rotation_noise[3] = {gaussian(noise_.imu_orientation_rad), gaussian(noise_.imu_orientation_rad),
                              gaussian(noise_.imu_orientation_rad)};
  double noise_quat[4];  // rotation by the noise vector (axis * angle)
  const double angle = mju_norm3(rotation_noise);
  if (angle > 0.0) {
    double axis[3] = {rotation_noise[0] / angle, rotation_noise[1] / angle, rotation_noise[2] / angle};
    mju_axisAngle2Quat(noise_quat, axis, angle);
  } else {
    mju_unit4(noise_quat);
  }
  double noisy[4];
  mju_mulQuat(noisy, quat, noise_quat);
  mju_normalize4(noisy);
  for (int i = 0; i < 4; ++i) out.imu_orientation_wxyz[i] = noisy[i];
  for (int i = 0; i < 3; ++i) {
    out.imu_angular_velocity_rad_s[i] = data->sensordata[gyro_adr_ + i] + gaussian(noise_.gyro_rad_s);
    out.imu_linear_acceleration_m_s2[i] = data->sensordata[accel_adr_ + i] + gaussian(noise_.accelerometer_m_s2);
  }
}

}  // namespace walk_sim
