// Asserts that the per-tick paths do not touch the heap, by counting global operator new calls.

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "test_helpers.hpp"
#include "walk_control/ankle_orientation_controller.hpp"
#include "walk_control/bump_foot_length_controller.hpp"
#include "walk_control/correction_mixer.hpp"
#include "walk_control/foot_force_controller.hpp"
#include "walk_control/joint_command_limiter.hpp"
#include "walk_control/zmp_com_admittance.hpp"
#include "walk_control/zmp_estimator.hpp"

namespace {
std::atomic<long> g_allocations{0};
}

void* operator new(std::size_t size) {
  ++g_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace walk_control {
namespace {

TEST(NoAllocation, EveryPerTickUpdateIsAllocationFree) {
  // Configuration (allowed to allocate).
  FootForceController force;
  BumpFootLengthController bump;
  AnkleOrientationController ankle;
  ZmpComAdmittance admittance;
  const ZmpEstimator zmp(test::zmp_config());
  const BumpGeometry geometry = test::geometry();
  CorrectionMixer mixer;
  const SourceId force_id = mixer.add_source("force");
  mixer.add_source("bump");
  JointCommandLimiter limiter = test::wide_limiter();
  const BumpReading reading = test::reading_for_angles(0.01, 0.02, -0.03);
  PerFoot<FootWrench> feet;
  feet[0].force_in_ankle_n.z() = 300.0;
  feet[1].force_in_ankle_n.z() = 200.0;

  const long before = g_allocations.load();
  for (int k = 0; k < 100; ++k) {
    FootForceInput f;
    f.desired_fz_n = {250.0, 250.0};
    f.measured_fz_n = {300.0, 200.0};
    const FootForceOutput fo = force.update(f, 0.005);
    BumpFootLengthInput b;
    b.support_state = SupportState{Support::kRightFoot, true};
    b.commanded_sole_height_m = {0.0, 0.01};
    b.bump = {geometry.estimate(reading), geometry.estimate(reading)};
    const BumpFootLengthOutput bo = bump.update(b, 0.005);
    ankle.update(AnkleOrientationInput{b.bump, true}, 0.005);
    const ZmpEstimate z = zmp.estimate(feet);
    ZmpComInput a;
    a.measured_zmp_xy = z.zmp_in_world.head<2>();
    a.measured_zmp_valid = z.valid;
    admittance.update(a, 0.005);
    Correction c;
    c.source = "bump";
    c.foot[1].ankle_dz_m = bo.du_m[1];
    mixer.submit(c);
    Correction cf;
    cf.foot[0].ankle_dz_m = fo.ankle_dz_m[0];
    mixer.submit(force_id, cf);
    const MixOutput mixed = mixer.mix(0.005);
    JointVector target{};
    target[0] = mixed.sum.foot[0].ankle_dz_m;
    limiter.limit(target, 0.005);
  }
  EXPECT_EQ(g_allocations.load() - before, 0);
}

TEST(NoAllocation, CounterSeesAllocations) {
  const long before = g_allocations.load();
  void* p = ::operator new(sizeof(double));  // a direct call cannot be elided, unlike a new-expression
  ::operator delete(p);
  EXPECT_EQ(g_allocations.load() - before, 1);  // the probe above is not blind
}

}  // namespace
}  // namespace walk_control
