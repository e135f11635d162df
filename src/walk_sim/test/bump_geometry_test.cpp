// The probe's independent bump geometry against hand numbers and against the simulator's own
// ray casts (GroundTruth::corner_distance_m) over the test wedge.
#include <gtest/gtest.h>

#include <cmath>

#include "bump_geometry.hpp"
#include "initial_pose.hpp"
#include "node_test_support.hpp"
#include "walk_sim/simulation.hpp"

namespace walk_sim::test {
namespace {

TEST(BumpGeometry, FlatGroundAndAWedgeByHand) {
  Terrain flat;
  Pose level;
  level.position_m = {0, 0, 0.055 + 0.012};  // soles 12 mm up
  for (double c : expected_compressions(flat, level)) EXPECT_NEAR(c, 0.008, 1e-12);

  Terrain wedge;
  wedge.wedges.push_back(make_wedge(0.2, 0.0, 0.0, 0.5, 0.025, 10.0 * M_PI / 180.0, WedgeRise::kAlongX));
  const double run = 0.025 / std::tan(10.0 * M_PI / 180.0);
  // A corner straight above the wedge at local u: top z = 0.025 (u + run/2) / run.
  const Vec3 corner{0.2 + 0.03, 0.0, 0.05};
  const double top_z = 0.025 * (0.03 + run / 2) / run;
  EXPECT_NEAR(distance_to_terrain(wedge, corner, {0, 0, -1}), 0.05 - top_z, 1e-12);
  EXPECT_NEAR(distance_to_terrain(wedge, {0.0, 0.0, 0.05}, {0, 0, -1}), 0.05, 1e-12) << "beside it: ground";
}

TEST(BumpGeometry, AgreesWithTheSimulatorsRayCasts) {
  node::SimNodeConfig config = node::test::repo_sim_config("config/scenarios/wedge_drop.yaml");
  Simulation sim(config.urdf_path, config.sim);
  const auto model = walk_kinematics::RobotModel::load_urdf_file(config.urdf_path);
  sim.reset(node::standing_pose(config.stance, model));
  GroundTruth truth;
  sim.read_ground_truth(truth);
  int compared = 0, skipped = 0;
  for (int i = 0; i < 40; ++i) {
    Pose base = truth.base_in_world;
    base.position_m[0] = -0.1 + 0.005 * i;
    base.position_m[2] += 0.03 + 0.0005 * i;
    const double pitch = 0.004 * (i - 20);
    base.orientation_wxyz = {std::cos(pitch / 2), 0, std::sin(pitch / 2), 0};
    sim.place(base, truth.joint_position_rad);
    GroundTruth placed;
    sim.read_ground_truth(placed);
    for (std::size_t f = 0; f < kFootCount; ++f) {
      const Vec3 down = sole_down(placed.foot_in_world[f]);
      const auto corners = corners_in_world(placed.foot_in_world[f]);
      for (std::size_t c = 0; c < kCornerCount; ++c) {
        const Vec3& corner = corners[c];
        if (ray_near_wedge_edge(config.sim.terrain, corner, down, 0.006)) {
          ++skipped;
          continue;
        }
        const double mine = distance_to_terrain(config.sim.terrain, corner, down);
        ASSERT_NEAR(mine, placed.corner_distance_m[f][c], 1e-6) << "pose " << i << " foot " << f << " corner " << c;
        ++compared;
      }
    }
  }
  EXPECT_EQ(compared + skipped, 40 * 8);
  EXPECT_LT(skipped, 40) << "most corners are compared";
}

}  // namespace
}  // namespace walk_sim::test
