#include "walk_runtime/roll_call.hpp"

#include <sstream>

namespace walk::runtime {

using walk::msg::NodeRole;
using walk::msg::NodeState;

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
    if (p.name().to_string() == "expected_controllers") m.expected_controllers = p.value();
  }
}

std::string RollCall::missing(int recorder_writers) const {
  if (!launcher_seen_) return "the launcher's process table";
  std::ostringstream out;
  int controllers = 0;
  int recorders = 0;
  std::vector<const Member*> commanders;
  for (const auto& name : running_) {
    const auto found = members_.find(name);
    if (found == members_.end() || found->second.state == NodeState::STATE_UNCONFIGURED) {
      out << name << " (no configured status) ";
      continue;
    }
    const Member& m = found->second;
    if (!configured(m)) continue;  // error or finalized: not waited for
    controllers += m.role == NodeRole::ROLE_CONTROLLER;
    recorders += m.role == NodeRole::ROLE_RECORDER;
    if (m.role == NodeRole::ROLE_COMMANDER) commanders.push_back(&m);
  }
  for (const Member* c : commanders) {
    if (c->expected_controllers != controllers) {
      out << "a commander expecting " << c->expected_controllers << " of " << controllers << " controllers ";
    }
  }
  if (recorder_writers < recorders) out << "recorder progress (" << recorder_writers << " of " << recorders << ") ";
  std::string text = out.str();
  if (!text.empty()) text.pop_back();
  return text;
}

bool RollCall::complete(int recorder_writers) const { return missing(recorder_writers).empty(); }

}  // namespace walk::runtime
