// Per-call cost of the kinematics used every control tick (200 Hz): both legs' IK, FK + CoM, placement.
#include "walk_kinematics/forward_kinematics.hpp"
#include "walk_kinematics/leg_ik.hpp"
#include "walk_kinematics/whole_body_placement.hpp"

#include <benchmark/benchmark.h>

namespace {

using namespace walk_kinematics;

const RobotModel& model() {
  static const RobotModel loaded = RobotModel::load_urdf_file(WALK_SOURCE_ROOT "/config/robot/surena_v.urdf");
  return loaded;
}

/// A mid-stance configuration: knees bent, some yaw/roll so no branch is trivial.
JointVector standing_pose() {
  JointVector q;
  q << 0.05, -0.08, -0.45, 0.9, -0.42, 0.07, -0.03, 0.06, -0.40, 0.8, -0.38, -0.05;
  return q;
}

void BM_LegIkBothLegs(benchmark::State& state) {
  const LegIk ik(model());
  const JointVector q = standing_pose();
  const Eigen::Isometry3d right = ankle_in_pelvis(model().leg_chain(Foot::kRight), q.head<6>());
  const Eigen::Isometry3d left = ankle_in_pelvis(model().leg_chain(Foot::kLeft), q.tail<6>());
  for (auto _ : state) {
    benchmark::DoNotOptimize(ik.solve(Foot::kRight, right));
    benchmark::DoNotOptimize(ik.solve(Foot::kLeft, left));
  }
}
BENCHMARK(BM_LegIkBothLegs)->Unit(benchmark::kMicrosecond);

void BM_ForwardKinematicsAndCom(benchmark::State& state) {
  ForwardKinematics fk(model());
  const JointVector q = standing_pose();
  Eigen::Isometry3d pelvis = Eigen::Isometry3d::Identity();
  pelvis.translation() << 0.1, 0.02, 0.70;
  for (auto _ : state) {
    fk.update(pelvis, q);
    benchmark::DoNotOptimize(fk.com_in_world());
  }
}
BENCHMARK(BM_ForwardKinematicsAndCom)->Unit(benchmark::kMicrosecond);

PlacementInput walking_input() {
  PlacementInput input;
  input.com_in_world << 0.08, 0.03, 0.68;
  input.right_ankle_in_world.translation() << 0.0, -0.0975, 0.055;
  input.left_ankle_in_world.translation() << 0.20, 0.0975, 0.075;
  return input;
}

void BM_WholeBodyPlacementCold(benchmark::State& state) {
  WholeBodyPlacement placement(model());
  const PlacementInput input = walking_input();
  for (auto _ : state) {
    placement.reset();
    benchmark::DoNotOptimize(placement.solve(input));
  }
}
BENCHMARK(BM_WholeBodyPlacementCold)->Unit(benchmark::kMicrosecond);

void BM_WholeBodyPlacementWarm(benchmark::State& state) {
  // Successive ticks: the CoM moves 1 mm per call, the warm start is the previous solution's offset.
  WholeBodyPlacement placement(model());
  PlacementInput input = walking_input();
  double dx = 0.001;
  for (auto _ : state) {
    input.com_in_world.x() += dx;
    if (input.com_in_world.x() > 0.12 || input.com_in_world.x() < 0.04) {
      dx = -dx;
    }
    benchmark::DoNotOptimize(placement.solve(input));
  }
}
BENCHMARK(BM_WholeBodyPlacementWarm)->Unit(benchmark::kMicrosecond);

}  // namespace
