#include <gtest/gtest.h>

#include <cmath>

#include "correction_collector.hpp"

using walk_commander::CorrectionCollector;
using walk_commander::Receipt;

namespace {
walk::msg::NodeStatus controller(const char* name) {
  walk::msg::NodeStatus s;
  s.name(name);
  s.role(walk::msg::NodeRole::ROLE_CONTROLLER);
  s.state(walk::msg::NodeState::STATE_ACTIVE);
  return s;
}
// A collector that knows controllers "a" and "b" from their status.
CorrectionCollector collector_of_a_and_b() {
  CorrectionCollector collector({});
  collector.on_status(controller("a"));
  collector.on_status(controller("b"));
  return collector;
}
walk::msg::Correction correction(const char* source, std::uint64_t tick, double dz) {
  walk::msg::Correction c;
  c.source(source);
  c.stamp().tick(tick);
  c.feet()[0].ankle_dz(dz);
  return c;
}
}  // namespace

TEST(CorrectionCollector, WaitsForEveryExpectedSourceThenSums) {
  CorrectionCollector collector = collector_of_a_and_b();
  collector.on_correction(correction("a", 1, 0.001));
  collector.on_correction(correction("b", 0, 0.002));
  EXPECT_FALSE(collector.complete(1));
  collector.on_correction(correction("b", 1, 0.002));
  EXPECT_TRUE(collector.complete(1));
  double dz = 0.0;
  for (std::uint64_t k = 1; k < 400; ++k) {  // mixer blends a new source in over a few time constants
    collector.on_correction(correction("a", k, 0.001));
    collector.on_correction(correction("b", k, 0.002));
    dz = collector.mix(k, 0.005).sum.foot[0].ankle_dz_m;
  }
  EXPECT_NEAR(dz, 0.003, 0.003 * 1e-4);  // 2 s = 10 tau: e^-10 of the gap left
}

TEST(CorrectionCollector, ADroppedSourceDecaysWithoutAStepAndRejoins) {
  CorrectionCollector collector = collector_of_a_and_b();
  double dz = 0.0;
  std::uint64_t k = 0;
  for (; k < 400; ++k) {
    collector.on_correction(correction("a", k, 0.02));
    dz = collector.mix(k, 0.005).sum.foot[0].ankle_dz_m;
  }
  ASSERT_NEAR(dz, 0.02, 0.02 * 1e-4);
  // "a" stops delivering: the tick is mixed without it (deadline passed).
  double previous = dz, largest_step = 0.0;
  for (std::uint64_t end = k + 200; k < end; ++k) {
    dz = collector.mix(k, 0.005).sum.foot[0].ankle_dz_m;
    largest_step = std::max(largest_step, std::fabs(dz - previous));
    previous = dz;
  }
  EXPECT_EQ(collector.drops(), 1u);
  EXPECT_TRUE(collector.complete(k));                      // a dropped source is not waited for
  EXPECT_LT(std::fabs(dz), 0.02 * std::exp(-5.0) * 1.01);  // 1 s = 5 tau of decay
  EXPECT_LT(largest_step, 0.02 * 0.03);                    // 2.5% of the gap per tick at dt 5 ms, tau 0.2 s
  collector.on_correction(correction("a", k, 0.02));
  EXPECT_GT(collector.mix(k, 0.005).sum.foot[0].ankle_dz_m, dz);  // blends back in
  EXPECT_EQ(collector.expected_count(), 1u);
}

TEST(CorrectionCollector, AFinishedOrDeadSourceIsNotWaitedFor) {
  CorrectionCollector collector = collector_of_a_and_b();
  collector.on_correction(correction("a", 3, 0.0));
  EXPECT_FALSE(collector.complete(4));
  walk::msg::NodeStatus status;
  status.name("a");
  status.state(walk::msg::NodeState::STATE_FINALIZED);
  collector.on_status(status);
  EXPECT_TRUE(collector.complete(4));
  collector.on_correction(correction("a", 5, std::nan("")));
  EXPECT_EQ(collector.rejected(), 1u);
}

TEST(CorrectionCollector, TakesOneCorrectionPerSourceAndTick) {
  CorrectionCollector collector = collector_of_a_and_b();
  EXPECT_EQ(collector.on_correction(correction("a", 5, 0.01)), Receipt::kTaken);
  EXPECT_EQ(collector.on_correction(correction("a", 5, 0.01)), Receipt::kResent);  // a repeated sensor tick
  for (int i = 0; i < 9; ++i) {  // a flood: ten corrections for one tick
    EXPECT_EQ(collector.on_correction(correction("a", 5, 0.02 + 0.001 * i)), Receipt::kDropped);
  }
  EXPECT_EQ(collector.on_correction(correction("a", 4, 0.0)), Receipt::kDropped);  // older than the latest
  EXPECT_EQ(collector.dropped(), 10u);
  for (int i = 0; i < 400; ++i) collector.mix(5, 0.005);  // blended fully in
  EXPECT_NEAR(collector.mix(5, 0.005).sum.foot[0].ankle_dz_m, 0.01, 1e-6) << "the first correction of the tick";
  EXPECT_EQ(collector.on_correction(correction("a", 6, 0.01)), Receipt::kTaken);
}

TEST(CorrectionCollector, DropsCorrectionsFromAnythingButARunningController) {
  CorrectionCollector collector = collector_of_a_and_b();
  EXPECT_EQ(collector.on_correction(correction("rogue", 1, 0.01)), Receipt::kDropped);
  EXPECT_EQ(collector.expected_count(), 0u) << "never waited for";
  auto planner = controller("planner");
  planner.role(walk::msg::NodeRole::ROLE_PLANNER);
  collector.on_status(planner);
  EXPECT_EQ(collector.on_correction(correction("planner", 1, 0.01)), Receipt::kDropped);
  EXPECT_EQ(collector.dropped(), 2u);
}

TEST(CorrectionCollector, ARejectedCorrectionAnswersItsTickWithNothing) {
  CorrectionCollector collector = collector_of_a_and_b();
  collector.on_correction(correction("b", 1, 0.0));
  EXPECT_EQ(collector.on_correction(correction("a", 1, std::nan(""))), Receipt::kRejected);
  EXPECT_EQ(collector.on_correction(correction("a", 1, 0.01)), Receipt::kDropped) << "the tick had its answer";
  EXPECT_TRUE(collector.complete(1)) << "not waited for";
  EXPECT_EQ(collector.mix(1, 0.005).sum.foot[0].ankle_dz_m, 0.0);
  EXPECT_EQ(collector.on_correction(correction("a", 2, 5.0)), Receipt::kRejected);  // 5 m: not a correction
  EXPECT_EQ(collector.rejected(), 2u);
  EXPECT_EQ(collector.on_correction(correction("a", 3, 0.01)), Receipt::kTaken);
}
