#include <gtest/gtest.h>

#include <thread>

#include "walk_record/node/record_queue.hpp"

using namespace walk_record::node;

namespace {

QueuedMessage header(std::uint16_t channel, std::uint32_t sequence) {
  QueuedMessage m;
  m.channel_id = channel;
  m.sequence = sequence;
  m.log_time_ns = 1000 + sequence;
  m.publish_time_ns = 900 + sequence;
  return m;
}

}  // namespace

TEST(RecordQueue, HandsOverMessagesInOrderWithTheirBytes) {
  RecordQueue queue(1024);
  const std::uint8_t a[] = {1, 2, 3};
  const std::uint8_t b[] = {4, 5};
  ASSERT_TRUE(queue.push(header(1, 0), a, sizeof a));
  ASSERT_TRUE(queue.push(header(2, 1), b, sizeof b));
  RecordBatch batch;
  ASSERT_TRUE(queue.take(batch, 0.0));
  ASSERT_EQ(batch.messages.size(), 2u);
  EXPECT_EQ(batch.messages[0].channel_id, 1);
  EXPECT_EQ(batch.messages[1].log_time_ns, 1001u);
  EXPECT_EQ(batch.messages[1].publish_time_ns, 901u);
  EXPECT_EQ(std::vector<std::uint8_t>(batch.data_of(batch.messages[0]), batch.data_of(batch.messages[0]) + 3),
            (std::vector<std::uint8_t>{1, 2, 3}));
  EXPECT_EQ(std::vector<std::uint8_t>(batch.data_of(batch.messages[1]), batch.data_of(batch.messages[1]) + 2),
            (std::vector<std::uint8_t>{4, 5}));
  ASSERT_TRUE(queue.take(batch, 0.0));
  EXPECT_TRUE(batch.messages.empty());
}

TEST(RecordQueue, RefusesAndCountsWhenFullThenAcceptsAgain) {
  RecordQueue queue(10);
  const std::uint8_t bytes[6] = {};
  EXPECT_TRUE(queue.push(header(1, 0), bytes, 6));
  EXPECT_FALSE(queue.push(header(1, 1), bytes, 6));
  EXPECT_EQ(queue.refused(), 1u);
  RecordBatch batch;
  ASSERT_TRUE(queue.take(batch, 0.0));
  EXPECT_EQ(batch.messages.size(), 1u);
  EXPECT_TRUE(queue.push(header(1, 2), bytes, 6));
  EXPECT_EQ(queue.refused(), 1u);
}

TEST(RecordQueue, CloseHandsOutTheRestThenEnds) {
  RecordQueue queue(1024);
  const std::uint8_t byte = 7;
  ASSERT_TRUE(queue.push(header(1, 0), &byte, 1));
  queue.close();
  EXPECT_FALSE(queue.push(header(1, 1), &byte, 1));
  RecordBatch batch;
  ASSERT_TRUE(queue.take(batch, 1.0));
  EXPECT_EQ(batch.messages.size(), 1u);
  EXPECT_FALSE(queue.take(batch, 1.0));
}

TEST(RecordQueue, ManyProducersLoseNothing) {
  RecordQueue queue(std::size_t{1} << 24);
  constexpr int kThreads = 4, kEach = 5000;
  std::vector<std::thread> producers;
  producers.reserve(kThreads);
  for (int t = 0; t < kThreads; ++t) {
    producers.emplace_back([&queue, t] {
      for (int i = 0; i < kEach; ++i) {
        const std::uint8_t data[8] = {static_cast<std::uint8_t>(t)};
        queue.push(header(static_cast<std::uint16_t>(t + 1), static_cast<std::uint32_t>(i)), data, sizeof data);
      }
    });
  }
  std::size_t taken = 0;
  std::vector<std::uint32_t> next_sequence(kThreads + 1, 0);
  bool in_order = true;
  RecordBatch batch;
  auto consume = [&] {
    for (const auto& m : batch.messages) {
      in_order = in_order && m.sequence == next_sequence[m.channel_id]++ && batch.data_of(m)[0] == m.channel_id - 1;
    }
    taken += batch.messages.size();
  };
  while (taken < static_cast<std::size_t>(kThreads) * static_cast<std::size_t>(kEach) && queue.take(batch, 0.001))
    consume();
  for (auto& p : producers) p.join();
  queue.close();
  while (queue.take(batch, 0.0)) consume();
  EXPECT_EQ(taken, static_cast<std::size_t>(kThreads * kEach));
  EXPECT_EQ(queue.refused(), 0u);
  EXPECT_TRUE(in_order) << "each producer's messages keep their order and bytes";
}
