#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "walk_runtime/input_checks.hpp"

using namespace walk;

namespace {
msg::SensorState valid_sensor() {
  msg::SensorState s;
  s.imu().orientation().w(1.0);
  for (auto& foot : s.feet()) foot.bump_valid().fill(true);
  return s;
}
}  // namespace

TEST(InputChecks, AcceptsAValidSensorState) { EXPECT_EQ(runtime::check_sensor_state(valid_sensor()), ""); }

TEST(InputChecks, RejectsNanOutOfRangeAndBadQuaternion) {
  auto s = valid_sensor();
  s.joint_position()[4] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(runtime::check_sensor_state(s), "joint_position[4]");
  s = valid_sensor();
  s.feet()[1].bump_compression_m()[2] = 0.03;  // beyond the 2 cm travel
  EXPECT_EQ(runtime::check_sensor_state(s), "feet[1].bump_compression_m[2]");
  s.feet()[1].bump_valid()[2] = false;  // a dropped reading is not judged
  EXPECT_EQ(runtime::check_sensor_state(s), "");
  s = valid_sensor();
  s.feet()[0].ankle_wrench().force().z(std::numeric_limits<double>::infinity());
  EXPECT_EQ(runtime::check_sensor_state(s), "feet[0].ankle_wrench");
  s = valid_sensor();
  s.imu().orientation().w(0.5);
  EXPECT_EQ(runtime::check_sensor_state(s), "imu.orientation");
}

TEST(InputChecks, RejectsBadReferenceAndCorrection) {
  msg::GaitReference r;
  r.ankle_pose()[0].orientation().w(1);
  r.ankle_pose()[1].orientation().w(1);
  EXPECT_EQ(runtime::check_gait_reference(r), "");
  r.desired_force_z()[1] = -1.0;
  EXPECT_EQ(runtime::check_gait_reference(r), "desired_force_z[1]");
  msg::Correction c;
  EXPECT_EQ(runtime::check_correction(c), "");
  c.com_offset().y(std::nan(""));
  EXPECT_EQ(runtime::check_correction(c), "com_offset");
}

TEST(InputChecks, RejectsACorrectionBeyondAnyPlausibleSize) {
  msg::Correction c;
  c.feet()[1].ankle_dz(0.19);
  c.feet()[0].ankle_dpitch(-0.59);
  c.com_offset().x(0.29);
  EXPECT_EQ(runtime::check_correction(c), "") << "large but possible";
  c.feet()[1].ankle_dz(0.5);
  EXPECT_EQ(runtime::check_correction(c), "feet[1]");
  c.feet()[1].ankle_dz(0.0);
  c.feet()[0].ankle_droll(2.0);
  EXPECT_EQ(runtime::check_correction(c), "feet[0]");
  c.feet()[0].ankle_droll(0.0);
  c.com_offset().z(-1.0);
  EXPECT_EQ(runtime::check_correction(c), "com_offset");
}
