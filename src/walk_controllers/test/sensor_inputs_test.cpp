#include <gtest/gtest.h>

#include "walk_controllers/sensor_inputs.hpp"

using namespace walk_controllers;

TEST(SensorInputs, WireOrderIsKept) {
  walk::msg::SensorState s;
  s.feet()[1].bump_compression_m()[2] = 0.012;
  s.feet()[1].bump_valid()[2] = true;
  s.feet()[0].ankle_wrench().force().z(300.0);
  const auto bumps = bump_readings(s);
  EXPECT_DOUBLE_EQ(bumps[1].compression_m[2], 0.012);
  EXPECT_TRUE(bumps[1].valid[2]);
  EXPECT_FALSE(bumps[0].valid[0]);
  EXPECT_DOUBLE_EQ(measured_fz(s)[0], 300.0);
}

TEST(SensorInputs, SupportStateMapping) {
  walk::msg::GaitReference r;
  r.support(walk::msg::SUPPORT_LEFT);
  r.swing_descending(1);
  const auto state = support_state(r);
  EXPECT_EQ(state.support, walk_control::Support::kLeftFoot);
  EXPECT_TRUE(state.swing_descending);
  EXPECT_EQ(refusal(walk_control::UpdateStatus::kDisabled, "x"), "");
  EXPECT_EQ(refusal(walk_control::UpdateStatus::kRejectedInput, "x"), "x: bad input");
}
