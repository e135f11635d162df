#include <cmath>

#include <gtest/gtest.h>

#include "surena_gait.hpp"
#include "walk_planner/dcm_planner.hpp"
#include "walk_planner/dcm_transition.hpp"
#include "walk_planner/walking_pattern.hpp"

namespace walk_planner {
namespace {

constexpr double kRecursionTol_m = 1e-6;

WalkingPattern started_pattern() {
  WalkingPattern pattern{test::surena_gait()};
  pattern.start(0.0);
  return pattern;
}

TEST(DcmPlanner, OmegaIsSqrtGOverZ) {
  const DcmPlanner planner(0.68, 9.81, 4);
  EXPECT_NEAR(planner.omega(), std::sqrt(9.81 / 0.68), 1e-12);
}

TEST(DcmPlanner, EndOfStepValuesFollowTheBackwardRecursion) {
  const WalkingPattern pattern = started_pattern();
  const DcmPlanner& dcm = pattern.dcm_planner();
  const int n = static_cast<int>(pattern.footsteps().size());
  const double omega = dcm.omega();
  // xi_eos,N = final VRP (midpoint of the final feet).
  EXPECT_LT((dcm.recursion(n - 1).dcm_end_of_step_xy - pattern.footsteps().final_midpoint_xy()).norm(),
            kRecursionTol_m);
  for (int i = 1; i < n; ++i) {
    const StepRecursion& previous = dcm.recursion(i - 1);
    const StepRecursion& step = dcm.recursion(i);
    const double period_s = step.end_of_step_s - previous.end_of_step_s;
    EXPECT_NEAR(period_s, pattern.config().step_time_s, 1e-12);
    const Eigen::Vector2d expected =
        step.vrp_xy + std::exp(-omega * period_s) * (step.dcm_end_of_step_xy - step.vrp_xy);
    EXPECT_LT((previous.dcm_end_of_step_xy - expected).norm(), kRecursionTol_m) << "step " << i;
  }
}

TEST(DcmPlanner, SampledDcmMeetsTheRecursionAtEveryStep) {
  const WalkingPattern pattern = started_pattern();
  const DcmPlanner& dcm = pattern.dcm_planner();
  for (std::size_t k = 0; k < pattern.footsteps().size(); ++k) {
    const StepRecursion& r = dcm.recursion(static_cast<int>(k));
    const double begin_s = pattern.timeline().single_support_begin_s(k);
    const double end_s = pattern.timeline().single_support_end_s(k);
    EXPECT_LT((dcm.evaluate(begin_s).dcm_xy - r.dcm_single_support_begin_xy).norm(), kRecursionTol_m) << k;
    EXPECT_LT((dcm.evaluate(end_s).dcm_xy - r.dcm_single_support_end_xy).norm(), kRecursionTol_m) << k;
    // The single-support exponential, continued to t_eos, reaches xi_eos (the paper's end-of-step DCM).
    const DcmSegment& single = dcm.segment_at(0.5 * (begin_s + end_s));
    ASSERT_EQ(single.tag.kind, SegmentKind::kSingleSupport);
    const Eigen::Vector2d at_eos = evaluate_segment(single, r.end_of_step_s, dcm.omega()).dcm_xy;
    EXPECT_LT((at_eos - r.dcm_end_of_step_xy).norm(), kRecursionTol_m) << k;
    // And its ZMP is the VRP on the stance foot.
    EXPECT_LT((dcm.evaluate(0.5 * (begin_s + end_s)).zmp_xy - r.vrp_xy).norm(), 1e-9) << k;
  }
}

TEST(DcmPlanner, DcmVelocityAndAccelerationAreContinuousSoTheZmpRateIs) {
  // zmp' = xi' - xi''/omega: continuous when the DCM acceleration is. Sampled at t +- 1e-6 s; the DCM
  // jerk stays below 1000 m/s^3 here, so a continuous acceleration moves < 2e-3 m/s^2 across the gap.
  const WalkingPattern pattern = started_pattern();
  const DcmPlanner& dcm = pattern.dcm_planner();
  double worst_velocity_mps = 0.0;
  double worst_acceleration_mps2 = 0.0;
  for (const DcmSegment& segment : dcm.segments()) {
    if (segment.begin_s <= 0.0) {
      continue;
    }
    const DcmState before = dcm.evaluate(segment.begin_s - 1e-6);
    const DcmState after = dcm.evaluate(segment.begin_s + 1e-6);
    worst_velocity_mps = std::max(worst_velocity_mps, (after.dcm_velocity_xy - before.dcm_velocity_xy).norm());
    worst_acceleration_mps2 =
        std::max(worst_acceleration_mps2, (after.dcm_acceleration_xy - before.dcm_acceleration_xy).norm());
  }
  EXPECT_LT(worst_velocity_mps, 1e-4);
  EXPECT_LT(worst_acceleration_mps2, 2e-3);
}

TEST(DcmPlanner, ClosedFormComMatchesNumericalIntegration) {
  // Integrate xdot = -omega (x - xi) with RK4 at 1 kHz on the planned DCM and compare.
  const WalkingPattern pattern = started_pattern();
  const DcmPlanner& dcm = pattern.dcm_planner();
  const double omega = dcm.omega();
  const double dt_s = 1e-3;
  Eigen::Vector2d com = dcm.evaluate(0.0).com_xy;
  double worst_m = 0.0;
  const auto rate = [&](double t, const Eigen::Vector2d& x) { return (-omega * (x - dcm.evaluate(t).dcm_xy)).eval(); };
  for (double t = 0.0; t < dcm.motion_end_s() + 1.0; t += dt_s) {
    const Eigen::Vector2d k1 = rate(t, com);
    const Eigen::Vector2d k2 = rate(t + 0.5 * dt_s, com + 0.5 * dt_s * k1);
    const Eigen::Vector2d k3 = rate(t + 0.5 * dt_s, com + 0.5 * dt_s * k2);
    const Eigen::Vector2d k4 = rate(t + dt_s, com + dt_s * k3);
    com += dt_s / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    worst_m = std::max(worst_m, (com - dcm.evaluate(t + dt_s).com_xy).norm());
  }
  EXPECT_LT(worst_m, 1e-6);
}

TEST(DcmTransition, QuinticMatchesBothEnds) {
  const DcmBoundary begin{{0.1, -0.2}, {0.3, 0.4}, {-1.0, 2.0}};
  const DcmBoundary end{{0.5, 0.1}, {-0.2, 0.1}, {0.5, -0.7}};
  const double duration_s = 0.1;
  const Polynomial2d p = plan_dcm_transition(begin, end, duration_s);
  EXPECT_LT((p.value(0.0) - begin.position).norm(), 1e-12);
  EXPECT_LT((p.derivative(0.0, 1) - begin.velocity).norm(), 1e-9);
  EXPECT_LT((p.derivative(0.0, 2) - begin.acceleration).norm(), 1e-8);
  EXPECT_LT((p.value(duration_s) - end.position).norm(), 1e-10);
  EXPECT_LT((p.derivative(duration_s, 1) - end.velocity).norm(), 1e-8);
  EXPECT_LT((p.derivative(duration_s, 2) - end.acceleration).norm(), 1e-6);
  EXPECT_EQ(p.coefficients().col(6).norm(), 0.0);
}

TEST(DcmTransition, StopBringsDcmAndComToRest) {
  const double omega = std::sqrt(9.81 / 0.68);
  const DcmBoundary begin = exponential_boundary({0.05, 0.06}, {0.0, 0.0975}, omega);
  const Eigen::Vector2d com_begin(0.01, 0.03);
  const Eigen::Vector2d rest(0.0, 0.0);
  const double duration_s = 1.0;
  const Polynomial2d p = plan_dcm_stop(begin, com_begin, rest, duration_s, omega);
  const DcmSegment segment = make_polynomial_segment(0.0, duration_s, p, com_begin, omega, SegmentTag{});
  const DcmState end = evaluate_segment(segment, duration_s, omega);
  EXPECT_LT((end.dcm_xy - rest).norm(), 1e-9);
  EXPECT_LT(end.dcm_velocity_xy.norm(), 1e-8);
  EXPECT_LT((end.com_xy - rest).norm(), 1e-9);
  EXPECT_LT(end.com_velocity_xy.norm(), 1e-8);
  EXPECT_LT((evaluate_segment(segment, 0.0, omega).com_xy - com_begin).norm(), 1e-12);
}

}  // namespace
}  // namespace walk_planner
