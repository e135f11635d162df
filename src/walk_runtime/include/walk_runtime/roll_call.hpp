#pragma once
// The lockstep roll call: the first tick of a run waits until the whole launch is up, so every process
// starts from the same tick 0 in every run (docs/timing.md). Fed with the launcher's process table and
// the nodes' latched statuses; no DDS here. Complete when
//   - the launcher's table has been seen, and every process it lists as running reports a node status
//     that is inactive or active (configured; error or finalized nodes are not waited for),
//   - every commander among them expects as many controllers (its read-only `expected_controllers`
//     parameter) as the roll lists,
//   - the driver sees as many recorder progress writers as the roll lists recorders (so it knows
//     whom to wait for before it steps: walk/record/progress),
//   - and every recorder has matched the writers of the per-tick topics (sensor state, reference,
//     corrections, joint command) of every driver, planner, controller and commander in the roll, as
//     its read-only `matched/<topic>` parameters say. A recorder reads on a participant of its
//     own that discovers the others on its own time: without this, a writer it matched after more than
//     the history depth (32 ticks) had gone out lost its first samples.
#include <cstddef>
#include <map>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "walk_interfaces/topics.hpp"

namespace walk::runtime {

// The per-tick topics whose writers a recorder must have matched before tick 0, and its read-only
// parameter for each: writers matched on `topic` (absent: the topic is not recorded).
bool recorder_must_match(std::string_view topic);
std::string matched_writers_parameter(std::string_view topic);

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
    double expected_controllers = -1.0;             // commanders only; -1 before the parameter is seen
    std::map<std::string, double> matched_writers;  // recorders only: matched/<topic> -> writers
  };
  static bool configured(const Member& m);
  static void missing_matches(const Member& recorder, const std::map<walk::msg::NodeRole, int>& roles,
                              std::ostream& out);

  std::string self_;
  bool launcher_seen_ = false;
  std::vector<std::string> running_;
  std::map<std::string, Member> members_;
};

}  // namespace walk::runtime
