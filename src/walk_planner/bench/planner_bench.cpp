// Cost of the planner's per-tick sample() and of a replan (walk command).
#include <benchmark/benchmark.h>

#include "walk_kinematics/project_robot.hpp"
#include "walk_planner/walking_pattern.hpp"

namespace {

using walk_planner::GaitConfig;
using walk_planner::WalkingPattern;

/// The default gait on the project's robot.
GaitConfig surena_gait() { return walk_planner::with_robot(GaitConfig{}, walk_kinematics::project_robot()); }

/// sample() swept over the whole walk at 1 kHz, one sample per benchmark iteration.
void BM_SampleAt1kHz(benchmark::State& state) {
  GaitConfig config = surena_gait();
  WalkingPattern pattern(config);
  pattern.start(0.0);
  const double end_s = pattern.dcm_planner().motion_end_s() + 1.0;
  double t_s = 0.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(pattern.sample(t_s));
    t_s += 0.001;
    if (t_s > end_s) {
      t_s = 0.0;
    }
  }
}
BENCHMARK(BM_SampleAt1kHz);

/// set_step_length in the middle of the walk: footstep regeneration + DCM replan of the remaining steps.
void BM_ReplanStepLength(benchmark::State& state) {
  GaitConfig config = surena_gait();
  config.num_steps = static_cast<int>(state.range(0));
  WalkingPattern pattern(config);
  pattern.start(0.0);
  const double now_s = pattern.timeline().single_support_begin_s(1) + 0.1;
  double length_m = 0.2;
  for (auto _ : state) {
    benchmark::DoNotOptimize(pattern.set_step_length(now_s, length_m));
    length_m = length_m == 0.2 ? 0.25 : 0.2;
  }
}
BENCHMARK(BM_ReplanStepLength)->Arg(10)->Arg(100);

/// start(): the full plan of a fresh walk.
void BM_PlanWholeWalk(benchmark::State& state) {
  GaitConfig config = surena_gait();
  config.num_steps = static_cast<int>(state.range(0));
  for (auto _ : state) {
    state.PauseTiming();
    WalkingPattern pattern(config);
    state.ResumeTiming();
    benchmark::DoNotOptimize(pattern.start(0.0));
  }
}
BENCHMARK(BM_PlanWholeWalk)->Arg(10)->Arg(100);

}  // namespace
