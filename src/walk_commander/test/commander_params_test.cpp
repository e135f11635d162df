// The commander's declared rows: the sum limits' defaults are the mixer's, and a config sets them by key.
#include <gtest/gtest.h>

#include <yaml-cpp/yaml.h>

#include "walk_commander/commander_params.hpp"

namespace walk_commander {
namespace {

TEST(SumLimitKeys, DefaultsAreTheMixersAndTheConfigSetsThemByKey) {
  const walk_control::CorrectionLimits mixer = walk_control::MixerConfig{}.sum_limits;
  const walk_control::CorrectionLimits unchanged = SumLimitKeys{}.applied_to(mixer);
  EXPECT_DOUBLE_EQ(unchanged.ankle_dz_m, mixer.ankle_dz_m);
  EXPECT_DOUBLE_EQ(unchanged.d_pitch_rad, mixer.d_pitch_rad);
  EXPECT_DOUBLE_EQ(unchanged.d_roll_rad, mixer.d_roll_rad);
  EXPECT_DOUBLE_EQ(unchanged.ankle_dxy_m, mixer.ankle_dxy_m);

  const walk::config::ConfigReader cfg(YAML::Load("{d_roll_rad: 0.2, ankle_dz_m: 0.05}"), "inline.yaml");
  SumLimitKeys keys;
  walk::config::read_params(cfg, SumLimitKeys::describe(), keys);
  const walk_control::CorrectionLimits set = keys.applied_to(mixer);
  EXPECT_DOUBLE_EQ(set.d_roll_rad, 0.2);
  EXPECT_DOUBLE_EQ(set.ankle_dz_m, 0.05);
  EXPECT_DOUBLE_EQ(set.d_pitch_rad, mixer.d_pitch_rad);
  EXPECT_EQ(set.com_offset_m, mixer.com_offset_m);  // read beside the rows, not by them

  const walk::config::ConfigReader bad(YAML::Load("{d_pitch_rad: 1.0}"), "inline.yaml");
  try {
    walk::config::read_params(bad, SumLimitKeys::describe(), keys);
    FAIL() << "an out-of-range limit was accepted";
  } catch (const walk::config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("inline.yaml: d_pitch_rad: expected a number in [0, 0.6]"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace walk_commander
