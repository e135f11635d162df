// Real DDS in one process: typed delivery, and the latched state profile for late joiners.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>

#include "walk_runtime/dds_io.hpp"

using namespace walk::runtime;

namespace {

template <class Pred>
bool eventually(Pred pred, double timeout_s = 5.0) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (!pred()) {
    if (std::chrono::steady_clock::now() > until) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

}  // namespace

TEST(DdsIo, ControlLoopSampleArrivesIntact) {
  Participant participant("dds_io_test", 201);
  std::atomic<unsigned long long> got_tick{0};
  std::atomic<double> got_q{0.0};
  Reader<walk::msg::JointCommand> reader(participant, "test/joint_command", QosProfile::kControlLoop,
                                         [&](const walk::msg::JointCommand& m) {
                                           got_q = m.position()[11];
                                           got_tick = m.stamp().tick();
                                         });
  Writer<walk::msg::JointCommand> writer(participant, "test/joint_command", QosProfile::kControlLoop);
  ASSERT_TRUE(writer.wait_for_readers(1, 5.0));
  walk::msg::JointCommand command;
  command.stamp().tick(7);
  command.position()[11] = -0.25;
  ASSERT_TRUE(writer.write(command));
  ASSERT_TRUE(eventually([&] { return got_tick.load() == 7; }));
  EXPECT_DOUBLE_EQ(got_q.load(), -0.25);
}

TEST(DdsIo, LateJoinerGetsLatchedStatePerKey) {
  Participant participant("dds_io_test_state", 202);
  Writer<walk::msg::NodeStatus> writer(participant, "test/status", QosProfile::kState);
  for (const char* name : {"a", "b"}) {
    walk::msg::NodeStatus status;
    status.name(name);
    status.last_tick(name[0] == 'a' ? 1 : 2);
    writer.write(status);
  }
  std::atomic<int> seen{0};
  Reader<walk::msg::NodeStatus> reader(participant, "test/status", QosProfile::kState,
                                       [&](const walk::msg::NodeStatus&) { ++seen; });
  EXPECT_TRUE(eventually([&] { return seen.load() == 2; })) << "seen " << seen.load();
}
