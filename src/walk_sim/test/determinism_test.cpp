// Same seed -> bit-identical SensorSample streams; a different seed -> a different stream.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "test_support.hpp"
#include "walk_sim/simulation.hpp"

namespace walk_sim {
namespace {

SimConfig noisy_config(std::uint64_t seed) {
  SimConfig config;
  config.noise_seed = seed;
  config.noise.joint_position_rad = 1e-4;
  config.noise.joint_velocity_rad_s = 1e-3;
  config.noise.force_n = 2.0;
  config.noise.torque_nm = 0.2;
  config.noise.bump_m = 0.0005;
  config.noise.bump_dropout_probability = 0.05;
  config.noise.imu_orientation_rad = 1e-3;
  config.noise.gyro_rad_s = 1e-3;
  config.noise.accelerometer_m_s2 = 0.05;
  return config;
}

/// The sample as raw bytes, field by field (no padding; NaNs of dropped readings compare too).
void append_bytes(std::vector<unsigned char>& bytes, const SensorSample& s) {
  const auto add = [&bytes](const void* p, std::size_t n) {
    const auto* c = static_cast<const unsigned char*>(p);
    bytes.insert(bytes.end(), c, c + n);
  };
  add(&s.tick, sizeof s.tick);
  add(&s.time_s, sizeof s.time_s);
  add(s.joint_position_rad.data(), sizeof s.joint_position_rad);
  add(s.joint_velocity_rad_s.data(), sizeof s.joint_velocity_rad_s);
  add(s.ankle_wrench.data(), sizeof s.ankle_wrench);
  add(s.bump_compression_m.data(), sizeof s.bump_compression_m);
  for (const auto& foot : s.bump_valid)
    for (bool v : foot) bytes.push_back(v ? 1 : 0);
  add(s.imu_orientation_wxyz.data(), sizeof s.imu_orientation_wxyz);
  add(s.imu_angular_velocity_rad_s.data(), sizeof s.imu_angular_velocity_rad_s);
  add(s.imu_linear_acceleration_m_s2.data(), sizeof s.imu_linear_acceleration_m_s2);
}

struct Stream {
  std::vector<unsigned char> bytes;
  int dropped = 0;
};

Stream run(std::uint64_t seed) {
  Simulation sim(test::urdf_path(), noisy_config(seed));
  const auto pose = test::bent_knee_pose(0.5);
  sim.reset(pose);
  Stream result;
  SensorSample sample;
  for (int tick = 0; tick < 1000; ++tick) {
    auto target = pose;
    target[2] += 0.05 * std::sin(0.01 * tick);  // some motion, so the physics is exercised too
    sim.set_joint_targets(target);
    EXPECT_EQ(sim.step(1), StepStatus::kOk);
    sim.read_sensors(sample);
    append_bytes(result.bytes, sample);
    for (const auto& foot : sample.bump_valid)
      for (bool v : foot) result.dropped += v ? 0 : 1;
  }
  return result;
}

TEST(Determinism, SameSeedGivesBitIdenticalSamples) {
  const Stream a = run(11);
  const Stream b = run(11);
  ASSERT_EQ(a.bytes.size(), b.bytes.size());
  EXPECT_EQ(0, std::memcmp(a.bytes.data(), b.bytes.data(), a.bytes.size()));
  // 8000 readings at 5 % dropout: about 400 flagged invalid.
  EXPECT_GT(a.dropped, 300);
  EXPECT_LT(a.dropped, 500);
}

TEST(Determinism, DifferentSeedsDiffer) {
  const Stream a = run(11);
  const Stream b = run(12);
  ASSERT_EQ(a.bytes.size(), b.bytes.size());
  EXPECT_NE(0, std::memcmp(a.bytes.data(), b.bytes.data(), a.bytes.size()));
}

TEST(Determinism, ResetRestartsTheSameStream) {
  Simulation sim(test::urdf_path(), noisy_config(5));
  SensorSample first, again;
  sim.reset(test::bent_knee_pose(0.5));
  sim.step(10);
  sim.read_sensors(first);
  sim.reset(test::bent_knee_pose(0.5));
  sim.step(10);
  sim.read_sensors(again);
  std::vector<unsigned char> a, b;
  append_bytes(a, first);
  append_bytes(b, again);
  EXPECT_EQ(a, b);
}

}  // namespace
}  // namespace walk_sim
