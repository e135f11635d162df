#include "walk_runtime/roll_call.hpp"

#include <gtest/gtest.h>

using walk::msg::NodeRole;
using walk::msg::NodeState;
using walk::runtime::RollCall;

namespace {

walk::msg::LauncherStatus table(std::initializer_list<const char*> running) {
  walk::msg::LauncherStatus status;
  for (const char* name : running) {
    walk::msg::ProcessInfo info;
    info.name(name);
    info.running(true);
    status.processes().push_back(info);
  }
  return status;
}

walk::msg::NodeStatus status(const char* name, NodeState state, NodeRole role, double expected = -1.0) {
  walk::msg::NodeStatus s;
  s.name(name);
  s.state(state);
  s.role(role);
  if (expected >= 0.0) {
    walk::msg::ParameterValue p;
    p.name("expected_controllers");
    p.value(expected);
    s.parameters().push_back(p);
  }
  return s;
}

}  // namespace

TEST(RollCall, WaitsForTheLauncherTable) {
  RollCall roll("sim");
  EXPECT_FALSE(roll.complete(0));
  EXPECT_EQ(roll.missing(0), "the launcher's process table");
}

TEST(RollCall, WaitsForEveryRunningProcessButItself) {
  RollCall roll("sim");
  roll.on_launcher(table({"sim", "planner", "force_layer"}));
  roll.on_status(status("planner", NodeState::STATE_ACTIVE, NodeRole::ROLE_PLANNER));
  EXPECT_FALSE(roll.complete(0));
  EXPECT_EQ(roll.missing(0), "force_layer (no configured status)");
  roll.on_status(status("force_layer", NodeState::STATE_UNCONFIGURED, NodeRole::ROLE_CONTROLLER));
  EXPECT_FALSE(roll.complete(0)) << "still configuring";
  roll.on_status(status("force_layer", NodeState::STATE_INACTIVE, NodeRole::ROLE_CONTROLLER));
  EXPECT_TRUE(roll.complete(0));
}

TEST(RollCall, TheCommanderMustExpectEveryController) {
  RollCall roll("sim");
  roll.on_launcher(table({"commander", "bump_layer", "ankle_orientation"}));
  roll.on_status(status("bump_layer", NodeState::STATE_ACTIVE, NodeRole::ROLE_CONTROLLER));
  roll.on_status(status("ankle_orientation", NodeState::STATE_ACTIVE, NodeRole::ROLE_CONTROLLER));
  roll.on_status(status("commander", NodeState::STATE_ACTIVE, NodeRole::ROLE_COMMANDER, 1.0));
  EXPECT_EQ(roll.missing(0), "a commander expecting 1 of 2 controllers");
  roll.on_status(status("commander", NodeState::STATE_ACTIVE, NodeRole::ROLE_COMMANDER, 2.0));
  EXPECT_TRUE(roll.complete(0));
}

TEST(RollCall, AFailedNodeIsNotWaitedFor) {
  RollCall roll("sim");
  roll.on_launcher(table({"commander", "bump_layer"}));
  roll.on_status(status("bump_layer", NodeState::STATE_ERROR, NodeRole::ROLE_CONTROLLER));
  roll.on_status(status("commander", NodeState::STATE_ACTIVE, NodeRole::ROLE_COMMANDER, 0.0));
  EXPECT_TRUE(roll.complete(0));
}

TEST(RollCall, WaitsForTheRecordersProgressWriter) {
  RollCall roll("sim");
  roll.on_launcher(table({"recorder"}));
  roll.on_status(status("recorder", NodeState::STATE_ACTIVE, NodeRole::ROLE_RECORDER));
  EXPECT_EQ(roll.missing(0), "recorder progress (0 of 1)");
  EXPECT_TRUE(roll.complete(1));
}

TEST(RollCall, WaitsForTheRecorderToMatchEveryTickWriter) {
  RollCall roll("sim");
  roll.on_launcher(table({"recorder", "planner", "commander"}));
  roll.on_status(status("planner", NodeState::STATE_ACTIVE, NodeRole::ROLE_PLANNER));
  roll.on_status(status("commander", NodeState::STATE_ACTIVE, NodeRole::ROLE_COMMANDER, 0.0));
  auto recorder = [](double sensor, double reference) {
    walk::msg::NodeStatus s = status("recorder", NodeState::STATE_ACTIVE, NodeRole::ROLE_RECORDER);
    for (const auto& [topic, value] : {std::pair{walk::topics::kSensorState.name, sensor},
                                       std::pair{walk::topics::kGaitReference.name, reference}}) {
      walk::msg::ParameterValue p;
      p.name(walk::runtime::matched_writers_parameter(topic));
      p.value(value);
      s.parameters().push_back(p);
    }
    return s;
  };
  roll.on_status(recorder(1.0, 0.0));
  EXPECT_EQ(roll.missing(1), "a recorder matching 0 of 1 writers of walk/planner/reference");
  roll.on_status(recorder(0.0, 1.0));
  EXPECT_EQ(roll.missing(1), "a recorder matching 0 of 1 writers of walk/sensor/state") << "the driver counts";
  roll.on_status(recorder(1.0, 1.0));
  EXPECT_TRUE(roll.complete(1)) << "the joint command is not recorded here: not waited for";
}

TEST(RollCall, OnlyTheTickTopicsAreMatched) {
  EXPECT_TRUE(walk::runtime::recorder_must_match(walk::topics::kJointCommand.name));
  EXPECT_TRUE(walk::runtime::recorder_must_match(walk::topics::kCorrection.name));
  EXPECT_FALSE(walk::runtime::recorder_must_match(walk::topics::kNodeStatus.name));
}
