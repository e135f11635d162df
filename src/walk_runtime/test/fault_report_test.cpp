#include "walk_runtime/fault_report.hpp"

#include <gtest/gtest.h>

namespace walk::runtime {
namespace {

TEST(FaultReport, SplitsAtBothSeparators) {
  EXPECT_EQ(fault_items("r_B frozen, l_A noisy; r_ft spikes"),
            (std::vector<std::string>{"r_B frozen", "l_A noisy", "r_ft spikes"}));
  EXPECT_TRUE(fault_items("").empty());
}

TEST(FaultReport, CountsOnlyItemsThatAppear) {
  EXPECT_EQ(new_fault_count("", "r_B frozen"), 1u);
  EXPECT_EQ(new_fault_count("r_B frozen", "r_B frozen; r_ft spikes"), 1u);
  // One of two faults clearing is no new fault.
  EXPECT_EQ(new_fault_count("r_B frozen; r_ft spikes", "r_B frozen"), 0u);
  EXPECT_EQ(new_fault_count("r_B frozen", ""), 0u);
  EXPECT_EQ(new_fault_count("r_B frozen", "l_B frozen, l_C frozen"), 2u);
}

}  // namespace
}  // namespace walk::runtime
