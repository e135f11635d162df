// Standing under position hold on flat ground: the robot stays up, the ankle F/T carries the
// weight, and the finite joint stiffness shows as deflection.
#include <gtest/gtest.h>

#include <cmath>

#include "test_support.hpp"
#include "walk_sim/simulation.hpp"

namespace walk_sim {
namespace {

constexpr double kGravity = 9.81;

TEST(Standing, StaysUpTenSecondsAndFeetCarryTheWeight) {
  SimConfig config;
  Simulation sim(test::urdf_path(), config);
  sim.reset(test::bent_knee_pose(0.5));
  GroundTruth truth;
  SensorSample sample;
  sim.read_ground_truth(truth);
  const double start_z = truth.base_in_world.position_m[2];
  const double weight = sim.total_mass_kg() * kGravity;
  ASSERT_NEAR(sim.total_mass_kg(), 43.75, 1e-9);  // the URDF's masses, all of them

  double worst_force_error = 0.0;
  for (int ms = 0; ms < 10000; ++ms) {
    ASSERT_EQ(sim.step(1), StepStatus::Ok) << "at t = " << sim.time_s();
    if (ms < 1000) continue;  // settling after the drop of the reset
    sim.read_sensors(sample);
    const double total = sample.ankle_wrench[0].force_n[2] + sample.ankle_wrench[1].force_n[2];
    worst_force_error = std::max(worst_force_error, std::abs(total - weight) / weight);
  }
  sim.read_ground_truth(truth);
  EXPECT_NEAR(truth.base_in_world.position_m[2], start_z, 0.02);
  EXPECT_LT(worst_force_error, 0.02) << "sum of the two F/T Fz vs " << weight << " N";
  for (std::size_t f = 0; f < kFootCount; ++f) {
    EXPECT_TRUE(truth.in_contact[f]);
    // Standing still, the compensated F/T equals the contact wrench (feet flat: same axes).
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(sample.ankle_wrench[f].force_n[i], truth.contact_wrench_world[f].force_n[i], 0.05);
      EXPECT_NEAR(sample.ankle_wrench[f].torque_nm[i], truth.contact_wrench_world[f].torque_nm[i],
                  0.01);
    }
    for (std::size_t c = 0; c < kCornerCount; ++c) {
      EXPECT_TRUE(sample.bump_valid[f][c]);
      EXPECT_NEAR(sample.bump_compression_m[f][c], 0.02, 1e-9) << "sole on the ground";
    }
    EXPECT_NEAR(truth.sole_height_m[f], 0.0, 0.001);
  }
  EXPECT_NEAR(sample.imu_linear_acceleration_m_s2[2], kGravity, 0.01);
}

/// Left-knee sag (target - true) after 2 s of standing with the given knee stiffness.
double left_knee_sag(double knee_kp) {
  SimConfig config;
  config.gains.kp_nm_per_rad[3] = config.gains.kp_nm_per_rad[9] = knee_kp;
  Simulation sim(test::urdf_path(), config);
  const auto pose = test::bent_knee_pose(0.8);
  sim.reset(pose);
  EXPECT_EQ(sim.step(2000), StepStatus::Ok);
  GroundTruth truth;
  sim.read_ground_truth(truth);
  return pose[9] - truth.joint_position_rad[9];
}

TEST(Standing, JointsDeflectInProportionToCompliance) {
  const double soft = left_knee_sag(5000.0);
  const double stiff = left_knee_sag(50000.0);
  EXPECT_GT(std::abs(soft), 5e-4) << "the legs must deflect under load";
  EXPECT_LT(std::abs(soft), 0.05);
  EXPECT_NEAR(soft / stiff, 10.0, 3.0) << "sag ~ torque / kp";
}

TEST(Standing, EncoderOffsetIsInvisibleInTheReading) {
  SimConfig config;
  config.encoder_offset_rad[3] = 0.01;  // right knee encoder reads 10 mrad more than the truth
  Simulation sim(test::urdf_path(), config);
  const auto pose = test::bent_knee_pose(0.5);
  sim.reset(pose);
  ASSERT_EQ(sim.step(2000), StepStatus::Ok);
  GroundTruth truth;
  SensorSample sample;
  sim.read_ground_truth(truth);
  sim.read_sensors(sample);
  EXPECT_NEAR(sample.joint_position_rad[3] - truth.joint_position_rad[3], 0.01, 1e-12);
  // The driver servos the encoder: the reading sits near the target (double support strains the
  // closed chain, hence a few mrad), while the true knee is about 10 mrad straighter.
  EXPECT_NEAR(sample.joint_position_rad[3], pose[3], 0.006);
  EXPECT_LT(truth.joint_position_rad[3], pose[3] - 0.004);
}

TEST(Standing, GroundHeightErrorMovesTheTrueGround) {
  SimConfig config;
  config.terrain.ground_height_error_m = -0.015;
  Simulation sim(test::urdf_path(), config);
  sim.reset(test::bent_knee_pose(0.5));
  ASSERT_EQ(sim.step(500), StepStatus::Ok);
  GroundTruth truth;
  sim.read_ground_truth(truth);
  for (std::size_t f = 0; f < kFootCount; ++f) {
    EXPECT_NEAR(truth.foot_in_world[f].position_m[2], -0.015 + 0.055, 0.001);
    EXPECT_NEAR(truth.sole_height_m[f], 0.0, 0.001);
  }
}

}  // namespace
}  // namespace walk_sim
