#include "walk_tools/message_text.hpp"

#include <iomanip>
#include <sstream>

namespace walk::tools {
namespace {

std::ostream& operator<<(std::ostream& out, const msg::Vector3& v) {
  return out << "[" << v.x() << ", " << v.y() << ", " << v.z() << "]";
}
std::ostream& operator<<(std::ostream& out, const msg::Quaternion& q) {
  return out << "[w " << q.w() << ", " << q.x() << ", " << q.y() << ", " << q.z() << "]";
}
std::ostream& operator<<(std::ostream& out, const msg::Pose& p) {
  return out << "{position: " << p.position() << ", orientation: " << p.orientation() << "}";
}
std::ostream& operator<<(std::ostream& out, const msg::Wrench& w) {
  return out << "{force: " << w.force() << ", torque: " << w.torque() << "}";
}
std::ostream& operator<<(std::ostream& out, const msg::TickStamp& s) {
  return out << "stamp: {tick: " << s.tick() << ", time_s: " << s.time_s() << "}\n";
}
template <class Array>
void list(std::ostream& out, const char* name, const Array& values) {
  out << name << ": [";
  for (std::size_t i = 0; i < values.size(); ++i) out << (i ? ", " : "") << values[i];
  out << "]\n";
}
const char* foot_name(std::size_t i) { return i == 0 ? "right" : "left"; }

}  // namespace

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

std::string to_text(const msg::SensorState& m) {
  std::ostringstream out;
  out << m.stamp();
  list(out, "joint_position", m.joint_position());
  list(out, "joint_velocity", m.joint_velocity());
  for (std::size_t i = 0; i < 2; ++i) {
    out << foot_name(i) << "_ankle_wrench: " << m.feet()[i].ankle_wrench() << "\n";
    list(out, (std::string(foot_name(i)) + "_bump_compression_m").c_str(), m.feet()[i].bump_compression_m());
  }
  out << "imu: {orientation: " << m.imu().orientation() << ", angular_velocity: " << m.imu().angular_velocity()
      << ", linear_acceleration: " << m.imu().linear_acceleration() << "}\n";
  return out.str();
}

std::string to_text(const msg::GroundTruth& m) {
  std::ostringstream out;
  out << m.stamp() << "base_pose: " << m.base_pose() << "\ncom: " << m.com() << "\n";
  for (std::size_t i = 0; i < 2; ++i) {
    out << foot_name(i) << ": {contact_wrench: " << m.contact_wrench()[i] << ", sole_height_m: " << m.sole_height_m()[i]
        << ", pose: " << m.foot_pose()[i] << "}\n";
  }
  return out.str();
}

std::string to_text(const msg::GaitReference& m) {
  std::ostringstream out;
  out << m.stamp() << "phase: " << m.phase() << "  support: " << m.support() << "  step: " << m.step_index()
      << "  progress: " << m.phase_progress() << "  swing_descending: " << m.swing_descending() << "\n"
      << "com: " << m.com() << "\ndcm: " << m.dcm() << "\nzmp: " << m.zmp() << "\n";
  for (std::size_t i = 0; i < 2; ++i) {
    out << foot_name(i) << "_ankle: " << m.ankle_pose()[i] << "  desired_force_z: " << m.desired_force_z()[i] << "\n";
  }
  return out.str();
}

std::string to_text(const msg::WalkCommand& m) {
  std::ostringstream out;
  out << "id: " << m.id() << "  kind: " << static_cast<int>(m.kind()) << "  step_length_m: " << m.step_length_m()
      << "\n";
  return out.str();
}

std::string to_text(const msg::Correction& m) {
  std::ostringstream out;
  out << m.stamp() << "source: " << m.source().to_string() << "\n";
  for (std::size_t i = 0; i < 2; ++i) {
    const auto& f = m.feet()[i];
    out << foot_name(i) << ": {ankle_dz: " << f.ankle_dz() << ", ankle_dpitch: " << f.ankle_dpitch()
        << ", ankle_droll: " << f.ankle_droll() << "}\n";
  }
  out << "com_offset: " << m.com_offset() << "\n";
  return out.str();
}

std::string to_text(const msg::RecordProgress& m) {
  std::ostringstream out;
  out << m.stamp();
  return out.str();
}

std::string to_text(const msg::JointCommand& m) {
  std::ostringstream out;
  out << m.stamp();
  list(out, "position", m.position());
  return out.str();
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
    out << p.name().to_string() << ": " << p.value() << "  # ";
    if (p.unit().size()) out << p.unit().to_string() << ", ";
    out << "[" << p.min() << ", " << p.max() << "]" << (p.live() ? "" : ", not live") << "; "
        << p.description().to_string() << "\n";
  }
  return out.str();
}

std::string to_text(const msg::Request& m) {
  std::ostringstream out;
  out << "id: " << m.id() << "  client: " << m.client().to_string() << "  target: " << m.target().to_string()
      << "  kind: " << static_cast<int>(m.kind()) << "  parameter: " << m.parameter().to_string()
      << "  value: " << m.value() << "\n";
  return out.str();
}

std::string to_text(const msg::Reply& m) {
  std::ostringstream out;
  out << "id: " << m.id() << "  target: " << m.target().to_string() << "  ok: " << m.ok()
      << "  message: " << m.message().to_string() << "\n";
  return out.str();
}

std::string to_text(const msg::LauncherStatus& m) {
  std::ostringstream out;
  for (const auto& p : m.processes()) {
    out << p.name().to_string() << ": " << (p.running() ? "running" : "stopped") << "  pid " << p.pid() << "  restarts "
        << p.restarts() << "  last_exit " << p.last_exit_code() << "\n";
  }
  return out.str();
}

}  // namespace walk::tools
