// Selecting flattened fields by path (walkctl echo --field).
#include <gtest/gtest.h>

#include "walk_fields/field_selection.hpp"

using namespace walk::fields;

namespace {

walk::msg::SensorState sensor_state() {
  walk::msg::SensorState m;
  m.stamp().tick(42);
  m.joint_position()[3] = 0.5;
  m.imu().orientation().w(1.0);
  m.feet()[1].ankle_wrench().force().z(300.0);
  return m;
}

std::vector<std::string> paths_of(const FlatRow& row) {
  std::vector<std::string> paths;
  for (const auto& cell : row.cells) paths.push_back(cell.first);
  return paths;
}

}  // namespace

TEST(CanonicalPath, DottedIndexesBecomeItems) {
  EXPECT_EQ(canonical_path("joint_position.3"), "joint_position[3]");
  EXPECT_EQ(canonical_path("feet.1.ankle_wrench.force.z"), "feet[1].ankle_wrench.force.z");
  EXPECT_EQ(canonical_path("feet[1].ankle_wrench"), "feet[1].ankle_wrench");
  EXPECT_EQ(canonical_path("/stamp.tick"), "stamp.tick");
  EXPECT_EQ(canonical_path("x2.y"), "x2.y") << "only a whole part of digits is an index";
}

TEST(Selects, TheFieldAndEverythingBelowIt) {
  EXPECT_TRUE(selects("imu.orientation", "imu.orientation"));
  EXPECT_TRUE(selects("imu.orientation", "imu.orientation.w"));
  EXPECT_TRUE(selects("joint_position", "joint_position[3]"));
  EXPECT_FALSE(selects("imu.orientation", "imu.orientation_rate")) << "a prefix of a name is not its parent";
  EXPECT_FALSE(selects("joint_position[1]", "joint_position[10]"));
  EXPECT_FALSE(selects("imu", "stamp.tick"));
}

TEST(SelectFields, LeafSubtreeAndArrayItem) {
  const FlatRow row = flatten_message(sensor_state());
  const FlatRow tick = select_fields(row, "stamp.tick");
  ASSERT_EQ(tick.cells.size(), 1u);
  EXPECT_EQ(tick.cells[0].second, "42");
  EXPECT_EQ(
      paths_of(select_fields(row, "imu.orientation")),
      (std::vector<std::string>{"imu.orientation.w", "imu.orientation.x", "imu.orientation.y", "imu.orientation.z"}));
  const FlatRow joint = select_fields(row, "joint_position.3");
  ASSERT_EQ(joint.cells.size(), 1u);
  EXPECT_EQ(joint.cells[0].first, "joint_position[3]");
  EXPECT_EQ(joint.cells[0].second, "0.5");
  EXPECT_EQ(select_fields(row, "joint_position").cells.size(), 12u);
  EXPECT_EQ(select_fields(row, "feet.1.ankle_wrench.force.z").cells.at(0).second, "300");
  EXPECT_TRUE(select_fields(row, "imu.orient").cells.empty());
  EXPECT_TRUE(select_fields(row, "joint_position[12]").cells.empty());
}

TEST(NearbyFields, BelowTheLongestPartThatExists) {
  const FlatRow row = flatten_message(sensor_state());
  EXPECT_EQ(nearby_fields(row, "imu.orient"),
            (std::vector<std::string>{"imu.orientation", "imu.angular_velocity", "imu.linear_acceleration"}));
  EXPECT_EQ(nearby_fields(row, "bogus"),
            (std::vector<std::string>{"stamp", "joint_position", "joint_velocity", "feet", "imu"}));
  EXPECT_EQ(nearby_fields(row, "feet.0.nothing"),
            (std::vector<std::string>{"feet[0].ankle_wrench", "feet[0].bump_compression_m", "feet[0].bump_valid"}));
  const auto items = nearby_fields(row, "joint_position[40]", 3);
  EXPECT_EQ(items, (std::vector<std::string>{"joint_position[0]", "joint_position[1]", "joint_position[2]"}));
}
