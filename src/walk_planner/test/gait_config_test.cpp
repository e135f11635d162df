#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "surena_gait.hpp"
#include "walk_planner/gait_config.hpp"
#include "walk_planner/walking_pattern.hpp"

namespace walk_planner {
namespace {

TEST(GaitConfig, WithoutTheRobotsNumbersItIsRefused) { EXPECT_EQ(validate(GaitConfig{})->field, "total_mass_kg"); }

TEST(GaitConfig, DefaultsWithTheRobotAreValidAndMatchTheAuthorsGait) {
  const GaitConfig config = test::surena_gait();
  EXPECT_FALSE(validate(config).has_value());
  EXPECT_DOUBLE_EQ(config.step_length_m, 0.25);
  EXPECT_DOUBLE_EQ(config.step_width_m, 0.195);
  EXPECT_DOUBLE_EQ(config.step_time_s, 0.9);
  EXPECT_DOUBLE_EQ(config.double_support_s, 0.1);
  EXPECT_EQ(config.num_steps, 10);
  EXPECT_EQ(config.first_swing, Foot::kLeft);
  EXPECT_DOUBLE_EQ(config.com_height_m, 0.68);
  EXPECT_DOUBLE_EQ(config.initial_com_height_m, 0.71);
  EXPECT_EQ(config.total_mass_kg, test::surena().total_mass_kg);
  EXPECT_EQ(config.ankle_height_m, test::surena().sole_depth_m);
  EXPECT_EQ(config.heel_back_m, test::surena().heel_back_m);
}

struct BadField {
  const char* field;
  void (*spoil)(GaitConfig&);
  const char* expected_fragment;
};

class GaitConfigRejects : public ::testing::TestWithParam<BadField> {};

TEST_P(GaitConfigRejects, NamesTheFieldAndTheExpectation) {
  GaitConfig config = test::surena_gait();
  GetParam().spoil(config);
  const auto error = validate(config);
  ASSERT_TRUE(error.has_value());
  EXPECT_EQ(error->field, GetParam().field);
  const std::string message = error->message();
  EXPECT_NE(message.find(std::string("GaitConfig.") + GetParam().field), std::string::npos) << message;
  EXPECT_NE(message.find(GetParam().expected_fragment), std::string::npos) << message;
}

INSTANTIATE_TEST_SUITE_P(
    EachRule, GaitConfigRejects,
    ::testing::Values(BadField{"step_time_s", [](GaitConfig& c) { c.step_time_s = 0.0; }, "> 0"},
                      BadField{"step_time_s", [](GaitConfig& c) { c.step_time_s = -0.9; }, "> 0"},
                      BadField{"double_support_s", [](GaitConfig& c) { c.double_support_s = 0.0; }, "> 0"},
                      BadField{"double_support_s", [](GaitConfig& c) { c.double_support_s = 0.9; }, "< step_time_s"},
                      BadField{"step_length_m", [](GaitConfig& c) { c.step_length_m = 0.5; }, "[0, 0.40]"},
                      BadField{"step_length_m", [](GaitConfig& c) { c.step_length_m = -0.1; }, "[0, 0.40]"},
                      BadField{"first_step_fraction", [](GaitConfig& c) { c.first_step_fraction = 0.0; }, "(0, 1]"},
                      BadField{"first_step_fraction", [](GaitConfig& c) { c.first_step_fraction = 1.5; }, "(0, 1]"},
                      BadField{"step_width_m", [](GaitConfig& c) { c.step_width_m = 0.1; }, "sole_width_m"},
                      BadField{"num_steps", [](GaitConfig& c) { c.num_steps = 0; }, "[1, 1000]"},
                      BadField{"com_height_m", [](GaitConfig& c) { c.com_height_m = 0.0; }, "> 0"},
                      BadField{"initial_com_height_m", [](GaitConfig& c) { c.initial_com_height_m = -1.0; }, "> 0"},
                      BadField{"com_lowering_s", [](GaitConfig& c) { c.com_lowering_s = 0.0; }, "> 0"},
                      BadField{"swing_height_m", [](GaitConfig& c) { c.swing_height_m = 0.3; }, "[0, 0.20]"},
                      BadField{"initial_transfer_s", [](GaitConfig& c) { c.initial_transfer_s = 0.0; }, "> 0"},
                      BadField{"final_transfer_s", [](GaitConfig& c) { c.final_transfer_s = -1.0; }, "> 0"},
                      BadField{"total_mass_kg", [](GaitConfig& c) { c.total_mass_kg = 0.0; }, "> 0 kg"},
                      BadField{"step_time_s", [](GaitConfig& c) { c.step_time_s = std::nan(""); }, "finite"},
                      BadField{"com_height_m",
                               [](GaitConfig& c) { c.com_height_m = std::numeric_limits<double>::infinity(); },
                               "finite"}),
    [](const ::testing::TestParamInfo<BadField>& info) {
      return std::string(info.param.field) + "_" + std::to_string(info.index);
    });

TEST(GaitConfig, MessageCarriesTheValue) {
  GaitConfig config = test::surena_gait();
  config.double_support_s = 1.5;
  const auto error = validate(config);
  ASSERT_TRUE(error.has_value());
  EXPECT_EQ(error->message(), "GaitConfig.double_support_s = 1.5: expected < step_time_s");
}

TEST(GaitConfig, WalkingPatternThrowsWithTheMessage) {
  GaitConfig config = test::surena_gait();
  config.step_time_s = -1.0;
  try {
    WalkingPattern pattern(config);
    FAIL() << "an invalid config was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("GaitConfig.step_time_s"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace walk_planner
