// SensorSample / GroundTruth -> wire messages.
#include <gtest/gtest.h>

#include <cmath>

#include "sim_messages.hpp"
#include "walk_runtime/tick_driver.hpp"

namespace walk_sim::node {
namespace {

using walk::runtime::tick_stamp;

TEST(SimMessages, SensorFieldsCopiedInWireOrder) {
  SensorSample s;
  for (std::size_t j = 0; j < kJointCount; ++j) {
    s.joint_position_rad[j] = 0.1 * j;
    s.joint_velocity_rad_s[j] = -0.2 * j;
  }
  s.ankle_wrench[1].force_n = {1, 2, 300};
  s.ankle_wrench[1].torque_nm = {4, 5, 6};
  s.bump_compression_m[0] = {0.001, 0.002, 0.003, std::nan("")};
  s.bump_valid[0] = {true, true, true, false};
  s.imu_orientation_wxyz = {0.5, 0.5, 0.5, 0.5};
  s.imu_linear_acceleration_m_s2 = {0, 0, 9.81};
  walk::msg::SensorState m;
  to_message(s, tick_stamp(3, 200), m);
  EXPECT_EQ(m.stamp().tick(), 3u);
  EXPECT_EQ(m.joint_position()[11], 1.1);
  EXPECT_EQ(m.joint_velocity()[5], -1.0);
  EXPECT_EQ(m.feet()[1].ankle_wrench().force().z(), 300.0);
  EXPECT_EQ(m.feet()[1].ankle_wrench().torque().y(), 5.0);
  EXPECT_EQ(m.feet()[0].bump_compression_m()[2], 0.003);
  EXPECT_FALSE(m.feet()[0].bump_valid()[3]);
  EXPECT_TRUE(std::isnan(m.feet()[0].bump_compression_m()[3]));
  EXPECT_EQ(m.imu().orientation().w(), 0.5);
  EXPECT_EQ(m.imu().linear_acceleration().z(), 9.81);
}

TEST(SimMessages, ContactTorqueIsMovedFromTheAnkleToTheSoleCentre) {
  GroundTruth t;
  t.contact_wrench_world[0].force_n = {10, 0, 100};
  t.contact_wrench_world[0].torque_nm = {0, 1, 0};
  t.foot_in_world[0].position_m = {0.2, -0.1, 0.055};
  walk::msg::GroundTruth m;
  to_message(t, tick_stamp(0, 200), {0, 0, -0.055}, m);
  // tau_sole = tau_ankle + (p_ankle - p_sole) x F = (0,1,0) + (0,0,0.055) x (10,0,100) = (0, 1.55, 0)
  EXPECT_NEAR(m.contact_wrench()[0].torque().x(), 0.0, 1e-12);
  EXPECT_NEAR(m.contact_wrench()[0].torque().y(), 1.55, 1e-12);
  EXPECT_NEAR(m.contact_wrench()[0].torque().z(), 0.0, 1e-12);
  EXPECT_EQ(m.contact_wrench()[0].force().z(), 100.0);
  EXPECT_EQ(m.foot_pose()[0].position().x(), 0.2);

  // Foot rolled 90 deg about x: the sole offset (0, 0, -0.055) points along world +y.
  t.foot_in_world[0].orientation_wxyz = {std::sqrt(0.5), std::sqrt(0.5), 0, 0};
  t.contact_wrench_world[0].torque_nm = {0, 0, 0};
  to_message(t, tick_stamp(0, 200), {0, 0, -0.055}, m);
  // p_ankle - p_sole = (0, -0.055, 0); x (10, 0, 100) = (-5.5, 0, 0.55)
  EXPECT_NEAR(m.contact_wrench()[0].torque().x(), -5.5, 1e-12);
  EXPECT_NEAR(m.contact_wrench()[0].torque().z(), 0.55, 1e-12);
}

}  // namespace
}  // namespace walk_sim::node
