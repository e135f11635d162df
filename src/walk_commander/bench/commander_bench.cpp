// Cost of one commander tick (placement + both legs' IK + limiter): target under 50 us.
#include <benchmark/benchmark.h>

#include "../test/test_targets.hpp"
#include "walk_commander/joint_commander.hpp"

static void BM_CommanderTick(benchmark::State& state) {
  const auto model = walk_kinematics::RobotModel::load_urdf_file(WALK_BENCH_URDF);
  walk_commander::JointCommander commander(model, {0.0, 1.0});
  commander.reset({});
  auto target = standing_target();
  double phase = 0.0;
  for (auto _ : state) {
    phase += 0.01;
    target.com_in_world.y() = 0.03 * std::sin(phase);  // a moving target, so warm starts are realistic
    benchmark::DoNotOptimize(commander.compute(target, 0.005));
  }
}
BENCHMARK(BM_CommanderTick);
