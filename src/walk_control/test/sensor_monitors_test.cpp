// The sensor-fault checks of the layers: BumpCornerMonitor, ForceSensorMonitor, ImuDriftMonitor.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "test_helpers.hpp"
#include "walk_control/bump_corner_monitor.hpp"
#include "walk_control/force_sensor_monitor.hpp"
#include "walk_control/imu_drift_monitor.hpp"

namespace walk_control {
namespace {

using test::kDt;
constexpr double kCount = 1.0 / 2800.0;

/// A foot stepping: free (0) for 0.9 s, then landing over 0.05 s and standing (0.02) for 0.9 s.
double step_cycle_compression(int tick) {
  const int in_cycle = tick % 360;
  if (in_cycle < 180) return 0.0;
  return std::min(0.02, 0.02 * (in_cycle - 180) / 10.0);
}

BumpReading cycle_reading(int tick) {
  BumpReading r;
  r.compression_m.fill(std::round(step_cycle_compression(tick) / kCount) * kCount);
  return r;
}

/// Screens cycle_reading(k) for k in [0, ticks), each changed by `change` first; the last screen.
template <typename Change>
CornerScreen screen_cycles(BumpCornerMonitor& monitor, int ticks, const Change& change) {
  CornerScreen s;
  for (int k = 0; k < ticks; ++k) {
    BumpReading r = cycle_reading(k);
    change(r);
    s = monitor.screen(r, kDt);
  }
  return s;
}

TEST(BumpCornerMonitor, HealthyStepsDistrustNothing) {
  BumpCornerMonitor monitor;
  for (int k = 0; k < 2000; ++k) {
    BumpReading r = cycle_reading(k);
    r.compression_m[0] = std::round(step_cycle_compression(k + 3) / kCount) * kCount;  // lands a little earlier
    const CornerScreen s = monitor.screen(r, kDt);
    ASSERT_EQ(s.trusted, 4) << k;
    ASSERT_TRUE(s.usable);
  }
}

TEST(BumpCornerMonitor, DeadOrStuckCornerIsFrozenOnceTheOthersMove) {
  for (double held : {0.0, 0.02, 0.011}) {
    BumpCornerMonitor monitor;
    CornerScreen s;
    int first_frozen = -1;
    for (int k = 0; k < 800; ++k) {
      BumpReading r = cycle_reading(k);
      r.compression_m[2] = held;
      s = monitor.screen(r, kDt);
      if (first_frozen < 0 && s.fault[2] == CornerFault::kFrozen) first_frozen = k;
    }
    EXPECT_EQ(s.fault[2], CornerFault::kFrozen) << held;
    EXPECT_FALSE(s.reading.valid[2]);
    EXPECT_EQ(s.trusted, 3);
    EXPECT_TRUE(s.usable);
    // Not before the others moved and disagree: the first landing (0, 0.011) or lift-off (0.02).
    EXPECT_GT(first_frozen, held == 0.02 ? 360 : 180) << held;
    EXPECT_LT(first_frozen, held == 0.02 ? 400 : 230) << held;
  }
}

TEST(BumpCornerMonitor, FrozenCornerIsTrustedAgainWhenItMoves) {
  BumpCornerMonitor monitor;
  screen_cycles(monitor, 400, [](BumpReading& r) { r.compression_m[1] = 0.0; });
  BumpReading r = cycle_reading(400);
  r.compression_m[1] = 0.003;
  EXPECT_EQ(monitor.screen(r, kDt).fault[1], CornerFault::kNone);
}

TEST(BumpCornerMonitor, NoisyCornerIsDistrustedAndCleared) {
  BumpCornerMonitor monitor;
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 0.003);
  CornerScreen s = screen_cycles(monitor, 400, [&](BumpReading& r) {
    r.compression_m[3] = std::clamp(r.compression_m[3] + noise(rng), 0.0, 0.02);
  });
  EXPECT_EQ(s.fault[3], CornerFault::kNoisy);
  for (int k = 400; k < 1200; ++k) s = monitor.screen(cycle_reading(k), kDt);
  EXPECT_EQ(s.fault[3], CornerFault::kNone);
}

TEST(BumpCornerMonitor, CornerDroppingOutTooOftenIsDistrusted) {
  BumpCornerMonitor monitor;
  std::mt19937 rng(5);
  std::bernoulli_distribution drop(0.3);
  const CornerScreen s = screen_cycles(monitor, 400, [&](BumpReading& r) {
    if (drop(rng)) {
      r.valid[0] = false;
      r.compression_m[0] = std::nan("");
    }
  });
  EXPECT_EQ(s.fault[0], CornerFault::kDropping);
  EXPECT_FALSE(s.reading.valid[0]);
}

TEST(BumpCornerMonitor, TwoBadCornersLeaveNoEstimate) {
  BumpCornerMonitor monitor;
  const CornerScreen s = screen_cycles(monitor, 800, [](BumpReading& r) {
    r.compression_m[0] = 0.0;
    r.valid[1] = false;
  });
  EXPECT_EQ(s.trusted, 2);
  EXPECT_FALSE(s.usable);
  const BumpEstimate e = screened_estimate(test::geometry(), s);
  EXPECT_FALSE(e.height_valid);
  EXPECT_FALSE(e.plane_valid);
}

TEST(BumpCornerMonitor, ThreeCornerPlaneIgnoresTheBadCorner) {
  BumpCornerMonitor monitor;
  CornerScreen s = screen_cycles(monitor, 400, [](BumpReading& r) { r.compression_m[1] = 0.02; });
  s.reading = test::reading_for_angles(0.008, 0.05, -0.03);
  s.reading.compression_m[1] = 0.02;  // the stuck corner's value, which the fit must not use
  s.reading.valid[1] = false;
  const BumpEstimate e = screened_estimate(test::geometry(), s);
  ASSERT_TRUE(e.plane_valid);
  EXPECT_NEAR(e.pitch_rad, 0.05, 1e-9);
  EXPECT_NEAR(e.roll_rad, -0.03, 1e-9);
}

constexpr double kMass = 43.75;

ForceSensorInput standing(double right_n, double left_n) {
  ForceSensorInput in;
  in.fz_n = {right_n, left_n};
  in.desired_fz_n = {214.6, 214.6};
  in.vertical_specific_force_m_s2 = 9.81;
  in.accelerometer_valid = true;
  return in;
}

TEST(ForceSensorMonitor, SpikeIsHeldAndCounted) {
  ForceSensorMonitor monitor({kMass});
  monitor.screen(standing(214, 215), kDt);
  ForceScreen s = monitor.screen(standing(214 + 400, 215), kDt);
  EXPECT_TRUE(s.spike[0]);
  EXPECT_FALSE(s.spike[1]);
  EXPECT_DOUBLE_EQ(s.fz_n[0], 214.0);
  EXPECT_DOUBLE_EQ(s.fz_n[1], 215.0);
  s = monitor.screen(standing(214, 215 - 400), kDt);
  EXPECT_TRUE(s.spike[1]);
  EXPECT_EQ(monitor.spikes(), 2u);
}

TEST(ForceSensorMonitor, ForceTheAccelerometerSharesIsNoSpike) {
  ForceSensorMonitor monitor({kMass});
  monitor.screen(standing(0, 429), kDt);
  ForceSensorInput landing = standing(900, 429);  // touchdown chatter: the whole body decelerates
  landing.vertical_specific_force_m_s2 = (900.0 + 429.0) / kMass;
  const ForceScreen s = monitor.screen(landing, kDt);
  EXPECT_FALSE(s.spike[0]);
  EXPECT_DOUBLE_EQ(s.fz_n[0], 900.0);
}

TEST(ForceSensorMonitor, LastingOffsetIsAcceptedAfterAFewTicks) {
  ForceSensorMonitor monitor({kMass});
  monitor.screen(standing(214, 215), kDt);
  ForceScreen s;
  for (int k = 0; k < 4; ++k) s = monitor.screen(standing(614, 215), kDt);
  EXPECT_FALSE(s.spike[0]);
  EXPECT_DOUBLE_EQ(s.fz_n[0], 614.0);
}

TEST(ForceSensorMonitor, BiasOfTheUnloadedFootIsReported) {
  ForceSensorMonitor monitor({kMass});
  ForceScreen s;
  for (int k = 0; k < 400; ++k) {
    ForceSensorInput in = standing(429 + 60, 60);  // left in swing, reading 60 N
    in.desired_fz_n = {429, 0};
    s = monitor.screen(in, kDt);
  }
  EXPECT_TRUE(s.biased[1]);
  EXPECT_FALSE(s.biased[0]);
  EXPECT_NEAR(s.bias_n[1], 60.0, 10.0);
  EXPECT_DOUBLE_EQ(s.fz_n[1], 60.0);  // reported, not removed
}

TEST(ForceSensorMonitor, WithoutAMassNoSpikeCheck) {
  ForceSensorMonitor monitor;
  monitor.screen(standing(214, 215), kDt);
  EXPECT_FALSE(monitor.screen(standing(2000, 215), kDt).spike[0]);
}

TEST(ImuDriftMonitor, OrientationTurningAsTheGyroSaysIsNoDrift) {
  ImuDriftMonitor monitor;
  const Eigen::Vector3d gyro(0.1, -0.2, 0.05);
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  for (int k = 0; k < 1000; ++k) {
    monitor.update(q, gyro, kDt);
    q = q * Eigen::Quaterniond(Eigen::AngleAxisd(gyro.norm() * kDt, gyro.normalized()));
  }
  EXPECT_LT(monitor.drift_rad_s().norm(), 1e-6);
  EXPECT_FALSE(monitor.drifting());
}

TEST(ImuDriftMonitor, DriftTheGyroDoesNotSeeIsEstimated) {
  ImuDriftMonitor monitor;
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  for (int k = 0; k < 2000; ++k) {
    monitor.update(q, Eigen::Vector3d::Zero(), kDt);
    q = q * Eigen::Quaterniond(Eigen::AngleAxisd(0.02 * kDt, Eigen::Vector3d::UnitY()));
  }
  EXPECT_TRUE(monitor.drifting());
  EXPECT_NEAR(monitor.drift_rad_s().y(), 0.02, 1e-3);
}

}  // namespace
}  // namespace walk_control
