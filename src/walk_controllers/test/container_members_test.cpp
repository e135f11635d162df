// The container's nodes are started and stopped one at a time (walkctl start/stop NODE), as a ROS 2
// component container loads and unloads its components; no DDS: each member runs a bare EventLoop.
#include "walk_controllers/container_members.hpp"

#include <gtest/gtest.h>

#include <array>
#include <atomic>
#include <chrono>
#include <thread>

namespace walk_controllers {
namespace {

bool eventually(const std::function<bool()>& condition) {
  for (int i = 0; i < 500; ++i) {
    if (condition()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return condition();
}

// Each run of member i counts itself and waits for its stop; its exit code is codes[i].
struct Nodes {
  std::array<std::atomic<int>, 3> runs{};
  std::array<int, 3> codes{0, 0, 0};
  std::array<std::atomic<bool>, 3> end_by_itself{};
  ContainerMembers::Runner runner() {
    return [this](std::size_t i, walk::runtime::LoopStopper& stopper) {
      walk::runtime::EventLoop loop;
      stopper.attach(loop);
      ++runs[i];
      while (!end_by_itself[i] && loop.wait(0.005)) {
      }
      stopper.detach();
      return codes[i];
    };
  }
};

TEST(ContainerMembers, OneNodeStopsAndStartsAgainWhileTheOthersRun) {
  Nodes nodes;
  ContainerMembers members({"force_layer", "bump_layer", "zmp_admittance"}, nodes.runner());
  members.start_all();
  ASSERT_TRUE(eventually([&] { return nodes.runs[0] == 1 && nodes.runs[1] == 1 && nodes.runs[2] == 1; }));
  EXPECT_EQ(members.stop("bump_layer"), "");
  EXPECT_TRUE(eventually([&] { return !members.running("bump_layer"); }));
  EXPECT_TRUE(members.running("force_layer"));
  EXPECT_TRUE(members.running("zmp_admittance"));
  EXPECT_FALSE(members.finished());  // a node stopped on request can be started again: the container stays
  EXPECT_EQ(members.stop("bump_layer"), "bump_layer is not running");
  EXPECT_EQ(members.start("bump_layer"), "");
  EXPECT_TRUE(eventually([&] { return nodes.runs[1] == 2; }));
  EXPECT_TRUE(members.running("bump_layer"));
  EXPECT_EQ(members.start("bump_layer"), "bump_layer is running");
  EXPECT_EQ(members.start("commander"), "no node commander in this container");
  EXPECT_EQ(members.stop("commander"), "no node commander in this container");
  EXPECT_EQ(nodes.runs[0], 1);  // the others were never restarted
  members.stop_all_and_wait();
  EXPECT_EQ(members.exit_code(), 0);
}

TEST(ContainerMembers, FinishedWhenEveryNodeEndedByItselfWithTheWorstExitCode) {
  Nodes nodes;
  nodes.codes = {1, 2, 0};
  ContainerMembers members({"a", "b", "c"}, nodes.runner());
  members.start_all();
  ASSERT_TRUE(eventually([&] { return nodes.runs[0] == 1 && nodes.runs[1] == 1 && nodes.runs[2] == 1; }));
  nodes.end_by_itself[0] = true;
  nodes.end_by_itself[1] = true;
  EXPECT_TRUE(eventually([&] { return !members.running("a") && !members.running("b"); }));
  EXPECT_FALSE(members.finished());  // c still runs
  nodes.end_by_itself[2] = true;
  EXPECT_TRUE(eventually([&] { return members.finished(); }));
  EXPECT_EQ(members.exit_code(), 2);  // a refused configuration wins over a failure
}

TEST(ContainerMembers, AStopAskedBeforeTheNodeAttachedStopsItAsItAttaches) {
  walk::runtime::LoopStopper stopper;
  stopper.request_stop();
  walk::runtime::EventLoop loop;
  stopper.attach(loop);
  EXPECT_FALSE(loop.wait(0.0));
  stopper.detach();
  stopper.reset();
  EXPECT_FALSE(stopper.stop_requested());
}

}  // namespace
}  // namespace walk_controllers
