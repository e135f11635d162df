#include "walk_tools/rate_stats.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace walk::tools {
namespace {

TEST(RateStats, AnEvenStreamHasItsRateAndNoSpread) {
  std::vector<double> t;
  t.reserve(201);
  for (int i = 0; i < 201; ++i) t.push_back(10.0 + 0.005 * i);
  const RateStats s = rate_stats(t);
  EXPECT_EQ(s.messages, 201u);
  EXPECT_NEAR(s.rate_hz, 200.0, 1e-9);
  EXPECT_NEAR(s.min_period_s, 0.005, 1e-12);
  EXPECT_NEAR(s.max_period_s, 0.005, 1e-12);
  EXPECT_NEAR(s.std_dev_period_s, 0.0, 1e-9);
}

TEST(RateStats, AGapShowsInTheMaximumAndTheSpread) {
  const RateStats s = rate_stats({0.0, 0.01, 0.02, 0.05});  // periods 0.01, 0.01, 0.03
  EXPECT_NEAR(s.rate_hz, 3.0 / 0.05, 1e-9);
  EXPECT_NEAR(s.min_period_s, 0.01, 1e-12);
  EXPECT_NEAR(s.max_period_s, 0.03, 1e-12);
  const double mean = 0.05 / 3.0;
  const double variance = (2 * (0.01 - mean) * (0.01 - mean) + (0.03 - mean) * (0.03 - mean)) / 3.0;
  EXPECT_NEAR(s.std_dev_period_s, std::sqrt(variance), 1e-12);
}

TEST(RateStats, FewerThanTwoMessagesHaveNoRate) {
  EXPECT_EQ(rate_stats({}).rate_hz, 0.0);
  EXPECT_EQ(rate_stats({1.0}).messages, 1u);
  EXPECT_EQ(rate_stats({1.0}).rate_hz, 0.0);
}

}  // namespace
}  // namespace walk::tools
