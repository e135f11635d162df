// NodeInput (node_input.hpp) over real DDS in one process: a sample reaches the node's logic through its
// queue, wakes the node, and a second writer of a one-writer stream is dropped and counted.
#include "walk_runtime/node_input.hpp"

#include <gtest/gtest.h>

#include <stdlib.h>

#include <chrono>
#include <thread>

namespace walk::runtime {
namespace {

// One domain per test, apart from the other DDS unit tests' domains: `ctest -j` runs the two at once, and the
// second writer of one test would be heard by the other.
constexpr int kQueueDomain = 203;
constexpr int kTwoWritersDomain = 204;

NodeOptions options_named(const char* name, int domain) {
  setenv("WALK_DOMAIN_ID", std::to_string(domain).c_str(), 1);
  NodeOptions options;
  options.name = name;
  return options;
}

// Drains `input` until `want` samples came or `timeout_s` passed; returns how many came.
template <class T>
int drain_until(NodeInput<T>& input, int want, double timeout_s = 5.0) {
  int got = 0;
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (got < want && std::chrono::steady_clock::now() < until) {
    input.drain([&](const T&) { ++got; });
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return got;
}

TEST(NodeInput, ASampleWaitsInTheQueueForTheLogic) {
  NodeRuntime node(options_named("node_input_test", kQueueDomain));
  NodeInput<msg::SensorState> sensors(node, topics::kSensorState);
  Writer<msg::SensorState> writer(node.dds(), topics::kSensorState);
  ASSERT_TRUE(writer.wait_for_readers(1, 5.0));
  msg::SensorState sample;
  sample.stamp().tick(41);
  ASSERT_TRUE(writer.write(sample));
  std::uint64_t tick = 0;
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (tick == 0 && std::chrono::steady_clock::now() < until) {
    sensors.drain([&](const msg::SensorState& s) { tick = s.stamp().tick(); });
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  EXPECT_EQ(tick, 41u);
  EXPECT_EQ(sensors.dropped(), 0u);
}

TEST(NodeInput, ASecondWriterOfAOneWriterStreamIsDroppedAndCounted) {
  NodeRuntime node(options_named("node_input_test_two", kTwoWritersDomain));
  NodeInput<msg::SensorState> sensors(node, topics::kSensorState, one_writer<msg::SensorState>());
  Participant other("node_input_test_other", kTwoWritersDomain);
  Writer<msg::SensorState> first(node.dds(), topics::kSensorState);
  Writer<msg::SensorState> second(other, topics::kSensorState);
  ASSERT_TRUE(first.wait_for_readers(1, 5.0));
  ASSERT_TRUE(second.wait_for_readers(1, 5.0));
  msg::SensorState sample;
  sample.stamp().tick(1);
  first.write(sample);
  ASSERT_EQ(drain_until(sensors, 1), 1);  // the first writer is bound to the stream
  sample.stamp().tick(2);
  second.write(sample);
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (sensors.dropped() == 0 && std::chrono::steady_clock::now() < until)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  EXPECT_EQ(sensors.dropped(), 1u);
  EXPECT_EQ(drain_until(sensors, 1, 0.5), 0);  // nothing of the second writer reached the queue
}

}  // namespace
}  // namespace walk::runtime
