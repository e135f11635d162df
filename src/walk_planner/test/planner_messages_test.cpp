#include <gtest/gtest.h>

#include <yaml-cpp/yaml.h>

#include "planner_messages.hpp"
#include "surena_gait.hpp"
#include "walk_planner/walking_pattern.hpp"

using namespace walk_planner;

namespace {
walk::config::ConfigReader gait_yaml(const std::string& text) {
  return walk::config::ConfigReader(YAML::Load(text), "gait.yaml", "gait");
}
}  // namespace

TEST(PlannerMessages, GaitConfigFromYamlWithValidation) {
  const auto& robot = test::surena();
  const auto c = gait_config_from(gait_yaml("{step_length_m: 0.2, num_steps: 4, first_swing: right}"), robot);
  EXPECT_DOUBLE_EQ(c.step_length_m, 0.2);
  EXPECT_EQ(c.num_steps, 4);
  EXPECT_EQ(c.first_swing, Foot::kRight);
  EXPECT_EQ(c.total_mass_kg, robot.total_mass_kg);
  EXPECT_THROW(gait_config_from(gait_yaml("{step_time_s: 0.5, double_support_s: 0.6}"), robot),
               walk::config::ConfigError);
  EXPECT_THROW(gait_config_from(gait_yaml("{step_lenght_m: 0.2}"), robot), walk::config::ConfigError);
  // The robot's numbers are the URDF's only: a gait cannot restate them.
  EXPECT_THROW(gait_config_from(gait_yaml("{total_mass_kg: 43.75}"), robot), walk::config::ConfigError);
}

// Every row of the gait's schema is a key of the gait section, range-checked with the row's range, and
// a key left out keeps the struct's default.
TEST(PlannerMessages, EveryGaitRowIsReadWithItsRange) {
  const auto& robot = test::surena();
  for (const auto& row : GaitConfig::describe()) {
    const GaitConfig defaults = gait_config_from(gait_yaml("{}"), robot);
    EXPECT_EQ(row.get(defaults), row.default_value()) << row.name;
    const std::string too_big = "{" + std::string(row.name) + ": " + std::to_string(row.max + 1.0) + "}";
    try {
      gait_config_from(gait_yaml(too_big), robot);
      ADD_FAILURE() << row.name << " accepted " << too_big;
    } catch (const walk::config::ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("gait.yaml: gait." + std::string(row.name)), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(gait_config_from(gait_yaml("{step_width_m: 0.1}"), robot), walk::config::ConfigError)
      << "narrower than the sole (the robot's number)";
}

TEST(PlannerMessages, ReferenceCarriesFeetPhaseAndForcesInWireOrder) {
  GaitConfig config = test::surena_gait();
  config.com_height_m = 0.60;
  config.initial_com_height_m = 0.62;
  WalkingPattern pattern(config);
  pattern.start(0.0);
  walk::msg::GaitReference m;
  // Find a single-support instant with the left foot swinging and descending.
  for (double t = 0.0; t < 6.0; t += 0.005) {
    const auto s = pattern.sample(t);
    to_message(s, 7, t, m);
    if (s.phase == PatternPhase::kSingleSupport && s.left_ankle.velocity.z() < 0.0) {
      EXPECT_EQ(m.phase(), walk::msg::PHASE_SINGLE_SUPPORT);
      EXPECT_EQ(m.support(), walk::msg::SUPPORT_RIGHT);
      EXPECT_EQ(m.swing_descending(), 1u);
      EXPECT_DOUBLE_EQ(m.ankle_pose()[0].position().y(), s.right_ankle.position.y());  // 0 = right
      EXPECT_DOUBLE_EQ(m.desired_force_z()[0], s.desired_forces.right_n);
      EXPECT_EQ(m.stamp().tick(), 7u);
      return;
    }
  }
  FAIL() << "no descending left swing found";
}
