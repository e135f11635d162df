#include "walk_control/sole_tilt.hpp"

#include <gtest/gtest.h>

namespace walk_control {
namespace {

Eigen::Matrix3d zyx(double yaw, double pitch, double roll) {
  return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

TEST(SoleTilt, RecoversPitchAndRollWhateverTheHeading) {
  for (const double yaw : {0.0, 0.7, -2.5}) {
    const SoleTilt t = tilt_of(zyx(yaw, 0.12, -0.2));
    EXPECT_NEAR(t.pitch_rad, 0.12, 1e-12);
    EXPECT_NEAR(t.roll_rad, -0.2, 1e-12);
  }
}

TEST(SoleTilt, TheGroundUnderASoleIsTheSoleTurnedByItsAlignment) {
  // A sole tilted 0.05 rad in roll, 0.09 rad away from lying on its ground: the ground is at 0.14.
  const SoleTilt g = ground_under({0.0, 0.05}, {0.0, 0.09});
  EXPECT_NEAR(g.roll_rad, 0.14, 1e-12);
  EXPECT_NEAR(g.pitch_rad, 0.0, 1e-12);
  // A level sole flat on its ground: the ground is level.
  const SoleTilt flat = ground_under({0.1, -0.03}, {-0.1, 0.03});
  EXPECT_NEAR(flat.pitch_rad, 0.0, 5e-3);
  EXPECT_NEAR(flat.roll_rad, 0.0, 5e-3);
}

}  // namespace
}  // namespace walk_control
