// The injected sensor faults (walk_sim::SensorFaults): each fault alone, determinism, and nothing at all
// when no fault is configured.
#include "walk_sim/sensor_faults.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace walk_sim {
namespace {

SensorSample sample_at(double time_s, double compression_m = 0.01) {
  SensorSample s;
  s.time_s = time_s;
  for (auto& foot : s.bump_compression_m) foot.fill(compression_m);
  for (auto& foot : s.bump_valid) foot.fill(true);
  for (auto& w : s.ankle_wrench) w.force_n = {0.0, 0.0, 200.0};
  return s;
}

/// Applies the faults of `config` to `count` samples 5 ms apart (each corner at 0.01 m) and hands each to `check`.
template <typename Check>
void apply_to_samples(const SensorFaultConfig& config, int count, const Check& check) {
  SensorFaults faults(config);
  for (int k = 0; k < count; ++k) {
    SensorSample s = sample_at(0.005 * k);
    faults.apply(s);
    check(s);
  }
}

/// The share of those samples for which `event` (which may check the sample too) says true.
template <typename Event>
double share_of(const SensorFaultConfig& config, int count, const Event& event) {
  int events = 0;
  apply_to_samples(config, count, [&](const SensorSample& s) { events += event(s) ? 1 : 0; });
  return static_cast<double>(events) / count;
}

TEST(SensorFaults, NoFaultChangesNothing) {
  SensorFaults faults;
  EXPECT_FALSE(faults.config().any());
  EXPECT_EQ(faults.describe(), "");
  for (int k = 0; k < 100; ++k) {
    SensorSample s = sample_at(0.005 * k, 0.001 * (k % 20));
    const SensorSample before = s;
    faults.apply(s);
    EXPECT_EQ(s.bump_compression_m, before.bump_compression_m);
    EXPECT_EQ(s.bump_valid, before.bump_valid);
    EXPECT_EQ(s.ankle_wrench[0].force_n, before.ankle_wrench[0].force_n);
    EXPECT_EQ(s.imu_orientation_wxyz, before.imu_orientation_wxyz);
  }
}

TEST(SensorFaults, DeadCornerReadsZeroAndValid) {
  SensorFaultConfig config;
  config.bump_dead[0][1] = true;
  SensorFaults faults(config);
  SensorSample s = sample_at(0.0, 0.02);
  faults.apply(s);
  EXPECT_EQ(s.bump_compression_m[0][1], 0.0);
  EXPECT_TRUE(s.bump_valid[0][1]);
  EXPECT_EQ(s.bump_compression_m[0][0], 0.02);
  EXPECT_EQ(faults.describe(), "r_B dead");
}

TEST(SensorFaults, StuckCornerHoldsTheValueWhenTheFaultBegan) {
  SensorFaults faults;
  SensorSample s = sample_at(0.0, 0.015);
  faults.apply(s);
  SensorFaultConfig config;
  config.bump_stuck[1][3] = true;
  faults.set_config(config);
  s = sample_at(0.005, 0.012);
  faults.apply(s);
  EXPECT_EQ(s.bump_compression_m[1][3], 0.012);  // the first sample of the fault
  for (double c : {0.0, 0.02, 0.005}) {
    s = sample_at(0.01, c);
    faults.apply(s);
    EXPECT_EQ(s.bump_compression_m[1][3], 0.012);
    EXPECT_EQ(s.bump_compression_m[1][2], c);
  }
  faults.set_config({});
  s = sample_at(0.02, 0.003);
  faults.apply(s);
  EXPECT_EQ(s.bump_compression_m[1][3], 0.003);
}

TEST(SensorFaults, NoisyCornerStaysInTheTravel) {
  SensorFaultConfig config;
  config.bump_noisy[0][0] = true;
  config.bump_noise_m = 0.005;
  double spread = 0.0;
  apply_to_samples(config, 200, [&](const SensorSample& s) {
    const double c = s.bump_compression_m[0][0];
    EXPECT_GE(c, 0.0);
    EXPECT_LE(c, 0.02);
    spread += std::abs(c - 0.01) / 200;
    EXPECT_EQ(s.bump_compression_m[0][1], 0.01);
  });
  EXPECT_GT(spread, 0.002);
}

TEST(SensorFaults, DroppingCornerIsInvalidAtItsRate) {
  SensorFaultConfig config;
  config.bump_dropping[1][0] = true;
  config.bump_dropout_rate = 0.25;
  const double dropped = share_of(config, 2000, [](const SensorSample& s) {
    EXPECT_TRUE(s.bump_valid[1][1]);
    if (s.bump_valid[1][0]) return false;
    EXPECT_TRUE(std::isnan(s.bump_compression_m[1][0]));
    return true;
  });
  EXPECT_NEAR(dropped, 0.25, 0.03);
}

TEST(SensorFaults, ForceSpikesAndBias) {
  SensorFaultConfig config;
  config.ft_spike_rate[0] = 0.1;
  config.ft_spike_n = 400.0;
  config.ft_bias_n[1] = -60.0;
  const double spikes = share_of(config, 1000, [](const SensorSample& s) {
    EXPECT_EQ(s.ankle_wrench[1].force_n[2], 140.0);
    const double fz = s.ankle_wrench[0].force_n[2];
    if (fz == 200.0) return false;
    EXPECT_EQ(std::abs(fz - 200.0), 400.0);
    return true;
  });
  EXPECT_NEAR(spikes, 0.1, 0.03);
}

TEST(SensorFaults, ImuDriftGrowsAboutItsAxisAndRepairs) {
  SensorFaultConfig config;
  config.imu_drift_rad_per_s = {0.0, 0.02, 0.0};
  SensorFaults faults(config);
  SensorSample s;
  for (int k = 0; k <= 200; ++k) {
    s = sample_at(0.005 * k);
    faults.apply(s);
  }
  // 1 s at 0.02 rad/s about y: q = (cos 0.01, 0, sin 0.01, 0).
  EXPECT_NEAR(s.imu_orientation_wxyz[0], std::cos(0.01), 1e-9);
  EXPECT_NEAR(s.imu_orientation_wxyz[2], std::sin(0.01), 1e-9);
  faults.set_config({});
  s = sample_at(1.005);
  faults.apply(s);
  EXPECT_EQ(s.imu_orientation_wxyz, (QuatWxyz{1, 0, 0, 0}));
}

TEST(SensorFaults, SameSeedSameStreamAfterReset) {
  SensorFaultConfig config;
  config.bump_noisy[0][2] = true;
  config.bump_dropping[1][1] = true;
  config.ft_spike_rate = {0.2, 0.2};
  SensorFaults faults(config);
  std::vector<double> first, second;
  for (auto* out : {&first, &second}) {
    faults.reset();
    for (int k = 0; k < 100; ++k) {
      SensorSample s = sample_at(0.005 * k);
      faults.apply(s);
      out->push_back(s.bump_compression_m[0][2] + s.ankle_wrench[0].force_n[2] + (s.bump_valid[1][1] ? 1 : 0));
    }
  }
  EXPECT_EQ(first, second);
}

TEST(SensorFaults, CornerMasksAndNames) {
  PerFootCorner<bool> corners{};
  corners[0][1] = corners[1][3] = true;
  EXPECT_EQ(corner_mask(corners), 2u + 128u);
  EXPECT_EQ(corners_of_mask(130u), corners);
  EXPECT_EQ(corner_name(1, 2), "l_C");
  EXPECT_EQ(corner_by_name("r_D"), std::make_pair(std::size_t{0}, std::size_t{3}));
  EXPECT_FALSE(corner_by_name("x_A"));
}

}  // namespace
}  // namespace walk_sim
