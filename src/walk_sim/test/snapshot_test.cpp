// The offscreen snapshot produces a PNG that shows something (not a blank frame).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <set>
#include <vector>

#include "test_support.hpp"
#include "walk_sim/snapshot.hpp"

namespace walk_sim {
namespace {

TEST(Snapshot, WritesAPngOfTheRobotOnAWedge) {
  SimConfig config;
  config.terrain.wedges.push_back(make_wedge(0.4, -0.1, 0.3, 0.3, 0.025, 10.0 * M_PI / 180, WedgeRise::kAlongX));
  config.terrain.boxes.push_back(BoxObstacle{0.4, 0.25, 0.15, 0.15, 0.02, 0.0, 1.0});
  Simulation sim(test::urdf_path(), config);
  sim.reset(test::bent_knee_pose(0.5));
  ASSERT_EQ(sim.step(100), StepStatus::kOk);
  const std::string path = ::testing::TempDir() + "walk_sim_snapshot.png";
  save_png(sim, path, 320, 240);
  std::ifstream file(path, std::ios::binary);
  const std::vector<unsigned char> bytes{std::istreambuf_iterator<char>(file), {}};
  ASSERT_GT(bytes.size(), 320u * 240u * 3u);  // stored deflate: at least the raw pixels
  EXPECT_EQ(bytes[1], 'P');
  EXPECT_EQ(bytes[2], 'N');
  EXPECT_EQ(bytes[3], 'G');
  // The image has structure: many distinct grey/colour levels, not one cleared colour.
  std::set<unsigned char> levels(bytes.begin() + 100, bytes.end() - 20);
  EXPECT_GT(levels.size(), 50u);
  std::remove(path.c_str());
}

TEST(Snapshot, RejectsASizeBeyondTheOffscreenBuffer) {
  Simulation sim(test::urdf_path(), SimConfig{});
  EXPECT_THROW(save_png(sim, ::testing::TempDir() + "too_big.png", 4000, 3000), std::runtime_error);
}

}  // namespace
}  // namespace walk_sim
