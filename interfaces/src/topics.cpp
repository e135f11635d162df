#include "walk_interfaces/topics.hpp"

namespace walk::topics {

const std::array<TopicInfo, kTopicCount>& all() {
  static const std::array<TopicInfo, kTopicCount> table{{
      {kSensorState, "walk::msg::SensorState", false},
      {kGroundTruth, "walk::msg::GroundTruth", false},
      {kGaitReference, "walk::msg::GaitReference", false},
      {kWalkCommand, "walk::msg::WalkCommand", false},
      {kCorrection, "walk::msg::Correction", false},
      {kJointCommand, "walk::msg::JointCommand", false},
      {kAppliedCorrection, "walk::msg::Correction", false},
      {kNodeStatus, "walk::msg::NodeStatus", true},
      {kRequest, "walk::msg::Request", false},
      {kReply, "walk::msg::Reply", false},
      {kLauncherStatus, "walk::msg::LauncherStatus", true},
      {kRecordProgress, "walk::msg::RecordProgress", false},
      {kGroundTruthTransforms, "foxglove::FrameTransforms", false},
      {kEstimatedTransforms, "foxglove::FrameTransforms", false},
      {kLog, "foxglove::Log", false},
  }};
  return table;
}

const TopicInfo* find(std::string_view topic) {
  for (const auto& info : all()) {
    if (info.topic == topic) return &info;
  }
  return nullptr;
}

}  // namespace walk::topics
