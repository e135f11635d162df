#include "walk_commander/safe_stop.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "test_targets.hpp"

using namespace walk_commander;

namespace {

// Mid-swing: the left foot 3 cm up, 0.1 m ahead, toe down 0.2 rad, heading 0.1 rad; the CoM over the
// right (stance) foot.
GaitTarget mid_swing() {
  GaitTarget t = standing_target();
  t.ankle[1].position_in_world = {0.1, 0.0975, 0.085};
  t.ankle[1].rotation_in_world =
      (Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitY()))
          .toRotationMatrix();
  t.com_in_world = {0.0, -0.06, 0.61};
  return t;
}

GaitTarget run(SafeStop& stop, double seconds, double dt_s = 0.005) {
  GaitTarget t;
  for (double s = 0.0; s < seconds - 1e-9; s += dt_s) t = stop.step(dt_s);
  return t;
}

}  // namespace

TEST(SafeStop, StartsExactlyWhereTheLastTargetWas) {
  SafeStop stop;
  stop.begin(mid_swing());
  const GaitTarget first = stop.step(1e-6);
  EXPECT_LT((first.ankle[1].position_in_world - mid_swing().ankle[1].position_in_world).norm(), 1e-9);
  EXPECT_LT((first.com_in_world - mid_swing().com_in_world).norm(), 1e-9);
  EXPECT_EQ(stop.lowered_foot(), 1);
  EXPECT_EQ(stop.phase(), SafeStop::Phase::kLowering);
}

TEST(SafeStop, LowersTheFootInTheAirLevelThenCentresTheComAndHolds) {
  SafeStopConfig config;
  SafeStop stop(config);
  stop.begin(mid_swing());
  const GaitTarget lowered = run(stop, config.lower_time_s);
  EXPECT_NEAR(lowered.ankle[1].position_in_world.z(), 0.055, 1e-9);
  EXPECT_NEAR(lowered.ankle[1].position_in_world.x(), 0.1, 1e-12);  // straight down
  const Eigen::Vector3d sole_normal = lowered.ankle[1].rotation_in_world * Eigen::Vector3d::UnitZ();
  EXPECT_NEAR(sole_normal.z(), 1.0, 1e-9);  // level
  EXPECT_NEAR(lowered.ankle[1].yaw_rad(), 0.1, 1e-9);
  EXPECT_LT((lowered.com_in_world - mid_swing().com_in_world).norm(), 1e-9);  // held while lowering

  const GaitTarget held = run(stop, config.shift_time_s + 0.1);
  EXPECT_EQ(stop.phase(), SafeStop::Phase::kHeld);
  EXPECT_NEAR(held.com_in_world.x(), 0.05, 1e-9);
  EXPECT_NEAR(held.com_in_world.y(), 0.0, 1e-9);
  EXPECT_NEAR(held.com_in_world.z(), 0.61, 1e-12);
  EXPECT_LT((held.ankle[0].position_in_world - mid_swing().ankle[0].position_in_world).norm(), 1e-12);
}

TEST(SafeStop, RampsStartAndEndAtRestWithoutSteps) {
  SafeStop stop;
  stop.begin(mid_swing());
  const double dt = 0.005;
  double previous_z = mid_swing().ankle[1].position_in_world.z();
  double largest_step_m = 0.0;
  double first_step_m = -1.0;
  for (int k = 0; k < 600; ++k) {
    const GaitTarget t = stop.step(dt);
    const double step = std::abs(t.ankle[1].position_in_world.z() - previous_z);
    if (first_step_m < 0.0) first_step_m = step;
    largest_step_m = std::max(largest_step_m, step);
    previous_z = t.ankle[1].position_in_world.z();
  }
  // 3 cm over 0.6 s as a cosine: at most pi/2 * 0.03 / 120 ticks per tick; the first tick almost nothing.
  EXPECT_LT(largest_step_m, M_PI / 2 * 0.03 / 120 + 1e-9);
  EXPECT_LT(first_step_m, 1e-5);
}

TEST(SafeStop, BothFeetDownSkipsTheLoweringAndABadTimeStepHolds) {
  SafeStop stop;
  GaitTarget standing = standing_target();
  standing.com_in_world = {0.02, 0.03, 0.61};
  stop.begin(standing);
  EXPECT_EQ(stop.lowered_foot(), -1);
  EXPECT_EQ(stop.phase(), SafeStop::Phase::kShifting);
  const GaitTarget a = stop.step(0.5);
  const GaitTarget b = stop.step(std::nan(""));
  EXPECT_LT((a.com_in_world - b.com_in_world).norm(), 1e-15);
  EXPECT_GT(a.com_in_world.x(), 0.0);
  EXPECT_LT(a.com_in_world.x(), 0.02);
  stop.reset();
  EXPECT_FALSE(stop.engaged());
}

TEST(SafeStop, TheForceSensorsTellWhichFootIsInTheAir) {
  SafeStop stop;
  // The geometry says both feet are down (the encoders do not see the links bend); the sensors say
  // the left foot carries nothing.
  stop.begin(standing_target(), {425.0, 3.0});
  EXPECT_EQ(stop.lowered_foot(), 1);
  // Both loaded, or unknown: the geometry decides.
  stop.begin(standing_target(), {200.0, 220.0});
  EXPECT_EQ(stop.lowered_foot(), -1);
  stop.begin(mid_swing(), {std::nan(""), 0.0});
  EXPECT_EQ(stop.lowered_foot(), 1);
}

