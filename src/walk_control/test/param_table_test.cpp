#include <gtest/gtest.h>

#include <set>
#include <string>

#include "walk_control/ankle_orientation_controller.hpp"
#include "walk_control/bump_foot_length_controller.hpp"
#include "walk_control/foot_force_controller.hpp"
#include "walk_control/zmp_com_admittance.hpp"

namespace walk_control {
namespace {

template <typename Params>
void expect_well_formed_table() {
  const auto& table = Params::describe();
  ASSERT_FALSE(table.empty());
  std::set<std::string> names;
  for (const auto& row : table) {
    EXPECT_TRUE(names.insert(row.name).second) << "duplicate " << row.name;
    EXPECT_LE(row.min, row.max) << row.name;
    EXPECT_GE(row.default_value(), row.min) << row.name;
    EXPECT_LE(row.default_value(), row.max) << row.name;
    EXPECT_FALSE(std::string(row.unit).empty()) << row.name;
  }
  EXPECT_FALSE(Params{}.validate().has_value());
}

TEST(ParamTable, EveryControllerTableIsWellFormedAndDefaultsAreInRange) {
  expect_well_formed_table<FootForceParams>();
  expect_well_formed_table<BumpFootLengthParams>();
  expect_well_formed_table<AnkleOrientationParams>();
  expect_well_formed_table<ZmpComParams>();
}

TEST(ParamTable, SetParamChecksNameAndRangeAndLeavesValueOnError) {
  ZmpComParams p;
  auto error = p.set_param("kc_com_x", 25.0);
  ASSERT_TRUE(error.has_value());
  EXPECT_NE(error->find("kc_com_x"), std::string::npos) << *error;
  EXPECT_NE(error->find("[0, 20]"), std::string::npos) << *error;
  EXPECT_DOUBLE_EQ(p.kc_com_x_per_s, 4.5);
  error = p.set_param("kc", 1.0);
  ASSERT_TRUE(error.has_value());
  EXPECT_NE(error->find("kc_com_y"), std::string::npos) << "known names listed: " << *error;
  EXPECT_TRUE(p.set_param("kr", std::nan("")).has_value());
  EXPECT_FALSE(p.set_param("kr", 0.0).has_value());
  EXPECT_DOUBLE_EQ(p.kr_per_s, 0.0);
}

TEST(ParamTable, GetParamReadsByName) {
  const AnkleOrientationParams p;
  const auto value = get_param_in(p, AnkleOrientationParams::describe(), "kr");
  ASSERT_TRUE(value.has_value());
  EXPECT_DOUBLE_EQ(*value, 6.0);
  EXPECT_FALSE(get_param_in(p, AnkleOrientationParams::describe(), "nope").has_value());
}

TEST(ParamTable, LiveEditRefusesConfigureTimeRows) {
  BumpFootLengthController c;
  const auto error = c.set_param("max_lift", 0.01);
  ASSERT_TRUE(error.has_value());
  EXPECT_NE(error->find("not live-tunable"), std::string::npos) << *error;
  EXPECT_DOUBLE_EQ(c.params().max_lift_m, 0.04);
}

}  // namespace
}  // namespace walk_control
