#include "walk_runtime/roll_call.hpp"

#include <sstream>

namespace walk::runtime {

using walk::msg::NodeRole;
using walk::msg::NodeState;

namespace {

constexpr std::string_view kMatchedWritersPrefix = "matched/";
constexpr std::string_view kTopicPrefix = "walk/";  // left out: a parameter name has at most 32 characters

// The per-tick topics a recorder must have matched before tick 0, and the role that writes each.
struct TickWriter {
  NodeRole role;
  std::string_view topic;
};
constexpr TickWriter kTickWriters[] = {
    {NodeRole::ROLE_DRIVER, walk::topics::kSensorState.name},
    {NodeRole::ROLE_PLANNER, walk::topics::kGaitReference.name},
    {NodeRole::ROLE_CONTROLLER, walk::topics::kCorrection.name},
    {NodeRole::ROLE_COMMANDER, walk::topics::kJointCommand.name},
};

}  // namespace

bool recorder_must_match(std::string_view topic) {
  for (const TickWriter& w : kTickWriters) {
    if (w.topic == topic) return true;
  }
  return false;
}

std::string matched_writers_parameter(std::string_view topic) {
  if (topic.substr(0, kTopicPrefix.size()) == kTopicPrefix) topic.remove_prefix(kTopicPrefix.size());
  return std::string(kMatchedWritersPrefix) + std::string(topic);
}

bool RollCall::configured(const Member& m) {
  return m.state == NodeState::STATE_INACTIVE || m.state == NodeState::STATE_ACTIVE;
}

void RollCall::on_launcher(const walk::msg::LauncherStatus& status) {
  launcher_seen_ = true;
  running_.clear();
  for (const auto& process : status.processes()) {
    if (process.running() && process.name().to_string() != self_) running_.push_back(process.name().to_string());
  }
}

void RollCall::on_status(const walk::msg::NodeStatus& status) {
  Member& m = members_[status.name().to_string()];
  m.state = status.state();
  m.role = status.role();
  for (const auto& p : status.parameters()) {
    const std::string name = p.name().to_string();
    if (name == "expected_controllers") m.expected_controllers = p.value();
    if (name.rfind(kMatchedWritersPrefix, 0) == 0) m.matched_writers[name] = p.value();
  }
}

std::string RollCall::missing(int recorder_writers) const {
  if (!launcher_seen_) return "the launcher's process table";
  std::ostringstream out;
  std::map<NodeRole, int> roles{{NodeRole::ROLE_DRIVER, 1}};  // the driver itself
  std::vector<const Member*> commanders;
  std::vector<const Member*> recorders;
  for (const auto& name : running_) {
    const auto found = members_.find(name);
    if (found == members_.end() || found->second.state == NodeState::STATE_UNCONFIGURED) {
      out << name << " (no configured status) ";
      continue;
    }
    const Member& m = found->second;
    if (!configured(m)) continue;  // error or finalized: not waited for
    ++roles[m.role];
    if (m.role == NodeRole::ROLE_COMMANDER) commanders.push_back(&m);
    if (m.role == NodeRole::ROLE_RECORDER) recorders.push_back(&m);
  }
  const int controllers = roles[NodeRole::ROLE_CONTROLLER];
  for (const Member* c : commanders) {
    if (c->expected_controllers != controllers) {
      out << "a commander expecting " << c->expected_controllers << " of " << controllers << " controllers ";
    }
  }
  const int recorder_count = static_cast<int>(recorders.size());
  if (recorder_writers < recorder_count) {
    out << "recorder progress (" << recorder_writers << " of " << recorder_count << ") ";
  }
  for (const Member* r : recorders) missing_matches(*r, roles, out);
  std::string text = out.str();
  if (!text.empty()) text.pop_back();
  return text;
}

void RollCall::missing_matches(const Member& recorder, const std::map<NodeRole, int>& roles, std::ostream& out) {
  for (const TickWriter& w : kTickWriters) {
    const auto matched = recorder.matched_writers.find(matched_writers_parameter(w.topic));
    if (matched == recorder.matched_writers.end()) continue;  // not recorded
    const auto writers = roles.find(w.role);
    const int expected = writers == roles.end() ? 0 : writers->second;
    if (matched->second < expected) {
      out << "a recorder matching " << matched->second << " of " << expected << " writers of " << w.topic << " ";
    }
  }
}

bool RollCall::complete(int recorder_writers) const { return missing(recorder_writers).empty(); }

}  // namespace walk::runtime
