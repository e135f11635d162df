#pragma once
// Flattens a decoded message into (path, text) cells: nested fields joined with '.', array and
// sequence items as [i], e.g. feet[0].ankle_wrench.force.z, joint_position[3], parameters[2].name.
// Numbers are written so that they read back exactly (doubles with the fewest of 15-17 significant
// digits that do); booleans as 1/0 and enums as their integer value, as Foxglove's CDR decoder shows
// them. walk_export's CSV columns and walkctl echo's lines both come from here.
// One overload per IDL struct: a field added to an IDL type must be added here too (the conformance
// test compares every decoded field with Foxglove's decoder, so a missed one fails it).
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "walk_interfaces/topics.hpp"

namespace walk::fields {

struct FlatRow {
  std::vector<std::pair<std::string, std::string>> cells;
};

// Leaves.
void flatten(FlatRow& row, const std::string& path, double value);
void flatten(FlatRow& row, const std::string& path, bool value);
void flatten(FlatRow& row, const std::string& path, std::uint64_t value);
void flatten(FlatRow& row, const std::string& path, std::uint32_t value);
void flatten(FlatRow& row, const std::string& path, std::int32_t value);
void flatten(FlatRow& row, const std::string& path, const std::string& value);
void flatten(FlatRow& row, const std::string& path, msg::NodeState value);
void flatten(FlatRow& row, const std::string& path, msg::RequestKind value);
void flatten(FlatRow& row, const std::string& path, msg::WalkCommandKind value);
template <std::size_t N>
void flatten(FlatRow& row, const std::string& path, const eprosima::fastrtps::fixed_string<N>& value) {
  flatten(row, path, value.to_string());
}

// Structs.
void flatten(FlatRow& row, const std::string& path, const msg::Vector3& m);
void flatten(FlatRow& row, const std::string& path, const msg::Quaternion& m);
void flatten(FlatRow& row, const std::string& path, const msg::Pose& m);
void flatten(FlatRow& row, const std::string& path, const msg::Wrench& m);
void flatten(FlatRow& row, const std::string& path, const msg::TickStamp& m);
void flatten(FlatRow& row, const std::string& path, const msg::FootSensors& m);
void flatten(FlatRow& row, const std::string& path, const msg::ImuReading& m);
void flatten(FlatRow& row, const std::string& path, const msg::SensorState& m);
void flatten(FlatRow& row, const std::string& path, const msg::GroundTruth& m);
void flatten(FlatRow& row, const std::string& path, const msg::GaitReference& m);
void flatten(FlatRow& row, const std::string& path, const msg::FootCorrection& m);
void flatten(FlatRow& row, const std::string& path, const msg::Correction& m);
void flatten(FlatRow& row, const std::string& path, const msg::TelemetryValue& m);
void flatten(FlatRow& row, const std::string& path, const msg::LayerTelemetry& m);
void flatten(FlatRow& row, const std::string& path, const msg::JointCommand& m);
void flatten(FlatRow& row, const std::string& path, const msg::ParameterValue& m);
void flatten(FlatRow& row, const std::string& path, const msg::NodeStatus& m);
void flatten(FlatRow& row, const std::string& path, const msg::Request& m);
void flatten(FlatRow& row, const std::string& path, const msg::Reply& m);
void flatten(FlatRow& row, const std::string& path, const msg::WalkCommand& m);
void flatten(FlatRow& row, const std::string& path, const msg::ProcessInfo& m);
void flatten(FlatRow& row, const std::string& path, const msg::LauncherStatus& m);
void flatten(FlatRow& row, const std::string& path, const msg::RecordProgress& m);
// Foxglove's types (interfaces/idl/foxglove_msgs.idl); the log level as its integer, like other enums.
void flatten(FlatRow& row, const std::string& path, const foxglove::Time& m);
void flatten(FlatRow& row, const std::string& path, const foxglove::Vector3& m);
void flatten(FlatRow& row, const std::string& path, const foxglove::Quaternion& m);
void flatten(FlatRow& row, const std::string& path, const foxglove::FrameTransform& m);
void flatten(FlatRow& row, const std::string& path, const foxglove::FrameTransforms& m);
void flatten(FlatRow& row, const std::string& path, const foxglove::Log& m);

// Arrays and sequences.
template <class T, std::size_t N>
void flatten(FlatRow& row, const std::string& path, const std::array<T, N>& items) {
  for (std::size_t i = 0; i < N; ++i) flatten(row, path + "[" + std::to_string(i) + "]", items[i]);
}
template <class T>
void flatten(FlatRow& row, const std::string& path, const std::vector<T>& items) {
  for (std::size_t i = 0; i < items.size(); ++i) flatten(row, path + "[" + std::to_string(i) + "]", items[i]);
}

// The columns of a whole message: field paths start without a leading dot.
template <class T>
FlatRow flatten_message(const T& message) {
  FlatRow row;
  flatten(row, "", message);
  return row;
}

}  // namespace walk::fields
