#include "walk_planner/heel_strike.hpp"
#include "surena_gait.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace walk_planner {
namespace {

TEST(HeelStrike, OffByDefault) {
  const HeelStrike h;
  EXPECT_EQ(h.swing_pitch_rad(1.0), 0.0);
  EXPECT_EQ(h.landing_pitch_rad(0.0), 0.0);
  EXPECT_NEAR(h.ankle_offset_m(0.0, 0.3).norm(), 0.0, 1e-15);
}

TEST(HeelStrike, TheToeRisesLateInTheSwingAndTheFootRollsFlatInDoubleSupport) {
  HeelStrike h;
  h.toe_up_rad = 0.087;
  EXPECT_EQ(h.swing_pitch_rad(0.3), 0.0);                // flat through the first half
  EXPECT_NEAR(h.swing_pitch_rad(1.0), -0.087, 1e-12);    // toe up at touchdown
  EXPECT_NEAR(h.landing_pitch_rad(0.0), -0.087, 1e-12);  // continuous at touchdown
  EXPECT_NEAR(h.landing_pitch_rad(1.0), 0.0, 1e-12);     // flat at the end of double support
}

TEST(HeelStrike, TheAnkleRisesSoThatTheHeelStaysWhereAFlatFootsHeelIs) {
  const double b = test::surena().heel_back_m, a = test::surena().sole_depth_m;
  HeelStrike h{0.087, b, a};
  const double p = -0.087;
  const Eigen::Vector3d offset = h.ankle_offset_m(p, 0.0);
  // About heel_back * sin(5 deg) = 7.4 mm up, and the ankle a few mm forward.
  EXPECT_NEAR(offset.z(), b * std::sin(0.087) - a * (1.0 - std::cos(0.087)), 1e-12);
  EXPECT_GT(offset.z(), 0.007);
  // The heel point, from the moved and pitched ankle, is where the flat foot's heel was.
  const Eigen::Vector3d heel_flat(-b, 0.0, -a);
  const Eigen::Vector3d heel_pitched(-b * std::cos(p) - a * std::sin(p), 0.0, b * std::sin(p) - a * std::cos(p));
  EXPECT_NEAR((offset + heel_pitched - heel_flat).norm(), 0.0, 1e-12);
  // Yawed, the forward part turns with the foot.
  const Eigen::Vector3d yawed = h.ankle_offset_m(p, M_PI / 2.0);
  EXPECT_NEAR(yawed.x(), 0.0, 1e-12);
  EXPECT_NEAR(yawed.y(), offset.x(), 1e-12);
}

}  // namespace
}  // namespace walk_planner
