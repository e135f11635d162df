#pragma once
// A node's status and parameters as text (walkctl get, params, param dump), and a dispatch from a topic
// name to its type, so tools can subscribe to any topic of the system by name. Messages themselves are
// printed field by field by the field walker (walk_fields), for every type alike.
#include <string>

#include "walk_interfaces/topics.hpp"

namespace walk::tools {

// One line of state and counters, then one line per parameter.
std::string to_text(const msg::NodeStatus& m);
const char* state_text(msg::NodeState state);
// A node's parameters: a table (name, value, unit, range, live, description; walkctl params), and YAML
// "name: value  # unit, range; description" (walkctl param dump; a layer loads it as its --config).
std::string parameter_table(const msg::NodeStatus& m);
std::string parameter_yaml(const msg::NodeStatus& m);

template <class T>
struct TypeTag {
  using type = T;
};

// Calls f(TypeTag<T>{}) with the type of `topic`; false when the topic is not one of the system's.
template <class F>
bool with_topic_type(const std::string& topic, F&& f) {
  using namespace walk::topics;
  if (topic == kSensorState)
    f(TypeTag<msg::SensorState>{});
  else if (topic == kGroundTruth)
    f(TypeTag<msg::GroundTruth>{});
  else if (topic == kGaitReference)
    f(TypeTag<msg::GaitReference>{});
  else if (topic == kWalkCommand)
    f(TypeTag<msg::WalkCommand>{});
  else if (topic == kCorrection || topic == kAppliedCorrection)
    f(TypeTag<msg::Correction>{});
  else if (topic == kJointCommand)
    f(TypeTag<msg::JointCommand>{});
  else if (topic == kNodeStatus)
    f(TypeTag<msg::NodeStatus>{});
  else if (topic == kRequest)
    f(TypeTag<msg::Request>{});
  else if (topic == kReply)
    f(TypeTag<msg::Reply>{});
  else if (topic == kLauncherStatus)
    f(TypeTag<msg::LauncherStatus>{});
  else if (topic == kRecordProgress)
    f(TypeTag<msg::RecordProgress>{});
  else if (topic == kGroundTruthTransforms || topic == kEstimatedTransforms)
    f(TypeTag<foxglove::FrameTransforms>{});
  else if (topic == kLog)
    f(TypeTag<foxglove::Log>{});
  else
    return false;
  return true;
}

}  // namespace walk::tools
