// Real-time factor of the physics alone: simulated seconds per wall-clock second, robot standing
// under position hold on flat ground (1 kHz, 12 PD joints, two sole boxes in contact).
#include <benchmark/benchmark.h>
#include <cmath>

#include <chrono>

#include "walk_sim/simulation.hpp"

namespace {

std::array<double, walk_sim::kJointCount> bent_knees() {
  std::array<double, walk_sim::kJointCount> q{};
  for (int leg = 0; leg < 2; ++leg) {
    q[leg * 6 + 2] = -0.25;
    q[leg * 6 + 3] = 0.5;
    q[leg * 6 + 4] = -0.25;
  }
  return q;
}

void BM_PhysicsStandingOneSecond(benchmark::State& state) {
  walk_sim::Simulation sim(WALK_SOURCE_ROOT "/config/robot/surena_v.urdf", walk_sim::SimConfig{});
  sim.reset(bent_knees());
  const int steps_per_second = static_cast<int>(std::lround(1.0 / sim.timestep_s()));
  double simulated_s = 0.0;
  const auto start = std::chrono::steady_clock::now();
  for (auto _ : state) {
    sim.step(steps_per_second);
    simulated_s += 1.0;
  }
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  state.counters["real_time_factor"] = simulated_s / wall_s;
}
BENCHMARK(BM_PhysicsStandingOneSecond)->Unit(benchmark::kMillisecond)->MinTime(3.0);

void BM_StepAndReadSensors(benchmark::State& state) {
  walk_sim::Simulation sim(WALK_SOURCE_ROOT "/config/robot/surena_v.urdf", walk_sim::SimConfig{});
  sim.reset(bent_knees());
  walk_sim::SensorSample sample;
  for (auto _ : state) {
    sim.step(1);
    sim.read_sensors(sample);
    benchmark::DoNotOptimize(sample);
  }
}
BENCHMARK(BM_StepAndReadSensors)->Unit(benchmark::kMicrosecond);

}  // namespace
