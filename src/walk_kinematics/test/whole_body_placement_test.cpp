#include "walk_kinematics/whole_body_placement.hpp"

#include "test_support.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <vector>

// Counts heap allocations while g_counting is set, to prove solve() allocates nothing.
namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t size) {
  if (g_counting) {
    ++g_allocations;
  }
  if (void* p = std::malloc(size == 0 ? 1 : size)) {
    return p;
  }
  throw std::bad_alloc();
}
void* operator new(std::size_t size, std::align_val_t align) {
  if (g_counting) {
    ++g_allocations;
  }
  const std::size_t alignment = static_cast<std::size_t>(align);
  if (void* p = std::aligned_alloc(alignment, (size + alignment - 1) / alignment * alignment)) {
    return p;
  }
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }

namespace walk_kinematics {
namespace {

using test::surena_model;

constexpr double kComTolM = 1e-6;

/// Double support on flat ground: ankles 0.055 m above z = 0, CoM between the feet.
PlacementInput standing_input(double com_height_m) {
  PlacementInput input;
  input.com_in_world << 0.0, 0.0, com_height_m;
  input.right_ankle_in_world.translation() << 0.0, -0.0975, 0.055;
  input.left_ankle_in_world.translation() << 0.0, 0.0975, 0.055;
  return input;
}

/// Double support of a 0.25 m step: left foot ahead and turned, pelvis yawed, CoM between the feet.
/// (The hip pitch range, -30.5 deg of flexion, leaves only a narrow CoM window for such a step.)
PlacementInput walking_input() {
  PlacementInput input;
  input.com_in_world << 0.125, 0.02, 0.605;
  input.right_ankle_in_world.translation() << 0.0, -0.0975, 0.055;
  input.left_ankle_in_world.translation() << 0.25, 0.0975, 0.055;
  input.left_ankle_in_world.linear() = Eigen::AngleAxisd(0.08, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  input.pelvis_rotation_in_world = Eigen::AngleAxisd(0.04, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return input;
}

/// CoM error recomputed with an independent ForwardKinematics from the solver's own output.
double independent_com_error(const PlacementInput& input, const PlacementOutput& output) {
  ForwardKinematics fk(surena_model());
  fk.update(output.world_T_pelvis, output.q);
  return (fk.com_in_world() - input.com_in_world).norm();
}

TEST(WholeBodyPlacement, StandingConvergesAndPelvisIsAboveTheCom) {
  WholeBodyPlacement placement(surena_model());
  const PlacementInput input = standing_input(0.60);
  const PlacementOutput output = placement.solve(input);
  ASSERT_EQ(output.status, PlacementStatus::kOk);
  EXPECT_LT(independent_com_error(input, output), kComTolM);
  EXPECT_LT(output.com_error_m, kComTolM);
  // Legs hold ~70 % of the mass below the pelvis: the pelvis sits well above the CoM.
  EXPECT_GT(output.world_T_pelvis.translation().z() - input.com_in_world.z(), 0.05);
  EXPECT_TRUE(output.world_T_pelvis.linear().isIdentity(1e-12));
}

TEST(WholeBodyPlacement, WalkingStanceConvergesWithFeetWhereAsked) {
  WholeBodyPlacement placement(surena_model());
  const PlacementInput input = walking_input();
  const PlacementOutput output = placement.solve(input);
  ASSERT_EQ(output.status, PlacementStatus::kOk);
  EXPECT_LT(independent_com_error(input, output), kComTolM);
  ForwardKinematics fk(surena_model());
  fk.update(output.world_T_pelvis, output.q);
  EXPECT_TRUE(fk.world_pose(surena_model().foot_frame(Foot::kLeft)).isApprox(input.left_ankle_in_world, 1e-9));
  EXPECT_TRUE(fk.world_pose(surena_model().foot_frame(Foot::kRight)).isApprox(input.right_ankle_in_world, 1e-9));
  EXPECT_LE(output.iterations, 10);
}

TEST(WholeBodyPlacement, SoftReachKeepsAStretchedLegBentAndOnlyThatLegShort) {
  // The rear foot far behind a high CoM: beyond full reach for exact targets.
  PlacementInput input = walking_input();
  input.com_in_world << 0.20, 0.0, 0.625;
  input.right_ankle_in_world.translation() << 0.0, -0.0975, 0.055;
  WholeBodyPlacement exact(surena_model());
  const PlacementOutput stretched = exact.solve(input);
  ASSERT_EQ(stretched.right_leg.status, LegIkStatus::kUnreachable);

  WholeBodyPlacement soft(surena_model(), {1e-9, 20, 0.004});
  const PlacementOutput output = soft.solve(input);
  ASSERT_EQ(output.status, PlacementStatus::kOk);
  EXPECT_LT(independent_com_error(input, output), kComTolM);
  EXPECT_GT(output.reach_shortened_m[0], 0.0);
  EXPECT_LT(output.reach_shortened_m[0], 0.05);
  EXPECT_EQ(output.reach_shortened_m[1], 0.0);
  EXPECT_GT(output.q(first_joint_of(Foot::kRight) + 3), 0.1);  // the knee stays bent
  ForwardKinematics fk(surena_model());
  fk.update(output.world_T_pelvis, output.q);
  EXPECT_TRUE(fk.world_pose(surena_model().foot_frame(Foot::kLeft)).isApprox(input.left_ankle_in_world, 1e-9));
}

TEST(WholeBodyPlacement, ConvergesOverASweepOfComPositions) {
  WholeBodyPlacement placement(surena_model());
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> x(0.10, 0.18), y(-0.05, 0.05), z(0.60, 0.61);
  for (int sample = 0; sample < 200; ++sample) {
    PlacementInput input = walking_input();
    input.com_in_world << x(rng), y(rng), z(rng);
    const PlacementOutput output = placement.solve(input);
    ASSERT_EQ(output.status, PlacementStatus::kOk) << "sample " << sample << ": " << input.com_in_world.transpose();
    EXPECT_LT(independent_com_error(input, output), kComTolM);
  }
}

TEST(WholeBodyPlacement, WarmStartSolvesARepeatedInputImmediately) {
  WholeBodyPlacement placement(surena_model());
  const PlacementInput input = walking_input();
  ASSERT_EQ(placement.solve(input).status, PlacementStatus::kOk);
  const PlacementOutput again = placement.solve(input);
  ASSERT_EQ(again.status, PlacementStatus::kOk);
  EXPECT_LE(again.iterations, 1);
}

TEST(WholeBodyPlacement, ComTooHighReportsTheFailingLegs) {
  WholeBodyPlacement placement(surena_model());
  const PlacementOutput output = placement.solve(standing_input(0.75));
  EXPECT_EQ(output.status, PlacementStatus::kLegIkFailed);
  EXPECT_EQ(output.right_leg.status, LegIkStatus::kUnreachable);
  EXPECT_EQ(output.left_leg.status, LegIkStatus::kUnreachable);
}

TEST(WholeBodyPlacement, SolveDoesNotAllocate) {
  WholeBodyPlacement placement(surena_model());
  const PlacementInput input = walking_input();
  PlacementOutput output;
  g_allocations = 0;
  g_counting = true;
  output = placement.solve(input);
  placement.reset();
  output = placement.solve(standing_input(0.60));
  g_counting = false;
  EXPECT_EQ(g_allocations.load(), 0);
  EXPECT_EQ(output.status, PlacementStatus::kOk);

  // Control: the counter does see an allocation.
  g_counting = true;
  const auto* probe = new std::vector<double>(8);
  g_counting = false;
  EXPECT_GE(g_allocations.load(), 1);
  delete probe;
}

}  // namespace
}  // namespace walk_kinematics
