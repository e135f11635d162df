// The shared parameter schema on a toy Params struct: config reading, live and configure edits, validation.
#include "walk_config/param_table.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

namespace walk::config {
namespace {

struct ToyParams {
  double gain = 2.0;
  double clamp_m = 0.01;
  int corners = 3;
  bool hold = true;
};

const ParamTable<ToyParams>& toy_table() {
  static const ParamTable<ToyParams> table = {
      {"gain", "1/s", &ToyParams::gain, 0.0, 10.0, true, "a live gain"},
      {"clamp_m", "m", &ToyParams::clamp_m, 0.0, 0.05, false, "a configure-time clamp"},
      {"corners", "1", &ToyParams::corners, 3, 4, true, "a whole number"},
      {"hold", &ToyParams::hold, true, "an on/off flag"},
  };
  return table;
}

/// The toy rows read from a config text (every key read: finish() throws on one left over).
ToyParams read_toy(const char* yaml) {
  const ConfigReader cfg(YAML::Load(yaml), "toy.yaml");
  ToyParams params;
  read_params(cfg, toy_table(), params);
  cfg.finish();
  return params;
}

TEST(ParamTable, ReadsRowsFromTheConfigAndKeepsDefaultsOfKeysLeftOut) {
  const ToyParams params = read_toy("gain: 4.5");
  EXPECT_DOUBLE_EQ(params.gain, 4.5);
  EXPECT_DOUBLE_EQ(params.clamp_m, 0.01);
  EXPECT_DOUBLE_EQ(toy_table()[1].default_value(), 0.01);
}

TEST(ParamTable, AValueOutOfItsRangeNamesFileKeyAndRange) {
  const ConfigReader cfg(YAML::Load("clamp_m: 0.5"), "toy.yaml");
  ToyParams params;
  try {
    read_params(cfg, toy_table(), params);
    FAIL() << "0.5 m accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("toy.yaml: clamp_m"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("0.05"), std::string::npos) << e.what();
  }
}

TEST(ParamTable, LiveEditsOnlyReachLiveRowsAndStayInRange) {
  ToyParams params;
  EXPECT_FALSE(set_param_in(params, toy_table(), "gain", 3.0, Edit::kLive).has_value());
  EXPECT_DOUBLE_EQ(params.gain, 3.0);
  EXPECT_TRUE(set_param_in(params, toy_table(), "clamp_m", 0.02, Edit::kLive).has_value());
  EXPECT_FALSE(set_param_in(params, toy_table(), "clamp_m", 0.02, Edit::kConfigure).has_value());
  EXPECT_DOUBLE_EQ(params.clamp_m, 0.02);
  EXPECT_TRUE(set_param_in(params, toy_table(), "gain", 11.0, Edit::kConfigure).has_value());
  EXPECT_DOUBLE_EQ(params.gain, 3.0) << "a refused edit leaves the value";
  EXPECT_NE(set_param_in(params, toy_table(), "gian", 1.0, Edit::kLive)->find("known: gain clamp_m corners hold"),
            std::string::npos);
  params.gain = -1.0;
  EXPECT_TRUE(validate_in(params, toy_table()).has_value());
  EXPECT_EQ(*get_param_in(params, toy_table(), "clamp_m"), 0.02);
}

TEST(ParamTable, FlagsAndWholeNumbersAreReadAsTheirType) {
  const ToyParams params = read_toy("corners: 4\nhold: false");
  EXPECT_EQ(params.corners, 4);
  EXPECT_FALSE(params.hold);
  EXPECT_EQ(toy_table()[3].type, ParamType::kFlag);
  EXPECT_DOUBLE_EQ(toy_table()[3].default_value(), 1.0) << "a flag reads as 1 (on) or 0 (off)";
  EXPECT_DOUBLE_EQ(toy_table()[2].default_value(), 3.0);
}

TEST(ParamTable, AFlagOrAWholeNumberOfTheWrongKindIsRefusedByName) {
  for (const char* text : {"hold: 1.5", "corners: 3.5", "corners: 5"}) {
    EXPECT_THROW(read_toy(text), ConfigError) << text;
  }
  ToyParams params;
  const auto half = set_param_in(params, toy_table(), "hold", 0.5, Edit::kLive);
  ASSERT_TRUE(half.has_value());
  EXPECT_NE(half->find("hold"), std::string::npos) << *half;
  EXPECT_TRUE(params.hold) << "a refused edit leaves the value";
  EXPECT_TRUE(set_param_in(params, toy_table(), "corners", 3.5, Edit::kLive).has_value());
  EXPECT_FALSE(set_param_in(params, toy_table(), "hold", 0.0, Edit::kLive).has_value());
  EXPECT_FALSE(params.hold);
  EXPECT_FALSE(set_param_in(params, toy_table(), "corners", 4.0, Edit::kLive).has_value());
  EXPECT_EQ(params.corners, 4);
  EXPECT_EQ(*get_param_in(params, toy_table(), "hold"), 0.0);
}

}  // namespace
}  // namespace walk::config
