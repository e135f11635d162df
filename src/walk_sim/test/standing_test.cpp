// Standing under position hold on flat ground: the robot stays up, the ankle F/T carries the
// weight, and the finite joint stiffness shows as deflection.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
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
    ASSERT_EQ(sim.step(1), StepStatus::kOk) << "at t = " << sim.time_s();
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
      EXPECT_NEAR(sample.ankle_wrench[f].torque_nm[i], truth.contact_wrench_world[f].torque_nm[i], 0.01);
    }
    for (std::size_t c = 0; c < kCornerCount; ++c) {
      EXPECT_TRUE(sample.bump_valid[f][c]);
      EXPECT_NEAR(sample.bump_compression_m[f][c], 0.02, 1e-9) << "sole on the ground";
    }
    EXPECT_NEAR(truth.sole_height_m[f], 0.0, 0.001);
  }
  EXPECT_NEAR(sample.imu_linear_acceleration_m_s2[2], kGravity, 0.01);
}

// The peak of a tick is the largest vertical contact force over its physics steps: the same simulation
// stepped one step at a time shows which step it was. The reset's drop onto the floor rings for tens of
// milliseconds, so the tick's last step alone misses the peak on some ticks.
TEST(Standing, TheContactPeakIsTheLargestForceOverTheTicksSteps) {
  constexpr int kStepsPerTick = 5;
  SimConfig config;
  Simulation by_tick(test::urdf_path(), config);
  Simulation by_step(test::urdf_path(), config);
  by_tick.reset(test::bent_knee_pose(0.5));
  by_step.reset(test::bent_knee_pose(0.5));
  GroundTruth tick_truth;
  GroundTruth step_truth;
  int ticks_where_the_last_step_misses_the_peak = 0;
  for (int tick = 0; tick < 100; ++tick) {
    ASSERT_EQ(by_tick.step(kStepsPerTick), StepStatus::kOk);
    by_tick.read_ground_truth(tick_truth);
    std::array<double, kFootCount> largest{};
    for (int i = 0; i < kStepsPerTick; ++i) {
      ASSERT_EQ(by_step.step(1), StepStatus::kOk);
      by_step.read_ground_truth(step_truth);
      for (std::size_t f = 0; f < kFootCount; ++f) {
        largest[f] = std::max(largest[f], step_truth.contact_wrench_world[f].force_n[2]);
      }
    }
    for (std::size_t f = 0; f < kFootCount; ++f) {
      ASSERT_DOUBLE_EQ(tick_truth.contact_force_peak_n[f], largest[f]) << "tick " << tick << ", foot " << f;
      const double last = tick_truth.contact_wrench_world[f].force_n[2];
      if (largest[f] > 1.1 * last + 1.0) ++ticks_where_the_last_step_misses_the_peak;
    }
  }
  EXPECT_GT(ticks_where_the_last_step_misses_the_peak, 0);
}

