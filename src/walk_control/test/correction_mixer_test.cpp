#include "walk_control/correction_mixer.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace walk_control {
namespace {

constexpr double kDt = 0.005;
constexpr double kTau = 0.2;
// Stated bound: at a drop or rejoin a component moves by at most (1 - exp(-dt/tau)) = 2.47 % of the gap
// between its previous value and its new target per tick (dt = 5 ms, tau = 0.2 s).
const double kStepFraction = 1.0 - std::exp(-kDt / kTau);
// Plus, once, the snap of a residual below 1e-9 to exactly zero.
constexpr double kSnap = 1e-9;

Correction correction(const char* source, double right_dz, double com_x) {
  Correction c;
  c.source = source;
  c.foot[index(Foot::kRight)].ankle_dz_m = right_dz;
  c.com_offset_m.x() = com_x;
  return c;
}

double right_dz(const MixOutput& out) { return out.sum.foot[index(Foot::kRight)].ankle_dz_m; }

/// A source joining for the first time also blends in from zero; deliver long enough for that to settle
/// (20 tau leaves 2e-9 of the gap).
MixOutput deliver_until_settled(CorrectionMixer& mixer, const std::vector<Correction>& corrections) {
  MixOutput out;
  for (int k = 0; k < 800; ++k) {
    for (const auto& c : corrections) mixer.submit(c);
    out = mixer.mix(kDt);
  }
  return out;
}

TEST(CorrectionMixer, SumsLiveSources) {
  CorrectionMixer mixer;
  mixer.add_source("force");
  mixer.add_source("zmp");
  ASSERT_EQ(mixer.submit(correction("force", 0.01, 0.0)), SubmitStatus::kAccepted);
  const MixOutput first = mixer.mix(kDt);
  EXPECT_NEAR(right_dz(first), kStepFraction * 0.01, 1e-15);  // first join blends in from zero
  const MixOutput out = deliver_until_settled(mixer, {correction("force", 0.01, 0.0), correction("zmp", 0.005, 0.02)});
  EXPECT_EQ(out.live_sources, 2u);
  EXPECT_NEAR(right_dz(out), 0.015, 1e-15);
  EXPECT_NEAR(out.sum.com_offset_m.x(), 0.02, 1e-15);
  EXPECT_EQ(mixer.state(*mixer.find_source("force")), SourceState::kLive);
}

TEST(CorrectionMixer, DroppedSourceDecaysSmoothlyToZero) {
  CorrectionMixer mixer;
  const SourceId bump = mixer.add_source("bump");
  double previous = right_dz(deliver_until_settled(mixer, {correction("bump", 0.02, 0.0)}));
  ASSERT_NEAR(previous, 0.02, 1e-10);
  for (int k = 1; k <= 200; ++k) {  // nothing delivered for 1 s
    const double now = right_dz(mixer.mix(kDt));
    ASSERT_LE(std::abs(now - previous), kStepFraction * std::abs(previous) + kSnap) << "tick " << k;
    ASSERT_NEAR(now, previous * std::exp(-kDt / kTau), 1e-15);
    previous = now;
  }
  EXPECT_EQ(mixer.state(bump), SourceState::kDecaying);
  for (int k = 0; k < 2000; ++k) mixer.mix(kDt);
  EXPECT_EQ(mixer.state(bump), SourceState::kInactive);
  EXPECT_DOUBLE_EQ(mixer.contribution(bump).foot[index(Foot::kRight)].ankle_dz_m, 0.0);
}

TEST(CorrectionMixer, RejoiningSourceBlendsFromTheDecayedValue) {
  CorrectionMixer mixer;
  const SourceId bump = mixer.add_source("bump");
  deliver_until_settled(mixer, {correction("bump", 0.02, 0.0)});
  double previous = 0.0;
  for (int k = 0; k < 20; ++k) previous = right_dz(mixer.mix(kDt));  // 0.1 s gap
  const double rejoin_value = -0.01;  // a restarted layer may come back with a different value
  double worst_step = 0.0;
  for (int k = 1; k <= 800; ++k) {
    mixer.submit(correction("bump", rejoin_value, 0.0));
    const double now = right_dz(mixer.mix(kDt));
    const double step = std::abs(now - previous);
    ASSERT_LE(step, kStepFraction * std::abs(previous - rejoin_value) + kSnap) << "tick " << k;
    worst_step = std::max(worst_step, step);
    if (k == 1) EXPECT_EQ(mixer.state(bump), SourceState::kBlending);
    previous = now;
  }
  EXPECT_LT(worst_step, 0.001);  // < 1 mm per tick although the gap was 2.2 cm
  EXPECT_NEAR(previous, rejoin_value, 1e-9);
  EXPECT_EQ(mixer.state(bump), SourceState::kLive);
}

TEST(CorrectionMixer, DeadOrDisabledSourceDecaysEvenIfItDelivers) {
  CorrectionMixer mixer;
  const SourceId a = mixer.add_source("a");
  const SourceId b = mixer.add_source("b");
  const MixOutput settled = deliver_until_settled(mixer, {correction("a", 0.01, 0.0), correction("b", 0.0, 0.04)});
  mixer.set_alive(a, false);
  mixer.set_enabled(b, false);
  mixer.submit(correction("a", 0.01, 0.0));
  mixer.submit(correction("b", 0.0, 0.04));
  const MixOutput out = mixer.mix(kDt);
  EXPECT_EQ(out.live_sources, 0u);
  EXPECT_NEAR(right_dz(out), right_dz(settled) * std::exp(-kDt / kTau), 1e-15);
  EXPECT_NEAR(out.sum.com_offset_m.x(), settled.sum.com_offset_m.x() * std::exp(-kDt / kTau), 1e-15);
  EXPECT_EQ(mixer.state(a), SourceState::kDecaying);
}

TEST(CorrectionMixer, SaturatesEachSourceAndTheSum) {
  MixerConfig config;
  config.source_limits.ankle_dz_m = 0.03;
  config.sum_limits.ankle_dz_m = 0.05;
  CorrectionMixer mixer(config);
  const SourceId a = mixer.add_source("a");
  mixer.add_source("b");
  const MixOutput out = deliver_until_settled(mixer, {correction("a", 0.2, 0.0), correction("b", 0.029, 0.0)});
  EXPECT_NEAR(mixer.contribution(a).foot[index(Foot::kRight)].ankle_dz_m, 0.03, 1e-10);
  EXPECT_DOUBLE_EQ(right_dz(out), 0.05);
  EXPECT_EQ(out.sum_saturated_mask, 1u << 0);  // component 0: right ankle dz
}

TEST(CorrectionMixer, RejectsNonFiniteAndUnknownCorrections) {
  CorrectionMixer mixer;
  mixer.add_source("a");
  Correction bad = correction("a", 0.01, 0.0);
  bad.foot[index(Foot::kLeft)].d_roll_rad = std::nan("");
  EXPECT_EQ(mixer.submit(bad), SubmitStatus::kRejectedNonFinite);
  EXPECT_EQ(mixer.submit(correction("nobody", 0.01, 0.0)), SubmitStatus::kUnknownSource);
  EXPECT_EQ(mixer.submit(SourceId{5}, correction("a", 0.01, 0.0)), SubmitStatus::kUnknownSource);
  mixer.set_alive(SourceId{99}, false);  // ignored, not out of bounds
  EXPECT_EQ(mixer.state(SourceId{99}), SourceState::kInactive);
  EXPECT_EQ(mixer.rejected_count(), 3u);
  const MixOutput out = mixer.mix(kDt);
  EXPECT_EQ(out.live_sources, 0u);
  EXPECT_DOUBLE_EQ(right_dz(out), 0.0);
}

TEST(CorrectionMixer, RegistrationErrorsNameTheProblem) {
  CorrectionMixer mixer;
  mixer.add_source("force");
  EXPECT_THROW(mixer.add_source("force"), std::invalid_argument);
  EXPECT_THROW(mixer.add_source(""), std::invalid_argument);
  EXPECT_THROW(mixer.add_source(std::string(40, 'x')), std::invalid_argument);
  for (std::size_t i = 1; i < CorrectionMixer::kCapacity; ++i) mixer.add_source("s" + std::to_string(i));
  EXPECT_EQ(mixer.source_count(), CorrectionMixer::kCapacity);
  try {
    mixer.add_source("ninth");
    FAIL() << "a ninth source was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("ninth"), std::string::npos) << e.what();
  }
  MixerConfig bad;
  bad.decay_time_constant_s = 0.0;
  EXPECT_THROW(CorrectionMixer{bad}, std::invalid_argument);
}

TEST(CorrectionMixer, BadTimeStepHoldsDecay) {
  CorrectionMixer mixer;
  mixer.add_source("a");
  const double before = right_dz(deliver_until_settled(mixer, {correction("a", 0.01, 0.0)}));
  const MixOutput out = mixer.mix(std::nan(""));  // nothing delivered, but no time passed: no decay
  EXPECT_TRUE(out.time_step_rejected);
  EXPECT_DOUBLE_EQ(right_dz(out), before);
}

}  // namespace
}  // namespace walk_control
