// Real DDS in one process: typed delivery, and the latched state profile for late joiners.
#include <gtest/gtest.h>

#include <atomic>
#include <memory>
#include <mutex>
#include <vector>

#include "walk_runtime/dds_io.hpp"

using namespace walk::runtime;

namespace {

template <class Pred>
bool eventually(const Pred& pred) {
  return poll_until(pred, 5.0);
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

// Writers::kOnePerInstance through real DDS: the writer handles in the samples and in the match status
// are the ones the binding compares (domain 57, the limits test's).
TEST(DdsIo, OneWriterPerInstanceDropsASecondWriterUntilTheFirstIsGone) {
  Participant participant("dds_io_test_binding", 57);
  std::mutex mutex;
  std::vector<unsigned long long> ticks;
  Reader<walk::msg::JointCommand> reader(
      participant, "test/limits_joint_command", QosProfile::kControlLoop,
      [&](const walk::msg::JointCommand& m) {
        std::lock_guard<std::mutex> lock(mutex);
        ticks.push_back(m.stamp().tick());
      },
      {}, History::kWithHistory, Writers::kOnePerInstance);
  const auto received = [&] {
    std::lock_guard<std::mutex> lock(mutex);
    return ticks.size();
  };
  walk::msg::JointCommand command;
  auto first = std::make_unique<Writer<walk::msg::JointCommand>>(participant, "test/limits_joint_command",
                                                                 QosProfile::kControlLoop);
  Writer<walk::msg::JointCommand> second(participant, "test/limits_joint_command", QosProfile::kControlLoop);
  ASSERT_TRUE(first->wait_for_readers(1, 5.0) && second.wait_for_readers(1, 5.0));
  command.stamp().tick(1);
  first->write(command);
  ASSERT_TRUE(eventually([&] { return received() == 1; }));
  command.stamp().tick(2);
  for (int i = 0; i < 3; ++i) second.write(command);
  command.stamp().tick(3);
  first->write(command);
  ASSERT_TRUE(eventually([&] { return received() == 2; }));
  EXPECT_TRUE(eventually([&] { return reader.dropped_samples() == 3; })) << reader.dropped_samples();
  first.reset();  // unmatched: the stream is free for the next writer
  ASSERT_TRUE(eventually([&] { return reader.matched() == 1; }));
  command.stamp().tick(4);
  second.write(command);
  ASSERT_TRUE(eventually([&] { return received() == 3; }));
  std::lock_guard<std::mutex> lock(mutex);
  EXPECT_EQ(ticks, (std::vector<unsigned long long>{1, 3, 4}));
}
