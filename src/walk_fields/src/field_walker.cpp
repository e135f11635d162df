#include "walk_fields/field_walker.hpp"

#include <cstdio>
#include <cstdlib>

namespace walk::fields {

namespace {

std::string join(const std::string& path, const char* field) {
  return path.empty() ? std::string(field) : path + "." + field;
}
void put(FlatRow& row, const std::string& path, std::string text) { row.cells.emplace_back(path, std::move(text)); }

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
  flatten(row, join(path, "x"), m.x());
  flatten(row, join(path, "y"), m.y());
  flatten(row, join(path, "z"), m.z());
}
void flatten(FlatRow& row, const std::string& path, const msg::Quaternion& m) {
  flatten(row, join(path, "w"), m.w());
  flatten(row, join(path, "x"), m.x());
  flatten(row, join(path, "y"), m.y());
  flatten(row, join(path, "z"), m.z());
}
void flatten(FlatRow& row, const std::string& path, const msg::Pose& m) {
  flatten(row, join(path, "position"), m.position());
  flatten(row, join(path, "orientation"), m.orientation());
}
void flatten(FlatRow& row, const std::string& path, const msg::Wrench& m) {
  flatten(row, join(path, "force"), m.force());
  flatten(row, join(path, "torque"), m.torque());
}
void flatten(FlatRow& row, const std::string& path, const msg::TickStamp& m) {
  flatten(row, join(path, "tick"), static_cast<std::uint64_t>(m.tick()));
  flatten(row, join(path, "time_s"), m.time_s());
}
void flatten(FlatRow& row, const std::string& path, const msg::FootSensors& m) {
  flatten(row, join(path, "ankle_wrench"), m.ankle_wrench());
  flatten(row, join(path, "bump_compression_m"), m.bump_compression_m());
  flatten(row, join(path, "bump_valid"), m.bump_valid());
}
void flatten(FlatRow& row, const std::string& path, const msg::ImuReading& m) {
  flatten(row, join(path, "orientation"), m.orientation());
  flatten(row, join(path, "angular_velocity"), m.angular_velocity());
  flatten(row, join(path, "linear_acceleration"), m.linear_acceleration());
}
void flatten(FlatRow& row, const std::string& path, const msg::SensorState& m) {
  flatten(row, join(path, "stamp"), m.stamp());
  flatten(row, join(path, "joint_position"), m.joint_position());
  flatten(row, join(path, "joint_velocity"), m.joint_velocity());
  flatten(row, join(path, "feet"), m.feet());
  flatten(row, join(path, "imu"), m.imu());
}
void flatten(FlatRow& row, const std::string& path, const msg::GroundTruth& m) {
  flatten(row, join(path, "stamp"), m.stamp());
  flatten(row, join(path, "base_pose"), m.base_pose());
  flatten(row, join(path, "base_linear_velocity"), m.base_linear_velocity());
  flatten(row, join(path, "base_angular_velocity"), m.base_angular_velocity());
  flatten(row, join(path, "com"), m.com());
  flatten(row, join(path, "contact_wrench"), m.contact_wrench());
  flatten(row, join(path, "sole_height_m"), m.sole_height_m());
  flatten(row, join(path, "foot_pose"), m.foot_pose());
  flatten(row, join(path, "joint_deflection"), m.joint_deflection());
  flatten(row, join(path, "joint_position"), m.joint_position());
  flatten(row, join(path, "contact_force_peak_n"), m.contact_force_peak_n());
}
void flatten(FlatRow& row, const std::string& path, const msg::GaitReference& m) {
  flatten(row, join(path, "stamp"), m.stamp());
  flatten(row, join(path, "phase"), static_cast<std::uint32_t>(m.phase()));
  flatten(row, join(path, "support"), static_cast<std::uint32_t>(m.support()));
  flatten(row, join(path, "step_index"), static_cast<std::uint32_t>(m.step_index()));
  flatten(row, join(path, "swing_descending"), static_cast<std::uint32_t>(m.swing_descending()));
  flatten(row, join(path, "phase_progress"), m.phase_progress());
  flatten(row, join(path, "com"), m.com());
  flatten(row, join(path, "com_velocity"), m.com_velocity());
  flatten(row, join(path, "dcm"), m.dcm());
  flatten(row, join(path, "zmp"), m.zmp());
  flatten(row, join(path, "ankle_pose"), m.ankle_pose());
  flatten(row, join(path, "desired_force_z"), m.desired_force_z());
}
void flatten(FlatRow& row, const std::string& path, const msg::FootCorrection& m) {
  flatten(row, join(path, "ankle_dz"), m.ankle_dz());
  flatten(row, join(path, "ankle_dpitch"), m.ankle_dpitch());
  flatten(row, join(path, "ankle_droll"), m.ankle_droll());
  flatten(row, join(path, "ankle_dx"), m.ankle_dx());
  flatten(row, join(path, "ankle_dy"), m.ankle_dy());
}
void flatten(FlatRow& row, const std::string& path, const msg::Correction& m) {
  flatten(row, join(path, "stamp"), m.stamp());
  flatten(row, join(path, "source"), m.source());
  flatten(row, join(path, "feet"), m.feet());
  flatten(row, join(path, "com_offset"), m.com_offset());
}
void flatten(FlatRow& row, const std::string& path, const msg::JointCommand& m) {
  flatten(row, join(path, "stamp"), m.stamp());
  flatten(row, join(path, "position"), m.position());
}
void flatten(FlatRow& row, const std::string& path, const msg::ParameterValue& m) {
  flatten(row, join(path, "name"), m.name());
  flatten(row, join(path, "value"), m.value());
  flatten(row, join(path, "min"), m.min());
  flatten(row, join(path, "max"), m.max());
  flatten(row, join(path, "live"), m.live());
  flatten(row, join(path, "unit"), m.unit());
  flatten(row, join(path, "description"), m.description());
}
void flatten(FlatRow& row, const std::string& path, const msg::NodeStatus& m) {
  flatten(row, join(path, "name"), m.name());
  flatten(row, join(path, "state"), m.state());
  flatten(row, join(path, "role"), static_cast<std::uint32_t>(m.role()));
  flatten(row, join(path, "last_tick"), static_cast<std::uint64_t>(m.last_tick()));
  flatten(row, join(path, "rate_hz"), m.rate_hz());
  flatten(row, join(path, "rejected_inputs"), static_cast<std::uint32_t>(m.rejected_inputs()));
  flatten(row, join(path, "missed_deadlines"), static_cast<std::uint32_t>(m.missed_deadlines()));
  flatten(row, join(path, "faults"), static_cast<std::uint32_t>(m.faults()));
  flatten(row, join(path, "parameters"), m.parameters());
  flatten(row, join(path, "message"), m.message());
}
void flatten(FlatRow& row, const std::string& path, const msg::Request& m) {
  flatten(row, join(path, "id"), static_cast<std::uint64_t>(m.id()));
  flatten(row, join(path, "client"), m.client());
  flatten(row, join(path, "target"), m.target());
  flatten(row, join(path, "kind"), m.kind());
  flatten(row, join(path, "parameter"), m.parameter());
  flatten(row, join(path, "value"), m.value());
}
void flatten(FlatRow& row, const std::string& path, const msg::Reply& m) {
  flatten(row, join(path, "id"), static_cast<std::uint64_t>(m.id()));
  flatten(row, join(path, "client"), m.client());
  flatten(row, join(path, "target"), m.target());
  flatten(row, join(path, "ok"), m.ok());
  flatten(row, join(path, "message"), m.message());
}
void flatten(FlatRow& row, const std::string& path, const msg::WalkCommand& m) {
  flatten(row, join(path, "id"), static_cast<std::uint64_t>(m.id()));
  flatten(row, join(path, "kind"), m.kind());
  flatten(row, join(path, "step_length_m"), m.step_length_m());
}
void flatten(FlatRow& row, const std::string& path, const msg::ProcessInfo& m) {
  flatten(row, join(path, "name"), m.name());
  flatten(row, join(path, "running"), m.running());
  flatten(row, join(path, "pid"), static_cast<std::int32_t>(m.pid()));
  flatten(row, join(path, "restarts"), static_cast<std::uint32_t>(m.restarts()));
  flatten(row, join(path, "last_exit_code"), static_cast<std::int32_t>(m.last_exit_code()));
}
void flatten(FlatRow& row, const std::string& path, const msg::TelemetryValue& m) {
  flatten(row, join(path, "name"), m.name());
  flatten(row, join(path, "value"), m.value());
}
void flatten(FlatRow& row, const std::string& path, const msg::LayerTelemetry& m) {
  flatten(row, join(path, "stamp"), m.stamp());
  flatten(row, join(path, "source"), m.source());
  flatten(row, join(path, "enabled"), m.enabled());
  flatten(row, join(path, "values"), m.values());
}
void flatten(FlatRow& row, const std::string& path, const msg::RecordProgress& m) {
  flatten(row, join(path, "stamp"), m.stamp());
}
void flatten(FlatRow& row, const std::string& path, const msg::LauncherStatus& m) {
  flatten(row, join(path, "processes"), m.processes());
}

void flatten(FlatRow& row, const std::string& path, const foxglove::Time& m) {
  flatten(row, join(path, "sec"), static_cast<std::uint32_t>(m.sec()));
  flatten(row, join(path, "nsec"), static_cast<std::uint32_t>(m.nsec()));
}
void flatten(FlatRow& row, const std::string& path, const foxglove::Vector3& m) {
  flatten(row, join(path, "x"), m.x());
  flatten(row, join(path, "y"), m.y());
  flatten(row, join(path, "z"), m.z());
}
void flatten(FlatRow& row, const std::string& path, const foxglove::Quaternion& m) {
  flatten(row, join(path, "x"), m.x());
  flatten(row, join(path, "y"), m.y());
  flatten(row, join(path, "z"), m.z());
  flatten(row, join(path, "w"), m.w());
}
void flatten(FlatRow& row, const std::string& path, const foxglove::FrameTransform& m) {
  flatten(row, join(path, "timestamp"), m.timestamp());
  flatten(row, join(path, "parent_frame_id"), m.parent_frame_id());
  flatten(row, join(path, "child_frame_id"), m.child_frame_id());
  flatten(row, join(path, "translation"), m.translation());
  flatten(row, join(path, "rotation"), m.rotation());
}
void flatten(FlatRow& row, const std::string& path, const foxglove::FrameTransforms& m) {
  flatten(row, join(path, "transforms"), m.transforms());
}
void flatten(FlatRow& row, const std::string& path, const foxglove::Log& m) {
  flatten(row, join(path, "timestamp"), m.timestamp());
  flatten(row, join(path, "level"), static_cast<std::uint32_t>(m.level()));
  flatten(row, join(path, "message"), m.message());
  flatten(row, join(path, "name"), m.name());
  flatten(row, join(path, "file"), m.file());
  flatten(row, join(path, "line"), static_cast<std::uint32_t>(m.line()));
}

}  // namespace walk::fields
