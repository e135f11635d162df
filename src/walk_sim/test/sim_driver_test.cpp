// The tick protocol without processes: walk_runtime's TickDriver over the MuJoCo back-end on a real
// Simulation, a recording sink, a fake clock.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "mujoco_backend.hpp"
#include "node_test_support.hpp"

namespace walk_sim::node {
namespace {

using walk::runtime::TickDriver;
using walk::runtime::TickSink;
using Clock = walk::runtime::DriverClock;

struct RecordingSink : TickSink {
  std::vector<walk::msg::SensorState> sensors;
  std::vector<walk::msg::GroundTruth> truths;
  int republished = 0, rejected_count = 0, dropped_count = 0, late_count = 0, holds = 0, diverged_count = 0;
  void publish(const walk::msg::SensorState& s, const walk::msg::GroundTruth& t) override {
    sensors.push_back(s);
    truths.push_back(t);
  }
  void republish(const walk::msg::SensorState& s) override {
    ++republished;
    EXPECT_TRUE(s == sensors.back()) << "a re-publish is the same sample";
  }
  void rejected(const char*) override { ++rejected_count; }
  void dropped(const char*) override { ++dropped_count; }
  void late() override { ++late_count; }
  void holding_measured() override { ++holds; }
  void failed(std::uint64_t, const std::string&) override { ++diverged_count; }
};

class Driver : public ::testing::Test {
 protected:
  void make(Timing timing, double max_sim_time_s = 0.0) {
    config = test::repo_sim_config();
    config.driver.ticks.timing = timing;
    config.driver.ticks.max_time_s = max_sim_time_s;
    model =
        std::make_unique<walk_kinematics::RobotModel>(walk_kinematics::RobotModel::load_urdf_file(config.urdf_path));
    pose = standing_pose(config.stance, *model);
    sim = std::make_unique<Simulation>(config.urdf_path, config.sim);
    backend = std::make_unique<MujocoBackend>(config, *sim, pose, Vec3{0, 0, -0.055}, "sim");
    driver = std::make_unique<TickDriver>(config.driver.ticks, *backend, joint_ranges(*model), sink);
    driver->start(now);
  }
  walk::msg::JointCommand command(std::uint64_t tick) const {
    walk::msg::JointCommand c;
    c.stamp().tick(tick);
    c.position(pose);
    return c;
  }
  /// Lockstep: answer the current tick with the hold pose, n times.
  void answer(int n) {
    for (int i = 0; i < n; ++i) {
      driver->on_command(command(driver->tick()));
      driver->update(now, true);
    }
  }
  double pelvis_z() const { return sink.truths.back().base_pose().position().z(); }

