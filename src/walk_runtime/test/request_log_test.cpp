#include "walk_runtime/request_log.hpp"

#include <gtest/gtest.h>

using walk::runtime::RequestLog;

TEST(RequestLog, RemembersTheReplyToEachClientsRequest) {
  RequestLog log;
  EXPECT_EQ(log.find("walkctl_1", 7), nullptr);
  log.remember("walkctl_1", 7, true, "stopping bump_layer");
  const auto* seen = log.find("walkctl_1", 7);
  ASSERT_NE(seen, nullptr);
  EXPECT_TRUE(seen->ok);
  EXPECT_EQ(seen->message, "stopping bump_layer");
  EXPECT_EQ(log.find("walkctl_2", 7), nullptr) << "ids are per client";
  EXPECT_EQ(log.find("walkctl_1", 8), nullptr);
}

TEST(RequestLog, ForgetsTheOldestBeyondItsCapacity) {
  RequestLog log;
  for (std::uint64_t id = 0; id < RequestLog::kCapacity + 1; ++id) log.remember("c", id, true, "");
  EXPECT_EQ(log.find("c", 0), nullptr);
  EXPECT_NE(log.find("c", 1), nullptr);
  EXPECT_NE(log.find("c", RequestLog::kCapacity), nullptr);
}
