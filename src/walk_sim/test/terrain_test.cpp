#include <gtest/gtest.h>

#include <cmath>

#include "walk_sim/terrain.hpp"

namespace walk_sim {
namespace {

Terrain two_obstacles() {
  Terrain terrain;
  terrain.boxes.push_back(BoxObstacle{0.5, 0.1, 0.2, 0.3, 0.02, 0.1, 0.8});
  terrain.wedges.push_back(make_wedge(1.0, -0.1, 0.0, 0.3, 0.025, 10.0 * M_PI / 180, WedgeRise::kAlongY));
  return terrain;
}

TEST(Terrain, WedgeRunFollowsHeightAndSlope) {
  const WedgeObstacle wedge = make_wedge(0, 0, 0, 0.3, 0.025, 10.0 * M_PI / 180, WedgeRise::kAlongX);
  EXPECT_NEAR(wedge.length_m, 0.025 / std::tan(10.0 * M_PI / 180), 1e-12);
  EXPECT_NEAR(wedge.slope_rad(), 10.0 * M_PI / 180, 1e-12);
}

TEST(Terrain, RandomisationIsSeededBoundedAndOffByDefault) {
  Terrain terrain = two_obstacles();
  const Terrain untouched = randomised(terrain);
  EXPECT_EQ(untouched.boxes[0].centre_x_m, terrain.boxes[0].centre_x_m);

  terrain.randomisation = TerrainRandomisation{true, 7, 0.03, 0.005, 2.0 * M_PI / 180};
  const Terrain a = randomised(terrain);
  const Terrain b = randomised(terrain);
  EXPECT_EQ(a.wedges[0].length_m, b.wedges[0].length_m);  // same seed, same terrain
  EXPECT_EQ(a.boxes[0].centre_y_m, b.boxes[0].centre_y_m);
  EXPECT_LE(std::abs(a.boxes[0].centre_x_m - 0.5), 0.03);
  EXPECT_LE(std::abs(a.boxes[0].height_m - 0.02), 0.005);
  EXPECT_LE(std::abs(a.wedges[0].slope_rad() - 10.0 * M_PI / 180), 2.0 * M_PI / 180 + 1e-12);
  EXPECT_NE(a.boxes[0].centre_x_m, 0.5);

  terrain.randomisation.seed = 8;
  const Terrain c = randomised(terrain);
  EXPECT_NE(a.boxes[0].centre_x_m, c.boxes[0].centre_x_m);
}

}  // namespace
}  // namespace walk_sim
