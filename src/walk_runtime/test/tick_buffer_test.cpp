#include <gtest/gtest.h>

#include "walk_runtime/inbox.hpp"
#include "walk_runtime/tick_buffer.hpp"

TEST(TickBuffer, FindsByTickAndForgetsOverwrittenSlots) {
  walk::runtime::TickBuffer<int, 4> buffer;
  EXPECT_TRUE(buffer.empty());
  for (int tick = 0; tick < 6; ++tick) buffer.put(tick, tick * 10);
  EXPECT_EQ(buffer.find(0), nullptr);  // overwritten by tick 4
  ASSERT_NE(buffer.find(5), nullptr);
  EXPECT_EQ(*buffer.find(5), 50);
  EXPECT_EQ(buffer.latest_tick(), 5u);
  EXPECT_EQ(buffer.find(9), nullptr);
}

TEST(Inbox, KeepsOrderAndDropsOldestWhenFull) {
  walk::runtime::Inbox<int, 3> inbox;
  for (int i = 0; i < 5; ++i) inbox.push(i);
  std::vector<int> got;
  inbox.drain([&](int v) { got.push_back(v); });
  EXPECT_EQ(got, (std::vector<int>{2, 3, 4}));
  EXPECT_EQ(inbox.dropped(), 2u);
}
