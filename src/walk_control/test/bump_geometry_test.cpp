#include "walk_control/bump_geometry.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

#include "test_helpers.hpp"

namespace walk_control {
namespace {

using bump_layout::Corner;
constexpr double kTol = 1e-12;
constexpr std::size_t kA = static_cast<std::size_t>(Corner::kA);
constexpr std::size_t kC = static_cast<std::size_t>(Corner::kC);

TEST(BumpGeometry, FlatGroundInsideTravelGivesHeightAndZeroAngles) {
  const BumpEstimate e = test::geometry().estimate(test::flat_reading(0.012));
  EXPECT_EQ(e.corners_in_travel, 4);
  ASSERT_TRUE(e.height_valid);
  EXPECT_NEAR(e.mean_height_m, 0.012, kTol);
  EXPECT_NEAR(e.min_distance_m, 0.012, kTol);
  ASSERT_TRUE(e.plane_valid);
  EXPECT_NEAR(e.pitch_rad, 0.0, kTol);
  EXPECT_NEAR(e.roll_rad, 0.0, kTol);
}

// A swing sole 25 mm above flat ground (at the ankle's sole point) tipped toe-down by 0.1 rad: only
// the toe corners are in travel, 8.5 mm up. Eq. (4) reads the toe; the level height reads the sole.
TEST(BumpGeometry, LevelHeightTakesTheSolesTiltOut) {
  const double height_m = 0.025, pitch_rad = 0.1, roll_rad = -0.03;
  BumpReading reading;
  for (std::size_t i = 0; i < bump_layout::kCornerCount; ++i) {
    const auto& c = test::surena().bump_corner_in_ankle[i];
    const double z = -c.x_m * std::sin(pitch_rad) + c.y_m * std::sin(roll_rad) * std::cos(pitch_rad);
    reading.compression_m[i] = std::max(0.0, bump_layout::kTravel_m - (height_m + z));
  }
  const BumpGeometry geometry = test::geometry();
  const BumpEstimate e = geometry.estimate(reading);
  ASSERT_EQ(e.corners_in_travel, 2);
  EXPECT_LT(e.mean_height_m, 0.010);
  EXPECT_NEAR(geometry.level_height_m(e, {pitch_rad, roll_rad}), height_m, kTol);
  EXPECT_NEAR(geometry.level_height_m(e, {0.0, 0.0}), e.mean_height_m, kTol) << "a level sole: eq. (4) itself";
  const BumpEstimate flat = geometry.estimate(test::flat_reading(0.012));
  EXPECT_NEAR(geometry.level_height_m(flat, {0.0, 0.0}), 0.012, kTol);
}

TEST(BumpGeometry, FreeSensorsGiveNothingValid) {
  const BumpEstimate e = test::geometry().estimate(BumpReading{});  // all compressions 0: >= 2 cm above
  EXPECT_EQ(e.corners_in_travel, 0);
  EXPECT_FALSE(e.height_valid);
  EXPECT_FALSE(e.plane_valid);
  for (double d : e.corner_distance_m) EXPECT_DOUBLE_EQ(d, 0.02);
}

TEST(BumpGeometry, CompressionBeyondTravelMeansZeroDistance) {
  BumpReading r = test::flat_reading(0.0);
  r.compression_m[kA] = 0.021;  // over-travel noise
  const BumpEstimate e = test::geometry().estimate(r);
  EXPECT_DOUBLE_EQ(e.corner_distance_m[kA], 0.0);
  EXPECT_NEAR(e.mean_height_m, 0.0, kTol);
}

TEST(BumpGeometry, GroundRisingTowardToeGivesNegativePitch) {
  const double slope_rad = 0.05;  // ground rises toward +x: corners at the toe are closer
  const BumpEstimate e = test::geometry().estimate(test::reading_for_plane(0.01, -std::tan(slope_rad), 0.0));
  ASSERT_TRUE(e.plane_valid);
  EXPECT_NEAR(e.pitch_rad, -slope_rad, kTol);
  EXPECT_NEAR(e.roll_rad, 0.0, kTol);
}

TEST(BumpGeometry, GroundRisingToTheLeftGivesPositiveRoll) {
  const double slope_rad = 0.08;
  const BumpEstimate e = test::geometry().estimate(test::reading_for_plane(0.01, 0.0, -std::tan(slope_rad)));
  ASSERT_TRUE(e.plane_valid);
  EXPECT_NEAR(e.roll_rad, slope_rad, kTol);
  EXPECT_NEAR(e.pitch_rad, 0.0, kTol);
}

TEST(BumpGeometry, CombinedPitchAndRollRecoveredExactlyInJointOrder) {
  const double pitch = 0.04, roll = -0.04;
  const BumpEstimate e = test::geometry().estimate(test::reading_for_angles(0.008, pitch, roll));
  ASSERT_EQ(e.corners_in_travel, 4);
  EXPECT_NEAR(e.pitch_rad, pitch, kTol);
  EXPECT_NEAR(e.roll_rad, roll, kTol);
}

TEST(BumpGeometry, ThreeCornersStillFitThePlaneExactly) {
  BumpReading r = test::reading_for_angles(0.012, -0.03, 0.05);  // all corners inside travel
  r.valid[kC] = false;                                           // a faulty sensor is excluded, not read as a distance
  r.compression_m[kC] = 0.5;
  const BumpEstimate e = test::geometry().estimate(r);
  EXPECT_EQ(e.corners_in_travel, 3);
  EXPECT_FALSE(e.corner_in_travel[kC]);
  ASSERT_TRUE(e.plane_valid);
  EXPECT_NEAR(e.pitch_rad, -0.03, kTol);
  EXPECT_NEAR(e.roll_rad, 0.05, kTol);
}

TEST(BumpGeometry, TwoCornersGiveHeightButNoPlane) {
  // Obstacle under the toe only: the two front plungers are in, the rear ones free.
  BumpReading r;
  r.compression_m = {0.015, 0.013, 0.0, 0.0};
  const BumpEstimate e = test::geometry().estimate(r);
  EXPECT_EQ(e.corners_in_travel, 2);
  ASSERT_TRUE(e.height_valid);
  EXPECT_NEAR(e.mean_height_m, (0.005 + 0.007) / 2.0, kTol);
  EXPECT_NEAR(e.min_distance_m, 0.005, kTol);
  EXPECT_FALSE(e.plane_valid);
}

TEST(BumpGeometry, NonFiniteReadingIsExcluded) {
  BumpReading r = test::flat_reading(0.01);
  r.compression_m[kA] = std::numeric_limits<double>::quiet_NaN();
  const BumpEstimate e = test::geometry().estimate(r);
  EXPECT_EQ(e.corners_in_travel, 3);
  EXPECT_NEAR(e.mean_height_m, 0.01, kTol);
}

TEST(BumpGeometry, ThresholdAndMinimumCornersAreHonoured) {
  BumpGeometry::Config config = test::geometry_config();
  config.in_travel_threshold_m = 0.001;
  config.min_corners_for_height = 2;
  config.min_corners_for_plane = 4;
  BumpReading r;
  r.compression_m = {0.0005, 0.004, 0.0, 0.0};  // A below the noise threshold
  const BumpEstimate e = BumpGeometry(config).estimate(r);
  EXPECT_EQ(e.corners_in_travel, 1);
  EXPECT_FALSE(e.height_valid);
  const BumpEstimate three = BumpGeometry(config).estimate(test::reading_for_angles(0.01, 0.0, 0.0));
  EXPECT_TRUE(three.plane_valid);
}

// A sole coming down on a board's edge: the left pair is on the board 8 mm down, the right pair free over
// the floor. Without the bound there is no plane; with it, the least roll that explains the reading: the
// ground 12 mm lower on the right across the 0.15 m between the pairs, rising to the left (roll > 0).
TEST(BumpGeometry, AnEdgePairInTravelBoundsTheGroundTilt) {
  BumpReading board;
  for (std::size_t i = 0; i < bump_layout::kCornerCount; ++i)
    board.compression_m[i] = test::surena().bump_corner_in_ankle[i].y_m > 0.0 ? bump_layout::kTravel_m - 0.008 : 0.0;
  BumpGeometry::Config config = test::geometry_config();
  ASSERT_EQ(BumpGeometry(config).estimate(board).corners_in_travel, 2);
  EXPECT_FALSE(BumpGeometry(config).estimate(board).plane_valid);
  config.edge_bound_above_rad = 0.1;  // beyond the 0.08 rad the reading gives: no bound
  EXPECT_FALSE(BumpGeometry(config).estimate(board).plane_valid);
  config.edge_bound_above_rad = 0.05;
  const BumpEstimate e = BumpGeometry(config).estimate(board);
  ASSERT_TRUE(e.plane_valid);
  EXPECT_TRUE(e.plane_is_bound);
  double spacing_m = 0.0;
  for (const auto& c : test::surena().bump_corner_in_ankle) spacing_m = std::max(spacing_m, 2.0 * c.y_m);
  EXPECT_NEAR(std::tan(e.roll_rad), (bump_layout::kTravel_m - 0.008) / spacing_m, 1e-9);
  EXPECT_NEAR(e.pitch_rad, 0.0, 1e-12);
  // Two diagonal corners, the heel or toe pair, or a free corner whose sensor failed, bound nothing.
  BumpReading diagonal;
  diagonal.compression_m = {0.01, 0.0, 0.01, 0.0};
  EXPECT_FALSE(BumpGeometry(config).estimate(diagonal).plane_valid);
  BumpReading toe;
  for (std::size_t i = 0; i < bump_layout::kCornerCount; ++i)
    toe.compression_m[i] = test::surena().bump_corner_in_ankle[i].x_m > 0.0 ? 0.01 : 0.0;
  EXPECT_FALSE(BumpGeometry(config).estimate(toe).plane_valid);
  BumpReading faulty = board;
  for (std::size_t i = 0; i < bump_layout::kCornerCount; ++i)
    if (faulty.compression_m[i] == 0.0) faulty.valid[i] = false;
  EXPECT_FALSE(BumpGeometry(config).estimate(faulty).plane_valid);
}

TEST(BumpGeometry, RejectsBadConfiguration) {
  // Each a change that makes test::geometry_config() invalid.
  using Config = BumpGeometry::Config;
  using Break = void (*)(Config&);
  const std::array<Break, 6> breaks = {
      [](Config& c) { c.min_corners_for_plane = 2; },
      [](Config& c) { c.travel_m = -0.02; },
      [](Config& c) { c.in_travel_threshold_m = 0.03; },
      [](Config& c) { c.edge_bound_above_rad = -0.1; },
      [](Config& c) { c.min_corners_for_height = 0; },
      [](Config& c) { std::swap(c.corner_in_ankle[0], c.corner_in_ankle[1]); },  // A and B exchanged
  };
  for (std::size_t k = 0; k < breaks.size(); ++k) {
    Config c = test::geometry_config();
    breaks[k](c);
    EXPECT_THROW(BumpGeometry{c}, std::invalid_argument) << "change " << k;
  }
  EXPECT_THROW(BumpGeometry{Config{}}, std::invalid_argument);  // no corners: the URDF's are needed
}

}  // namespace
}  // namespace walk_control