  SimNodeConfig config;
  std::unique_ptr<walk_kinematics::RobotModel> model;
  JointArray pose{};
  std::unique_ptr<Simulation> sim;
  RecordingSink sink;
  std::unique_ptr<MujocoBackend> backend;
  std::unique_ptr<TickDriver> driver;
  Clock::time_point now = Clock::time_point{} + std::chrono::hours(1);
};

TEST_F(Driver, LockstepPublishesTickZeroThenStepsOnlyOnTheMatchingCommand) {
  make(Timing::kLockstep);
  ASSERT_EQ(sink.sensors.size(), 1u);
  EXPECT_EQ(sink.sensors[0].stamp().tick(), 0u);
  EXPECT_EQ(sink.sensors[0].stamp().time_s(), 0.0);
  EXPECT_EQ(sink.truths[0].stamp().tick(), 0u);

  driver->update(now, true);
  EXPECT_EQ(driver->tick(), 0u) << "no command, no step";
  now += std::chrono::duration_cast<Clock::duration>(
             std::chrono::duration<double>(config.driver.ticks.republish_period_s)) +
         std::chrono::milliseconds(1);
  driver->update(now, true);
  EXPECT_EQ(sink.republished, 1) << "re-published after republish_period_s";

  driver->on_command(command(3));  // from the future: dropped
  EXPECT_EQ(sink.dropped_count, 1);
  driver->update(now, true);
  EXPECT_EQ(driver->tick(), 0u);

  answer(1);
  ASSERT_EQ(sink.sensors.size(), 2u);
  EXPECT_EQ(sink.sensors[1].stamp().tick(), 1u);
  EXPECT_EQ(sink.sensors[1].stamp().time_s(), 1.0 / 200.0);
  EXPECT_NEAR(sim->time_s(), 0.005, 1e-12) << "5 physics steps per 200 Hz tick";

  driver->on_command(command(0));  // a resend of the answer to tick 0: ignored, not counted
  driver->update(now, true);
  EXPECT_EQ(driver->tick(), 1u);
  EXPECT_EQ(sink.dropped_count, 1);
  EXPECT_EQ(sink.rejected_count, 0);
}

TEST_F(Driver, OnlyTheFirstCommandOfATickIsApplied) {
  make(Timing::kLockstep);
  answer(10);
  const auto first = command(driver->tick());
  auto other = first;
  other.position()[9] = model->joint_limits(9).upper_rad + 0.1;  // would be rejected if it were applied
  driver->on_command(first);
  driver->on_command(first);  // a re-send: the same command, not counted
  driver->on_command(other);
  driver->update(now, true);
  EXPECT_EQ(sink.dropped_count, 1);
  EXPECT_EQ(sink.rejected_count, 0) << "the second command never reached validation, nor a joint";
  EXPECT_EQ(driver->tick(), 11u) << "one command, one step";
}

TEST_F(Driver, LockstepWaitsForTheRecorderWithoutRePublishing) {
  make(Timing::kLockstep);
  driver->on_command(command(0));
  for (int i = 0; i < 3; ++i) {
    now += std::chrono::seconds(5);
    driver->update(now, true, /*may_step=*/false);
  }
  EXPECT_EQ(driver->tick(), 0u) << "the command waits while the recorder is behind";
  EXPECT_EQ(sink.republished, 0) << "the stack has answered: nothing to re-send";
  driver->update(now, true, true);
  EXPECT_EQ(driver->tick(), 1u) << "the waiting command is applied once the recorder caught up";
}

TEST_F(Driver, LockstepRejectsNanAndOutOfRangeCommandsAndKeepsStanding) {
  make(Timing::kLockstep);
  answer(100);
  const double z_before = pelvis_z();
  auto bad = command(driver->tick());
  bad.position()[3] = std::numeric_limits<double>::quiet_NaN();
  driver->on_command(bad);
  driver->update(now, true);
  bad = command(driver->tick());
  bad.position()[9] = model->joint_limits(9).upper_rad + 0.1;
  driver->on_command(bad);
  driver->update(now, true);
  bad = command(driver->tick());
  bad.position()[0] = std::numeric_limits<double>::infinity();
  driver->on_command(bad);
  driver->update(now, true);
  EXPECT_EQ(sink.rejected_count, 3);
  EXPECT_EQ(driver->tick(), 103u) << "a refused command still answers its tick";
  answer(200);
  EXPECT_NEAR(pelvis_z(), z_before, 0.002) << "previous targets held: still standing";
  for (double q : sink.sensors.back().joint_position()) EXPECT_TRUE(std::isfinite(q));
}

TEST_F(Driver, InactivePausesLockstepAndKeepsRepublishing) {
  make(Timing::kLockstep);
  answer(10);
  driver->on_command(command(driver->tick()));
  const auto period = std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(config.driver.ticks.republish_period_s));
  for (int i = 0; i < 5; ++i) {
    now += period + std::chrono::milliseconds(1);
    driver->update(now, false);
  }
  EXPECT_EQ(driver->tick(), 10u) << "paused";
  EXPECT_EQ(sink.republished, 5);
  driver->update(now, true);
  EXPECT_EQ(driver->tick(), 11u) << "the command that arrived while paused is used on resume";
}

TEST_F(Driver, StopsAtMaxSimTime) {
  make(Timing::kLockstep, 0.1);
  answer(19);
  EXPECT_FALSE(driver->finished());
  answer(1);
  EXPECT_TRUE(driver->finished());
  EXPECT_EQ(sink.sensors.back().stamp().tick(), 20u);
  answer(5);
  EXPECT_EQ(driver->tick(), 20u) << "no ticks after the end";
}

TEST_F(Driver, LockstepRunsAreBitIdentical) {
  std::vector<walk::msg::SensorState> first;
  for (int run = 0; run < 2; ++run) {
    sink = RecordingSink{};
    make(Timing::kLockstep);
    answer(300);
    if (run == 0) first = sink.sensors;
  }
  ASSERT_EQ(first.size(), sink.sensors.size());
  for (std::size_t i = 0; i < first.size(); ++i) ASSERT_TRUE(first[i] == sink.sensors[i]) << "tick " << i;
  EXPECT_NE(first[10].joint_position()[3], first[11].joint_position()[3]) << "noise is on: the test can fail";
}

TEST_F(Driver, RealtimePacesByTheClockAndHoldsWhenTheCommanderIsSilent) {
  make(Timing::kRealtime);
  const auto period = std::chrono::microseconds(5000);
  driver->update(now + period / 2, true);
  EXPECT_EQ(driver->tick(), 0u) << "not yet time";
  for (int i = 0; i < 10; ++i) {  // without any command the initial pose is held, no hold event
    now += period;
    driver->update(now, true);
  }
  EXPECT_EQ(driver->tick(), 10u);
  EXPECT_EQ(sink.holds, 0);

  driver->on_command(command(driver->tick()));
  now += period;
  driver->update(now, true);
  EXPECT_EQ(driver->tick(), 11u);
  driver->on_command(command(driver->tick() - 1));  // k-1: still accepted
  EXPECT_EQ(sink.late_count, 0);
  driver->on_command(command(driver->tick() - 5));  // older than k-1: late
  EXPECT_EQ(sink.late_count, 1);
  for (int i = 0; i < config.driver.ticks.hold_after_missed_ticks + 10; ++i) {
    now += period;
    driver->update(now, true);
  }
  EXPECT_EQ(sink.holds, 1) << "held the measured position once";

  now += std::chrono::seconds(1);  // far behind: re-anchor instead of a burst, counted
  const std::uint64_t before = driver->tick();
  driver->update(now, true);
  EXPECT_LE(driver->tick() - before, 5u);
  EXPECT_EQ(sink.late_count, 2);
}

TEST_F(Driver, RealtimeDoesNotAdvanceWhileInactive) {
  make(Timing::kRealtime);
  const auto period = std::chrono::microseconds(5000);
  for (int i = 0; i < 20; ++i) {
    now += period;
    driver->update(now, false);
  }
  EXPECT_EQ(driver->tick(), 0u);
  now += period;
  driver->update(now, true);  // resumes: re-anchors the clock first
  now += period;
  driver->update(now, true);
  EXPECT_EQ(driver->tick(), 1u);
}

}  // namespace
}  // namespace walk_sim::node
