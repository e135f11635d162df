// The lockstep start and the recorder's back-pressure, without processes.
#include "walk_runtime/lockstep_gate.hpp"

#include <gtest/gtest.h>

namespace walk::runtime {
namespace {

using Clock = LockstepGate::Clock;
const Clock::time_point kT0 = Clock::time_point{} + std::chrono::hours(1);

walk::msg::LauncherStatus table(const char* name) {
  walk::msg::LauncherStatus status;
  walk::msg::ProcessInfo info;
  info.name(name);
  info.running(true);
  status.processes().push_back(info);
  return status;
}

TEST(LockstepGate, TickZeroWaitsForTheRollCall) {
  LockstepGate gate("sim", {}, kT0);
  gate.roll().on_launcher(table("planner"));
  std::string why;
  EXPECT_FALSE(gate.may_start(kT0 + std::chrono::seconds(10), 0, why));
  EXPECT_EQ(why, "planner (no configured status)");
  walk::msg::NodeStatus planner;
  planner.name("planner");
  planner.state(walk::msg::NodeState::STATE_ACTIVE);
  gate.roll().on_status(planner);
  EXPECT_TRUE(gate.may_start(kT0 + std::chrono::seconds(10), 0, why));
  EXPECT_EQ(why, "");
}

TEST(LockstepGate, StartsAnywayWithoutALauncherOrAfterTheTimeout) {
  LockstepGate gate("sim", {60.0, 3.0, 8}, kT0);
  std::string why;
  EXPECT_FALSE(gate.may_start(kT0 + std::chrono::seconds(2), 0, why));
  EXPECT_TRUE(gate.may_start(kT0 + std::chrono::seconds(4), 0, why));
  EXPECT_NE(why.find("not started by walk_launch"), std::string::npos);

  LockstepGate launched("sim", {60.0, 3.0, 8}, kT0);
  launched.roll().on_launcher(table("planner"));
  EXPECT_FALSE(launched.may_start(kT0 + std::chrono::seconds(59), 0, why));
  EXPECT_TRUE(launched.may_start(kT0 + std::chrono::seconds(61), 0, why));
  EXPECT_NE(why.find("timed out, still missing: planner"), std::string::npos);
}

TEST(LockstepGate, StaysWithinTheWindowOfAnAliveRecorder) {
  LockstepGate gate("sim", {60.0, 3.0, 8}, kT0);
  EXPECT_TRUE(gate.may_step(100, 0)) << "no recorder: never wait";
  EXPECT_TRUE(gate.may_step(7, 1)) << "the first ticks go before the first report";
  EXPECT_FALSE(gate.may_step(8, 1));
  gate.on_progress(5);
  EXPECT_TRUE(gate.may_step(13, 1));
  EXPECT_FALSE(gate.may_step(14, 1));
  gate.on_progress(3);  // a late, older report does not move it back
  EXPECT_TRUE(gate.may_step(13, 1));
  EXPECT_FALSE(gate.recorded(6, 1));
  EXPECT_TRUE(gate.recorded(5, 1));
  EXPECT_TRUE(gate.recorded(1000, 0));
}

}  // namespace
}  // namespace walk::runtime