TEST(SafeStop, AFootThatDoesNotCarryItsShareFeelsSlowlyForTheGround) {
  SafeStopConfig config;
  SafeStop stop(config);
  const FootForcesN in_the_air{420.0, 0.0};
  stop.begin(mid_swing(), in_the_air);
  for (int k = 0; k < 120; ++k) stop.step(0.005, in_the_air);  // the lowering
  GaitTarget t = stop.step(0.005, in_the_air);
  EXPECT_EQ(stop.phase(), SafeStop::Phase::kSearching);
  for (int k = 0; k < 100; ++k) t = stop.step(0.005, in_the_air);  // 0.5 s more without contact
  EXPECT_NEAR(t.ankle[1].position_in_world.z(), 0.055 - 0.5 * config.search_speed_m_per_s, 2e-4);  // +-4 ticks
  // The CoM waits in xy and goes down with the searching foot.
  EXPECT_LT((t.com_in_world.head<2>() - mid_swing().com_in_world.head<2>()).norm(), 1e-9);
  EXPECT_NEAR(t.com_in_world.z(), mid_swing().com_in_world.z() - stop.searched_m(), 1e-12);
  const GaitTarget found = stop.step(0.005, {300.0, 120.0});
  EXPECT_EQ(stop.phase(), SafeStop::Phase::kShifting);
  const GaitTarget held = run(stop, config.shift_time_s + 0.1);  // no forces: nothing to share by
  EXPECT_EQ(stop.phase(), SafeStop::Phase::kHeld);
  EXPECT_NEAR(held.ankle[1].position_in_world.z(), found.ankle[1].position_in_world.z(), 1e-12);
}

TEST(SafeStop, OnTheGroundTheLoweredFootTakesAShareOfTheLoad) {
  SafeStopConfig config;
  SafeStop stop(config);
  stop.begin(mid_swing(), {420.0, 0.0});
  for (int k = 0; k < 121; ++k) stop.step(0.005, {420.0, 0.0});
  GaitTarget t = stop.step(0.005, {300.0, 120.0});  // found the ground: the shift begins
  ASSERT_EQ(stop.phase(), SafeStop::Phase::kShifting);
  const double found_z = t.ankle[1].position_in_world.z();
  for (int k = 0; k < 100; ++k) t = stop.step(0.005, {330.0, 90.0});  // 21 %: down
  EXPECT_NEAR(t.ankle[1].position_in_world.z(), found_z - 0.5 * config.search_speed_m_per_s, 1e-9);
  const double shared_z = t.ankle[1].position_in_world.z();
  for (int k = 0; k < 100; ++k) t = stop.step(0.005, {200.0, 220.0});  // within the band: kept
  EXPECT_NEAR(t.ankle[1].position_in_world.z(), shared_z, 1e-12);
  for (int k = 0; k < 100; ++k) t = stop.step(0.005, {100.0, 320.0});  // 76 %: up
  EXPECT_NEAR(t.ankle[1].position_in_world.z(), shared_z + 0.5 * config.search_speed_m_per_s, 1e-9);
  for (int k = 0; k < 2000; ++k) t = stop.step(0.005, {0.0, 430.0});  // never above the depth
  EXPECT_NEAR(t.ankle[1].position_in_world.z(), 0.055 + config.search_depth_m, 1e-9);
}

TEST(SafeStop, NoGroundWithinTheSearchDepthHoldsOnTheStanceFoot) {
  SafeStopConfig config;
  SafeStop stop(config);
  const FootForcesN never{420.0, 0.0};
  stop.begin(mid_swing(), never);
  GaitTarget t;
  for (int k = 0; k < 2000; ++k) t = stop.step(0.005, never);
  EXPECT_EQ(stop.phase(), SafeStop::Phase::kHeldOnOneFoot);
  EXPECT_NEAR(t.ankle[1].position_in_world.z(), 0.055 - config.search_depth_m, 1e-12);
  EXPECT_NEAR(stop.searched_m(), config.search_depth_m, 1e-12);
  EXPECT_LT((t.com_in_world.head<2>() - mid_swing().com_in_world.head<2>()).norm(), 1e-12);  // not over it
  EXPECT_NEAR(t.com_in_world.z(), mid_swing().com_in_world.z() - config.search_depth_m, 1e-12);
}

TEST(SafeStop, TheForceSensorsNeverPickAFootTheGeometrySeesLower) {
  SafeStop stop;
  stop.begin(mid_swing(), {3.0, 425.0});  // a biased or dropped-out right F/T
  EXPECT_EQ(stop.lowered_foot(), 1);
}

TEST(SafeStop, WaitsBeforeItMoves) {
  SafeStop stop;
  stop.begin(mid_swing(), kUnknownForces, 1.0);
  const GaitTarget waiting = run(stop, 0.9);
  EXPECT_EQ(stop.phase(), SafeStop::Phase::kLowering);
  EXPECT_LT((waiting.ankle[1].position_in_world - mid_swing().ankle[1].position_in_world).norm(), 1e-12);
  const GaitTarget lowered = run(stop, 0.8);
  EXPECT_NEAR(lowered.ankle[1].position_in_world.z(), 0.055, 1e-9);
}
