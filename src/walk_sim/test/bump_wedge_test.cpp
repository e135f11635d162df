// A foot lowered onto a 2.5 cm, 10 degree wedge: the bump compressions equal the ones expected
// from the wedge geometry and the corner positions, computed here independently of MuJoCo
// (ray-plane intersections against the incline and the ground).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

#include "test_support.hpp"
#include "walk_sim/simulation.hpp"

namespace walk_sim {
namespace {

constexpr double kSlopeRad = 10.0 * M_PI / 180.0;
constexpr double kWedgeHeightM = 0.025;
constexpr double kTravelM = 0.02;
// Corner offsets in the ankle frame (docs/conventions.md), order A, B, C, D.
const Eigen::Vector3d kCorners[4] = {
    {0.165, 0.075, -0.055}, {0.165, -0.075, -0.055}, {-0.085, -0.075, -0.055}, {-0.085, 0.075, -0.055}};

/// Distance along direction u from p to the wedge's incline or the ground (z = 0), whichever the
/// ray meets first where that surface exists. Wedge with yaw 0; `along_x` selects the rise axis.
double expected_distance(const Eigen::Vector3d& p, const Eigen::Vector3d& u, const WedgeObstacle& w) {
  const bool along_x = w.rise == WedgeRise::kAlongX;
  const auto run_of = [&](const Eigen::Vector3d& v) { return along_x ? v.x() : v.y(); };
  const auto across_of = [&](const Eigen::Vector3d& v) { return along_x ? v.y() : v.x(); };
  const double centre_run = along_x ? w.centre_x_m : w.centre_y_m;
  const double centre_across = along_x ? w.centre_y_m : w.centre_x_m;
  const double low = centre_run - w.length_m / 2;
  const double high = centre_run + w.length_m / 2;
  const double k = std::tan(kSlopeRad);
  const auto across_ok = [&](const Eigen::Vector3d& q) {
    return std::abs(across_of(q) - centre_across) <= w.width_m / 2;
  };
  double best = std::numeric_limits<double>::infinity();
  // Incline: z = k * (run - low) over [low, high].
  const double t_incline = (k * (run_of(p) - low) - p.z()) / (u.z() - k * run_of(u));
  const Eigen::Vector3d q_incline = p + t_incline * u;
  if (t_incline >= 0 && run_of(q_incline) >= low && run_of(q_incline) <= high && across_ok(q_incline))
    best = std::min(best, t_incline);
  // Ground, outside the wedge's footprint (its box's end face leans out by height * tan(slope)).
  const double t_ground = -p.z() / u.z();
  const Eigen::Vector3d q_ground = p + t_ground * u;
  const bool under_wedge =
      across_ok(q_ground) && run_of(q_ground) >= low - 1e-9 && run_of(q_ground) <= high + kWedgeHeightM * k;
  // The ground is a half-space: a corner below it reads a negative distance (fully compressed).
  if (!under_wedge) best = std::min(best, t_ground);
  return best;
}

double compression(double distance) { return std::clamp(kTravelM - distance, 0.0, kTravelM); }

struct Case {
  WedgeRise rise;
  double ankle_pitch_rad;
  double quantisation_m;
  double tolerance_m;
};

class BumpOnWedge : public ::testing::TestWithParam<Case> {};

TEST_P(BumpOnWedge, CompressionsMatchTheGeometry) {
  const Case c = GetParam();
  // The right ankle of the straight-legged robot is at (0, -0.0975) under a pelvis at (0, 0).
  const double ankle_y = -0.0975;
  WedgeObstacle wedge = make_wedge(0, 0, 0, 0.22, kWedgeHeightM, kSlopeRad, c.rise);
  if (c.rise == WedgeRise::kAlongX) {  // rear corners 4.5 cm up the ramp, front ones past its top
    wedge.centre_x_m = -0.13 + wedge.length_m / 2;
    wedge.centre_y_m = ankle_y;
  } else {  // right-side corners (B, C) 5 cm up the ramp, left-side ones past its top
    wedge.width_m = 0.4;
    wedge.centre_x_m = 0.04;
    wedge.centre_y_m = ankle_y - 0.125 + wedge.length_m / 2;
  }
  SimConfig config;
  config.noise.bump_quantisation_m = c.quantisation_m;
  config.terrain.wedges.push_back(wedge);
  Simulation sim(test::urdf_path(), config);

  std::array<double, kJointCount> q{};
  q[4] = c.ankle_pitch_rad;
  SensorSample sample;
  GroundTruth truth;
  int partial_readings = 0;
  for (double sole_height = 0.040; sole_height > 0.0085; sole_height -= 0.001) {
    Pose base;
    base.position_m = {0.0, 0.0, sole_height + 0.765};  // straight leg: sole 0.765 m below pelvis
    sim.place(base, q);
    sim.read_sensors(sample);
    sim.read_ground_truth(truth);
    const Pose& foot = truth.foot_in_world[0];
    const Eigen::Quaterniond r(foot.orientation_wxyz[0], foot.orientation_wxyz[1], foot.orientation_wxyz[2],
                               foot.orientation_wxyz[3]);
    const Eigen::Vector3d ankle(foot.position_m[0], foot.position_m[1], foot.position_m[2]);
    const Eigen::Vector3d down = r * Eigen::Vector3d(0, 0, -1);
    for (std::size_t k = 0; k < kCornerCount; ++k) {
      const double distance = expected_distance(ankle + r * kCorners[k], down, wedge);
      const double expected = compression(distance);
      EXPECT_NEAR(truth.corner_distance_m[0][k], distance, 1e-9) << "ground-truth corner distance";
      ASSERT_TRUE(sample.bump_valid[0][k]);
      EXPECT_NEAR(sample.bump_compression_m[0][k], expected, c.tolerance_m)
          << "corner "
          << "ABCD"[k] << " at sole height " << sole_height;
      if (expected > 0.001 && expected < 0.019) ++partial_readings;
    }
  }
  EXPECT_GT(partial_readings, 20) << "the sweep must cover the sensors' working range";
}

INSTANTIATE_TEST_SUITE_P(Wedges, BumpOnWedge,
                         ::testing::Values(Case{WedgeRise::kAlongX, 0.0, 1.0 / 2800, 1e-3},  // the required 1 mm
                                           Case{WedgeRise::kAlongY, 0.0, 1.0 / 2800, 1e-3},
                                           Case{WedgeRise::kAlongX, 0.08, 1.0 / 2800, 1e-3},  // foot tilted toe-down
                                           Case{WedgeRise::kAlongX, 0.0, 0.0, 1e-9},          // unquantised: exact
                                           Case{WedgeRise::kAlongY, 0.0, 0.0, 1e-9}));

}  // namespace
}  // namespace walk_sim
