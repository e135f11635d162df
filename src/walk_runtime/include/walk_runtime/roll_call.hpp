#pragma once
// The lockstep roll call: the first tick of a run waits until the whole launch is up, so every process
// starts from the same tick 0 in every run (docs/timing.md). Fed with the launcher's process table and
// the nodes' latched statuses; no DDS here. Complete when
//   - the launcher's table has been seen, and every process it lists as running reports a node status
//     that is inactive or active (configured; error or finalized nodes are not waited for),
//   - every commander among them expects as many controllers (its read-only `expected_controllers`
//     parameter) as the roll lists,
//   - and the driver sees as many recorder progress writers as the roll lists recorders (so it knows
//     whom to wait for before it steps: walk/record/progress).
#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include "walk_interfaces/topics.hpp"

namespace walk::runtime {

class RollCall {
 public:
  // `self`: the driver's own node name (not waited for).
  explicit RollCall(std::string self) : self_(std::move(self)) {}

  void on_launcher(const walk::msg::LauncherStatus& status);
  void on_status(const walk::msg::NodeStatus& status);

  bool launcher_seen() const { return launcher_seen_; }
  // `recorder_writers`: alive writers of walk/record/progress the driver sees.
  bool complete(int recorder_writers) const;
  // Who or what is still missing, for a log line ("" when complete).
  std::string missing(int recorder_writers) const;

 private:
  struct Member {
    walk::msg::NodeState state = walk::msg::NodeState::STATE_UNCONFIGURED;
    walk::msg::NodeRole role = walk::msg::NodeRole::ROLE_OTHER;
    double expected_controllers = -1.0;  // commanders only; -1 before the parameter is seen
  };
  static bool configured(const Member& m);

  std::string self_;
  bool launcher_seen_ = false;
  std::vector<std::string> running_;
  std::map<std::string, Member> members_;
};

}  // namespace walk::runtime
