// sample() and the walk commands must not touch the heap (they run in the control loop).
#include <atomic>
#include <cstdlib>
#include <new>

#include <chrono>

#include <gtest/gtest.h>

#include "surena_gait.hpp"
#include "walk_planner/walking_pattern.hpp"

namespace {
std::atomic<long> g_allocations{0};
std::atomic<bool> g_counting{false};
}  // namespace

void* operator new(std::size_t size) {
  if (g_counting.load()) {
    ++g_allocations;
  }
  if (void* p = std::malloc(size == 0 ? 1 : size)) {
    return p;
  }
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace walk_planner {
namespace {

/// Counts heap allocations made by `body`.
template <typename Body>
long allocations_during(Body&& body) {
  g_allocations = 0;
  g_counting = true;
  body();
  g_counting = false;
  return g_allocations.load();
}

TEST(SampleAllocation, SampleAndCommandsDoNotAllocate) {
  WalkingPattern pattern{test::surena_gait()};
  double checksum = 0.0;
  EXPECT_EQ(allocations_during([&] {
              pattern.start(0.0);
              for (double t = 0.0; t < 15.0; t += 0.001) {
                checksum += pattern.sample(t).com_position.x();
              }
              pattern.set_step_length(pattern.timeline().single_support_begin_s(2) + 0.1, 0.2);
              pattern.stop(pattern.timeline().single_support_begin_s(4) + 0.1);
            }),
            0);
  EXPECT_GT(checksum, 0.0);
}

TEST(SampleAllocation, SampleIsFarBelowTheTickBudget) {
  // The budget is 50 us per tick; allow it as an upper bound on the mean even on a loaded machine.
#if !defined(NDEBUG) || defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "timing is only meaningful in an optimised, uninstrumented build";
#endif
  WalkingPattern pattern{test::surena_gait()};
  pattern.start(0.0);
  const int samples = 20000;
  double checksum = 0.0;
  const auto begin = std::chrono::steady_clock::now();
  for (int i = 0; i < samples; ++i) {
    checksum += pattern.sample(1e-3 * i).zmp_xy.x();
  }
  const double mean_us =
      std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - begin).count() / samples;
  EXPECT_LT(mean_us, 50.0);
  EXPECT_GT(checksum, 0.0);
}

}  // namespace
}  // namespace walk_planner
