#include <gtest/gtest.h>

#include "test_targets.hpp"

using namespace walk_commander;

TEST(GaitTarget, CorrectionsAddToHeightAnglesAndCom) {
  walk_control::Correction c;
  c.foot[0].ankle_dz_m = 0.01;
  c.foot[1].d_pitch_rad = 0.1;
  c.foot[1].d_roll_rad = -0.05;
  c.com_offset_m = {0.02, -0.01, 0.0};
  const auto out = apply_correction(standing_target(), c);
  EXPECT_NEAR(out.ankle[0].position_in_world.z(), 0.065, 1e-15);
  EXPECT_NEAR(out.ankle[1].position_in_world.z(), 0.055, 1e-15);
  EXPECT_EQ(out.ankle[0].correction_dz_m, 0.01);  // the layers' part, which the commander may give up
  EXPECT_EQ(out.ankle[1].correction_dz_m, 0.0);
  EXPECT_NEAR(out.com_in_world.x(), 0.02, 1e-15);
  // Pitch about the ankle's y, then roll about its x: the sole normal tilts accordingly.
  const Eigen::Vector3d normal = out.ankle[1].rotation_in_world * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d expected =
      (Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitY()) * Eigen::AngleAxisd(-0.05, Eigen::Vector3d::UnitX())) *
      Eigen::Vector3d::UnitZ();
  EXPECT_LT((normal - expected).norm(), 1e-12);
  EXPECT_GT(normal.x(), 0.0);  // positive pitch: toe down, the normal leans forward
  EXPECT_NEAR(out.ankle[1].yaw_rad(), 0.0, 1e-12);
}