/// Left-knee sag (target - true) after 2 s of standing with the given knee stiffness.
double left_knee_sag(double knee_kp) {
  SimConfig config;
  config.gains.kp_nm_per_rad[3] = config.gains.kp_nm_per_rad[9] = knee_kp;
  Simulation sim(test::urdf_path(), config);
  const auto pose = test::bent_knee_pose(0.8);
  sim.reset(pose);
  EXPECT_EQ(sim.step(2000), StepStatus::kOk);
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
  ASSERT_EQ(sim.step(2000), StepStatus::kOk);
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

/// Ankle heights after standing 0.5 s with the robot placed at world x.
std::array<double, kFootCount> ankle_z_standing_at(double ground_error_m, double x_m) {
  SimConfig config;
  config.terrain.ground_height_error_m = ground_error_m;
  Simulation sim(test::urdf_path(), config);
  sim.reset(test::bent_knee_pose(0.5), x_m);
  EXPECT_EQ(sim.step(500), StepStatus::kOk);
  GroundTruth truth;
  sim.read_ground_truth(truth);
  std::array<double, kFootCount> z{};
  for (std::size_t f = 0; f < kFootCount; ++f) {
    EXPECT_NEAR(truth.sole_height_m[f], 0.0, 0.002) << "standing on the true ground";
    z[f] = truth.foot_in_world[f].position_m[2];
  }
  return z;
}

TEST(Standing, GroundHeightErrorIsUnderTheLaterStepsNotTheStart) {
  for (const double error : {-0.015, 0.01}) {
    const auto at_start = ankle_z_standing_at(error, 0.0);
    const auto beyond = ankle_z_standing_at(error, 1.5);  // past the ramp (0.2 .. 0.7 m)
    for (std::size_t f = 0; f < kFootCount; ++f) {
      EXPECT_NEAR(at_start[f], 0.055, 0.002) << "the robot starts where the plan says (error " << error << ")";
      EXPECT_NEAR(beyond[f], error + 0.055, 0.002) << "the floor ahead is off by the error";
    }
  }
}

TEST(Standing, GroundProfileRampsFromZeroToTheError) {
  Terrain terrain;
  terrain.ground_height_error_m = -0.01;
  EXPECT_DOUBLE_EQ(ground_z_at(terrain, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(ground_z_at(terrain, 0.2), 0.0);
  EXPECT_NEAR(ground_z_at(terrain, 0.45), -0.005, 1e-12);
  EXPECT_DOUBLE_EQ(ground_z_at(terrain, 0.7), -0.01);
  EXPECT_DOUBLE_EQ(ground_z_at(terrain, 3.0), -0.01);
}

TEST(Standing, UnevenFloorStripsAreSeededAndWithinTheirBound) {
  GroundUnevenness u;
  u.max_m = 0.004;
  const auto a = unevenness_heights(u);
  ASSERT_EQ(a.size(), 12u) << "0.2 .. 3.0 m in 0.25 m strips";
  for (double h : a) {
    EXPECT_GE(h, 0.0);
    EXPECT_LE(h, 0.004);
  }
  EXPECT_EQ(unevenness_heights(u), a) << "the same seed, the same floor";
  u.seed = 2;
  EXPECT_NE(unevenness_heights(u), a);
  // The robot placed on a strip stands on it: its ankles are that strip's height above the plan.
  u.strip_m = 0.4;  // strip 2 covers 1.0 .. 1.4 m; placed at 1.15 m the soles span about 1.06 .. 1.31 m
  SimConfig config;
  config.terrain.unevenness = u;
  Simulation sim(test::urdf_path(), config);
  sim.reset(test::bent_knee_pose(0.5), 1.15);
  ASSERT_EQ(sim.step(300), StepStatus::kOk);
  GroundTruth truth;
  sim.read_ground_truth(truth);
  for (std::size_t f = 0; f < kFootCount; ++f) {
    EXPECT_NEAR(truth.foot_in_world[f].position_m[2], 0.055 + unevenness_heights(u)[2], 0.002);
  }
}

/// Knee joint state after 2 s of standing on bent knees: encoder, true motor-side angle, deflection.
struct KneeState {
  double encoder, motor, deflection;
};
KneeState left_knee_standing(double compliance_scale) {
  SimConfig config;
  config.compliance.scale = compliance_scale;
  Simulation sim(test::urdf_path(), config);
  sim.reset(test::bent_knee_pose(0.8));
  EXPECT_EQ(sim.step(2000), StepStatus::kOk);
  GroundTruth truth;
  SensorSample sample;
  sim.read_ground_truth(truth);
  sim.read_sensors(sample);
  return {sample.joint_position_rad[9], truth.joint_position_rad[9], sim.deflection_rad()[9]};
}

TEST(Standing, LinksDeflectUnderLoadWhereTheEncodersDoNotSee) {
  const KneeState rigid = left_knee_standing(0.0);
  const KneeState calibrated = left_knee_standing(1.0);
  const KneeState soft = left_knee_standing(2.0);
  EXPECT_EQ(rigid.deflection, 0.0) << "scale 0 builds no compliance";
  EXPECT_GT(std::abs(calibrated.deflection), 1e-3) << "the loaded knee deflects";
  EXPECT_NEAR(soft.deflection / calibrated.deflection, 2.0, 0.3) << "deflection ~ torque * scale / stiffness";
  EXPECT_EQ(calibrated.encoder, calibrated.motor) << "the encoder reads the motor side (no noise here)";
  EXPECT_LT(std::abs(calibrated.encoder - rigid.encoder), 0.25 * std::abs(calibrated.deflection))
      << "the servo holds the motor side where it is: the deflection is not in the reading";
}

/// Pelvis height and left knee encoder after 2 s of standing on bent knees, with the feet's axial spring.
struct AxialStanding {
  double pelvis_z_m, knee_encoder_rad, left_foot_fz_n;
};
AxialStanding standing_on_axial_springs(double stiffness_n_per_m, double live_scale = 1.0) {
  SimConfig config;
  config.compliance.stiffness_nm_per_rad.fill(0.0);  // the hinges rigid: only the feet's springs
  config.compliance.foot_axial_stiffness_n_per_m = stiffness_n_per_m;
  config.compliance.foot_axial_damping_ns_per_m = 500.0;
  Simulation sim(test::urdf_path(), config);
  sim.reset(test::bent_knee_pose(0.8));
  if (live_scale != 1.0) sim.set_compliance_scale(live_scale);
  EXPECT_EQ(sim.step(2000), StepStatus::kOk);
  GroundTruth truth;
  SensorSample sample;
  sim.read_ground_truth(truth);
  sim.read_sensors(sample);
  for (std::size_t f = 0; f < kFootCount; ++f) {
    EXPECT_NEAR(truth.sole_height_m[f], 0.0, 0.001) << "the sole stays flat on the floor";
    EXPECT_NEAR(sample.bump_compression_m[f][0], 0.02, 1e-6);
  }
  return {truth.base_in_world.position_m[2], sample.joint_position_rad[9], sample.ankle_wrench[1].force_n[2]};
}

TEST(Standing, TheFeetsAxialSpringsLowerThePelvisUnseenByTheEncoders) {
  const AxialStanding rigid = standing_on_axial_springs(0.0);
  const AxialStanding sprung = standing_on_axial_springs(30000.0);
  const AxialStanding softer = standing_on_axial_springs(30000.0, 2.0);  // live: stiffness / 2
  const double expected_m = sprung.left_foot_fz_n / 30000.0;             // each foot carries half the weight
  EXPECT_GT(expected_m, 0.006);
  EXPECT_NEAR(rigid.pelvis_z_m - sprung.pelvis_z_m, expected_m, 0.0015);
  EXPECT_NEAR(rigid.pelvis_z_m - softer.pelvis_z_m, 2.0 * expected_m, 0.003);
  EXPECT_NEAR(sprung.knee_encoder_rad, rigid.knee_encoder_rad, 1e-3) << "the spring is below the last drive";
}

}  // namespace
}  // namespace walk_sim
