#include "walk_fields/field_walker.hpp"

#include <cstdio>
#include <cstdlib>

namespace walk::fields {

namespace {

std::string join(const std::string& path, const char* field) {
  return path.empty() ? std::string(field) : path + "." + field;
}
void put(FlatRow& row, const std::string& path, std::string text) { row.cells.emplace_back(path, std::move(text)); }

// Flattens each (name, value) pair given as the field `name` below `path`, in order.
void flatten_fields(FlatRow& /*row*/, const std::string& /*path*/) {}
template <typename Value, typename... Rest>
void flatten_fields(FlatRow& row, const std::string& path, const char* name, const Value& value, const Rest&... rest) {
  flatten(row, join(path, name), value);
  flatten_fields(row, path, rest...);
}

}  // namespace

// The shortest of 15, 16 or 17 significant digits that reads back as the same double.
void flatten(FlatRow& row, const std::string& path, double value) {
  char text[32];
  for (int digits = 15; digits <= 17; ++digits) {
    std::snprintf(text, sizeof text, "%.*g", digits, value);
    if (digits == 17 || std::strtod(text, nullptr) == value) break;
  }
  put(row, path, text);
}
void flatten(FlatRow& row, const std::string& path, bool value) { put(row, path, value ? "1" : "0"); }
void flatten(FlatRow& row, const std::string& path, std::uint64_t value) { put(row, path, std::to_string(value)); }
void flatten(FlatRow& row, const std::string& path, std::uint32_t value) { put(row, path, std::to_string(value)); }
void flatten(FlatRow& row, const std::string& path, std::int32_t value) { put(row, path, std::to_string(value)); }
void flatten(FlatRow& row, const std::string& path, const std::string& value) { put(row, path, value); }
void flatten(FlatRow& row, const std::string& path, msg::NodeState value) {
  flatten(row, path, static_cast<std::uint32_t>(value));
}
void flatten(FlatRow& row, const std::string& path, msg::RequestKind value) {
  flatten(row, path, static_cast<std::uint32_t>(value));
}
void flatten(FlatRow& row, const std::string& path, msg::WalkCommandKind value) {
  flatten(row, path, static_cast<std::uint32_t>(value));
}

void flatten(FlatRow& row, const std::string& path, const msg::Vector3& m) {
  flatten_fields(row, path, "x", m.x(), "y", m.y(), "z", m.z());
}
void flatten(FlatRow& row, const std::string& path, const msg::Quaternion& m) {
  flatten_fields(row, path, "w", m.w(), "x", m.x(), "y", m.y(), "z", m.z());
}
void flatten(FlatRow& row, const std::string& path, const msg::Pose& m) {
  flatten_fields(row, path, "position", m.position(), "orientation", m.orientation());
}
void flatten(FlatRow& row, const std::string& path, const msg::Wrench& m) {
  flatten_fields(row, path, "force", m.force(), "torque", m.torque());
}
void flatten(FlatRow& row, const std::string& path, const msg::TickStamp& m) {
  flatten_fields(row, path, "tick", static_cast<std::uint64_t>(m.tick()), "time_s", m.time_s());
}
void flatten(FlatRow& row, const std::string& path, const msg::FootSensors& m) {
  flatten_fields(row, path, "ankle_wrench", m.ankle_wrench(), "bump_compression_m", m.bump_compression_m(),
                 "bump_valid", m.bump_valid());
}
void flatten(FlatRow& row, const std::string& path, const msg::ImuReading& m) {
  flatten_fields(row, path, "orientation", m.orientation(), "angular_velocity", m.angular_velocity(),
                 "linear_acceleration", m.linear_acceleration());
}
void flatten(FlatRow& row, const std::string& path, const msg::SensorState& m) {
  flatten_fields(row, path, "stamp", m.stamp(), "joint_position", m.joint_position(), "joint_velocity",
                 m.joint_velocity(), "feet", m.feet(), "imu", m.imu());
}
void flatten(FlatRow& row, const std::string& path, const msg::GroundTruth& m) {
  flatten_fields(row, path, "stamp", m.stamp(), "base_pose", m.base_pose(), "base_linear_velocity",
                 m.base_linear_velocity(), "base_angular_velocity", m.base_angular_velocity(), "com", m.com(),
                 "contact_wrench", m.contact_wrench(), "sole_height_m", m.sole_height_m(), "foot_pose", m.foot_pose(),
                 "joint_deflection", m.joint_deflection(), "joint_position", m.joint_position(), "contact_force_peak_n",
                 m.contact_force_peak_n());
}
void flatten(FlatRow& row, const std::string& path, const msg::GaitReference& m) {
  flatten_fields(row, path, "stamp", m.stamp(), "phase", static_cast<std::uint32_t>(m.phase()), "support",
                 static_cast<std::uint32_t>(m.support()), "step_index", static_cast<std::uint32_t>(m.step_index()),
                 "swing_descending", static_cast<std::uint32_t>(m.swing_descending()), "phase_progress",
                 m.phase_progress(), "com", m.com(), "com_velocity", m.com_velocity(), "dcm", m.dcm(), "zmp", m.zmp(),
                 "ankle_pose", m.ankle_pose(), "desired_force_z", m.desired_force_z());
}
void flatten(FlatRow& row, const std::string& path, const msg::FootCorrection& m) {
  flatten_fields(row, path, "ankle_dz", m.ankle_dz(), "ankle_dpitch", m.ankle_dpitch(), "ankle_droll", m.ankle_droll(),
                 "ankle_dx", m.ankle_dx(), "ankle_dy", m.ankle_dy());
}
void flatten(FlatRow& row, const std::string& path, const msg::Correction& m) {
  flatten_fields(row, path, "stamp", m.stamp(), "source", m.source(), "feet", m.feet(), "com_offset", m.com_offset());
}
void flatten(FlatRow& row, const std::string& path, const msg::JointCommand& m) {
  flatten_fields(row, path, "stamp", m.stamp(), "position", m.position());
}
void flatten(FlatRow& row, const std::string& path, const msg::ParameterValue& m) {
  flatten_fields(row, path, "name", m.name(), "value", m.value(), "min", m.min(), "max", m.max(), "live", m.live(),
                 "unit", m.unit(), "description", m.description());
}
void flatten(FlatRow& row, const std::string& path, const msg::NodeStatus& m) {
  flatten_fields(row, path, "name", m.name(), "state", m.state(), "role", static_cast<std::uint32_t>(m.role()),
                 "last_tick", static_cast<std::uint64_t>(m.last_tick()), "rate_hz", m.rate_hz(), "rejected_inputs",
                 static_cast<std::uint32_t>(m.rejected_inputs()), "missed_deadlines",
                 static_cast<std::uint32_t>(m.missed_deadlines()), "faults", static_cast<std::uint32_t>(m.faults()),
                 "parameters", m.parameters(), "message", m.message());
}
void flatten(FlatRow& row, const std::string& path, const msg::Request& m) {
  flatten_fields(row, path, "id", static_cast<std::uint64_t>(m.id()), "client", m.client(), "target", m.target(),
                 "kind", m.kind(), "parameter", m.parameter(), "value", m.value());
}
void flatten(FlatRow& row, const std::string& path, const msg::Reply& m) {
  flatten_fields(row, path, "id", static_cast<std::uint64_t>(m.id()), "client", m.client(), "target", m.target(), "ok",
                 m.ok(), "message", m.message());
}
void flatten(FlatRow& row, const std::string& path, const msg::WalkCommand& m) {
  flatten_fields(row, path, "id", static_cast<std::uint64_t>(m.id()), "kind", m.kind(), "step_length_m",
                 m.step_length_m());
}
void flatten(FlatRow& row, const std::string& path, const msg::ProcessInfo& m) {
  flatten_fields(row, path, "name", m.name(), "running", m.running(), "pid", static_cast<std::int32_t>(m.pid()),
                 "restarts", static_cast<std::uint32_t>(m.restarts()), "last_exit_code",
                 static_cast<std::int32_t>(m.last_exit_code()));
}
void flatten(FlatRow& row, const std::string& path, const msg::TelemetryValue& m) {
  flatten_fields(row, path, "name", m.name(), "value", m.value());
}
void flatten(FlatRow& row, const std::string& path, const msg::LayerTelemetry& m) {
  flatten_fields(row, path, "stamp", m.stamp(), "source", m.source(), "enabled", m.enabled(), "values", m.values());
}
void flatten(FlatRow& row, const std::string& path, const msg::RecordProgress& m) {
  flatten(row, join(path, "stamp"), m.stamp());
}
void flatten(FlatRow& row, const std::string& path, const msg::LauncherStatus& m) {
  flatten(row, join(path, "processes"), m.processes());
}

void flatten(FlatRow& row, const std::string& path, const foxglove::Time& m) {
  flatten_fields(row, path, "sec", static_cast<std::uint32_t>(m.sec()), "nsec", static_cast<std::uint32_t>(m.nsec()));
}
void flatten(FlatRow& row, const std::string& path, const foxglove::Vector3& m) {
  flatten_fields(row, path, "x", m.x(), "y", m.y(), "z", m.z());
}
void flatten(FlatRow& row, const std::string& path, const foxglove::Quaternion& m) {
  flatten_fields(row, path, "x", m.x(), "y", m.y(), "z", m.z(), "w", m.w());
}
void flatten(FlatRow& row, const std::string& path, const foxglove::FrameTransform& m) {
  flatten_fields(row, path, "timestamp", m.timestamp(), "parent_frame_id", m.parent_frame_id(), "child_frame_id",
                 m.child_frame_id(), "translation", m.translation(), "rotation", m.rotation());
}
void flatten(FlatRow& row, const std::string& path, const foxglove::FrameTransforms& m) {
  flatten(row, join(path, "transforms"), m.transforms());
}
void flatten(FlatRow& row, const std::string& path, const foxglove::Log& m) {
  flatten_fields(row, path, "timestamp", m.timestamp(), "level", static_cast<std::uint32_t>(m.level()), "message",
                 m.message(), "name", m.name(), "file", m.file(), "line", static_cast<std::uint32_t>(m.line()));
}

}  // namespace walk::fields
