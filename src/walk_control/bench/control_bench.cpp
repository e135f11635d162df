// Cost per 200 Hz tick of the feedback cores and the commander's mixer and limiter.

#include <benchmark/benchmark.h>

#include <cmath>

#include "walk_control/ankle_orientation_controller.hpp"
#include "walk_control/bump_foot_length_controller.hpp"
#include "walk_control/correction_mixer.hpp"
#include "walk_control/foot_force_controller.hpp"
#include "walk_control/joint_command_limiter.hpp"
#include "walk_control/zmp_com_admittance.hpp"
#include "walk_control/zmp_estimator.hpp"

#include "test_helpers.hpp"  // the cores configured from the project URDF

namespace walk_control {
namespace {

using test::kDt;

BumpReading tilted_reading(int k) {
  BumpReading r;
  const double wobble = 0.001 * std::sin(0.01 * k);
  r.compression_m = {0.012 + wobble, 0.010, 0.006 - wobble, 0.008};
  return r;
}

void BM_BumpGeometry(benchmark::State& state) {
  const BumpGeometry geometry = test::geometry();
  int k = 0;
  for (auto _ : state) benchmark::DoNotOptimize(geometry.estimate(tilted_reading(++k)));
}
BENCHMARK(BM_BumpGeometry);

void BM_FootForce(benchmark::State& state) {
  FootForceController c;
  FootForceInput in;
  in.desired_fz_n = {250.0, 250.0};
  in.measured_fz_n = {300.0, 200.0};
  for (auto _ : state) benchmark::DoNotOptimize(c.update(in, kDt));
}
BENCHMARK(BM_FootForce);

void BM_BumpFootLength(benchmark::State& state) {
  BumpFootLengthController c;
  BumpFootLengthInput in;
  in.support_state = SupportState{Support::kRightFoot, true};
  in.commanded_sole_height_m = {0.0, 0.01};
  in.bump = {test::geometry().estimate(tilted_reading(0)), test::geometry().estimate(tilted_reading(1))};
  for (auto _ : state) benchmark::DoNotOptimize(c.update(in, kDt));
}
BENCHMARK(BM_BumpFootLength);

void BM_AnkleOrientation(benchmark::State& state) {
  AnkleOrientationController c;
  AnkleOrientationInput in;
  in.bump = {test::geometry().estimate(tilted_reading(0)), test::geometry().estimate(tilted_reading(1))};
  for (auto _ : state) benchmark::DoNotOptimize(c.update(in, kDt));
}
BENCHMARK(BM_AnkleOrientation);

PerFoot<FootWrench> standing_feet() {
  PerFoot<FootWrench> feet;
  feet[0].force_in_ankle_n = Eigen::Vector3d(3.0, 1.0, 300.0);
  feet[0].moment_in_ankle_nm = Eigen::Vector3d(1.0, -2.0, 0.1);
  feet[0].ankle_in_world.translation() = Eigen::Vector3d(0.0, -0.1, 0.055);
  feet[1] = feet[0];
  feet[1].ankle_in_world.translation() = Eigen::Vector3d(0.0, 0.1, 0.055);
  return feet;
}

void BM_ZmpEstimator(benchmark::State& state) {
  const ZmpEstimator zmp(test::zmp_config());
  const auto feet = standing_feet();
  for (auto _ : state) benchmark::DoNotOptimize(zmp.estimate(feet));
}
BENCHMARK(BM_ZmpEstimator);

void BM_ZmpComAdmittance(benchmark::State& state) {
  ZmpComAdmittance c;
  ZmpComInput in;
  in.measured_zmp_xy = Eigen::Vector2d(0.01, -0.005);
  in.measured_zmp_valid = true;
  in.measured_com_valid = true;
  for (auto _ : state) benchmark::DoNotOptimize(c.update(in, kDt));
}
BENCHMARK(BM_ZmpComAdmittance);

void BM_MixerFourSources(benchmark::State& state) {
  CorrectionMixer mixer;
  const char* names[] = {"force", "bump", "ankle", "zmp"};
  for (const char* n : names) mixer.add_source(n);
  Correction c;
  c.foot[0] = {0.01, 0.02, -0.01};
  int k = 0;
  for (auto _ : state) {
    ++k;
    for (std::size_t i = 0; i < 4; ++i) {
      if (i == 3 && (k / 100) % 2 == 0) continue;  // one source drops and rejoins
      mixer.submit(SourceId{i}, c);
    }
    benchmark::DoNotOptimize(mixer.mix(kDt));
  }
}
BENCHMARK(BM_MixerFourSources);

void BM_JointCommandLimiter(benchmark::State& state) {
  JointCommandLimiter limiter = test::wide_limiter();
  JointVector target;
  target.fill(0.3);
  for (auto _ : state) {
    target[0] = -target[0];
    benchmark::DoNotOptimize(limiter.limit(target, kDt));
  }
}
BENCHMARK(BM_JointCommandLimiter);

/// Everything one tick does in the controllers and the commander's mixing stage (not the IK).
void BM_FullTick(benchmark::State& state) {
  const BumpGeometry geometry = test::geometry();
  FootForceController force;
  BumpFootLengthController bump;
  AnkleOrientationController ankle;
  const ZmpEstimator zmp(test::zmp_config());
  ZmpComAdmittance admittance;
  CorrectionMixer mixer;
  for (const char* n : {"force", "bump", "ankle", "zmp"}) mixer.add_source(n);
  JointCommandLimiter limiter = test::wide_limiter();
  const auto feet = standing_feet();
  int k = 0;
  for (auto _ : state) {
    ++k;
    const PerFoot<BumpEstimate> bumps{geometry.estimate(tilted_reading(k)), geometry.estimate(tilted_reading(k + 7))};
    FootForceInput f;
    f.desired_fz_n = {250.0, 250.0};
    f.measured_fz_n = {300.0, 200.0};
    const auto fo = force.update(f, kDt);
    BumpFootLengthInput b;
    b.support_state = SupportState{Support::kRightFoot, true};
    b.commanded_sole_height_m = {0.0, 0.01};
    b.bump = bumps;
    const auto bo = bump.update(b, kDt);
    const auto ao = ankle.update(AnkleOrientationInput{bumps, true}, kDt);
    const auto z = zmp.estimate(feet);
    ZmpComInput a;
    a.measured_zmp_xy = z.zmp_in_world.head<2>();
    a.measured_zmp_valid = z.valid;
    const auto zo = admittance.update(a, kDt);
    Correction c[4];
    for (std::size_t i = 0; i < kFootCount; ++i) {
      c[0].foot[i].ankle_dz_m = fo.ankle_dz_m[i];
      c[1].foot[i].ankle_dz_m = bo.du_m[i];
      c[2].foot[i].d_pitch_rad = ao.d_pitch_rad[i];
      c[2].foot[i].d_roll_rad = ao.d_roll_rad[i];
    }
    c[3].com_offset_m.head<2>() = zo.com_offset_xy_m;
    for (std::size_t i = 0; i < 4; ++i) mixer.submit(SourceId{i}, c[i]);
    const auto mixed = mixer.mix(kDt);
    JointVector target{};
    target[2] = mixed.sum.com_offset_m.x();
    target[4] = mixed.sum.foot[0].d_pitch_rad;
    benchmark::DoNotOptimize(limiter.limit(target, kDt));
  }
}
BENCHMARK(BM_FullTick);

}  // namespace
}  // namespace walk_control
