#include <gtest/gtest.h>

#include <cmath>

#include "walk_runtime/parameters.hpp"

using walk::runtime::ParameterTable;

TEST(ParameterTable, SetWithinRangeChangesTheBoundVariable) {
  double kp = 0.5;
  ParameterTable table;
  table.declare({"kp", "1/s", 0.0, 2.0, true, "gain"}, &kp);
  EXPECT_EQ(table.set("kp", 1.5, true), "");
  EXPECT_DOUBLE_EQ(kp, 1.5);
  EXPECT_DOUBLE_EQ(*table.get("kp"), 1.5);
}

TEST(ParameterTable, RejectsOutOfRangeNanUnknownAndNotLive) {
  double kp = 0.5, rate = 200;
  ParameterTable table;
  table.declare({"kp", "1/s", 0.0, 2.0, true, ""}, &kp);
  table.declare({"rate", "Hz", 100, 1000, false, ""}, &rate);
  EXPECT_EQ(table.set("kp", 3.0, true), "kp: 3 is outside [0, 2] 1/s");
  EXPECT_NE(table.set("kp", std::nan(""), true), "");
  EXPECT_EQ(table.set("kd", 1.0, true), "unknown parameter 'kd' (known: kp, rate)");
  EXPECT_EQ(table.set("rate", 500, true), "rate: not live-tunable; disable the node first");
  EXPECT_EQ(table.set("rate", 500, false), "");
  EXPECT_DOUBLE_EQ(kp, 0.5);
  EXPECT_DOUBLE_EQ(rate, 500);
  EXPECT_FALSE(table.get("kd").has_value());
}

TEST(ParameterTable, DeclaringAnOutOfRangeDefaultIsAnError) {
  double kp = 5.0;
  ParameterTable table;
  EXPECT_THROW(table.declare({"kp", "", 0.0, 2.0, true, ""}, &kp), std::invalid_argument);
}
