#include "walk_tools/message_text.hpp"

#include <iomanip>
#include <sstream>

#include "walk_runtime/node.hpp"

namespace walk::tools {

const char* state_text(msg::NodeState state) {
  switch (state) {
    case msg::NodeState::STATE_UNCONFIGURED: return "unconfigured";
    case msg::NodeState::STATE_INACTIVE: return "inactive";
    case msg::NodeState::STATE_ACTIVE: return "active";
    case msg::NodeState::STATE_ERROR: return "error";
    case msg::NodeState::STATE_FINALIZED: return "finalized";
  }
  return "?";
}

std::string to_text(const msg::NodeStatus& m) {
  std::ostringstream out;
  out << m.name().to_string() << ": " << state_text(m.state()) << "  last_tick " << m.last_tick() << "  rate "
      << m.rate_hz() << " Hz  rejected " << m.rejected_inputs() << "  missed " << m.missed_deadlines() << "  faults "
      << m.faults();
  if (m.message().size() != 0) out << "  (" << m.message().to_string() << ")";
  out << "\n";
  for (const auto& p : m.parameters()) {
    out << "  " << p.name().to_string() << " = " << p.value() << (p.unit().size() ? " " : "") << p.unit().to_string()
        << "  [" << p.min() << ", " << p.max() << "]" << (p.live() ? "" : " (not live)") << "\n";
  }
  return out.str();
}

std::string parameter_table(const msg::NodeStatus& m) {
  std::ostringstream out;
  out << std::left << std::setw(20) << "PARAMETER" << std::setw(12) << "VALUE" << std::setw(12) << "UNIT"
      << std::setw(22) << "RANGE" << std::setw(6) << "LIVE"
      << "DESCRIPTION\n";
  for (const auto& p : m.parameters()) {
    std::ostringstream range;
    range << "[" << p.min() << ", " << p.max() << "]";
    out << std::setw(20) << p.name().to_string() << std::setw(12) << p.value() << std::setw(12) << p.unit().to_string()
        << std::setw(22) << range.str() << std::setw(6) << (p.live() ? "yes" : "no") << p.description().to_string()
        << "\n";
  }
  return out.str();
}

std::string parameter_yaml(const msg::NodeStatus& m) {
  std::ostringstream out;
  out << "# Parameters of " << m.name().to_string() << " (walkctl param dump). A feedback layer loads this as its\n"
      << "# --config (its other keys keep their defaults); other nodes' parameters are not all config keys.\n";
  out.precision(12);  // enough for any configured value, without binary noise (0.04, not 0.0400...01)
  for (const auto& p : m.parameters()) {
    if (p.name() == runtime::kDroppedInputsParameter) out << "# ";  // a counter: loading it back is no setting
    out << p.name().to_string() << ": " << p.value() << "  # ";
    if (p.unit().size()) out << p.unit().to_string() << ", ";
    out << "[" << p.min() << ", " << p.max() << "]" << (p.live() ? "" : ", not live") << "; "
        << p.description().to_string() << "\n";
  }
  return out.str();
}

}  // namespace walk::tools
