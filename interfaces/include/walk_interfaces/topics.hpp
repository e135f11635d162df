#pragma once
// Topic names and the type that travels on each: the one table every process and tool reads.
#include <array>
#include <string_view>

#include <fastcdr/exceptions/Exception.h>

#include "foxglove_msgs.h"
#include "foxglove_msgsPubSubTypes.h"
#include "walk_msgs.h"
#include "walk_msgsPubSubTypes.h"

namespace walk::topics {

inline constexpr const char* kSensorState = "walk/sensor/state";
inline constexpr const char* kGroundTruth = "walk/sim/ground_truth";
inline constexpr const char* kGaitReference = "walk/planner/reference";
inline constexpr const char* kWalkCommand = "walk/planner/command";
inline constexpr const char* kCorrection = "walk/control/correction";
inline constexpr const char* kJointCommand = "walk/commander/joint_command";
// The sum of the live controllers' corrections the commander applied this tick (telemetry).
inline constexpr const char* kAppliedCorrection = "walk/commander/applied_correction";
inline constexpr const char* kNodeStatus = "walk/node/status";
inline constexpr const char* kRequest = "walk/node/request";
inline constexpr const char* kReply = "walk/node/reply";
inline constexpr const char* kLauncherStatus = "walk/launcher/status";
inline constexpr const char* kRecordProgress = "walk/record/progress";
// For Foxglove's 3D panel (foxglove::FrameTransforms): every URDF link from the simulator's truth, and
// the same tree as the robot believes it (frames prefixed "estimated/"; walk_state_publisher).
inline constexpr const char* kGroundTruthTransforms = "walk/tf/ground_truth";
inline constexpr const char* kEstimatedTransforms = "walk/tf/estimated";
// Every process's output lines (foxglove::Log), published by walk_launch.
inline constexpr const char* kLog = "walk/log";

// Name the launcher answers to on walk/node/request.
inline constexpr const char* kLauncherName = "launcher";

struct TopicInfo {
  std::string_view topic;
  std::string_view type_name;  // fully qualified IDL name, as registered with DDS
  bool latched;                // RELIABLE + TRANSIENT_LOCAL state topic
};

// Every topic of the system, for the recorder and walkctl.
inline constexpr std::size_t kTopicCount = 15;
const std::array<TopicInfo, kTopicCount>& all();
const TopicInfo* find(std::string_view topic);

}  // namespace walk::topics

namespace walk::msg {
// A generated type support whose deserialize() refuses (returns false) every malformed payload. The
// generated one catches only a short payload: others (an unknown encapsulation, a boolean byte that is
// neither 0 nor 1) throw fastcdr's BadParamException, which Fast DDS does not catch in a reader's
// take(), so one such sample from any writer ended the receiving process (found by fuzz_cdr_topics).
template <class Generated>
class CheckedPubSubType : public Generated {
 public:
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override {
    try {
      return Generated::deserialize(payload, data);
    } catch (const eprosima::fastcdr::exception::Exception&) {
      return false;
    }
  }
};

// Maps a message type to its (checked) generated Fast DDS type support.
template <class T>
struct TypeSupportOf;
#define WALK_TYPE_SUPPORT(T)                       \
  template <>                                      \
  struct TypeSupportOf<T> {                        \
    using type = CheckedPubSubType<T##PubSubType>; \
  };
WALK_TYPE_SUPPORT(SensorState)
WALK_TYPE_SUPPORT(GroundTruth)
WALK_TYPE_SUPPORT(GaitReference)
WALK_TYPE_SUPPORT(WalkCommand)
WALK_TYPE_SUPPORT(Correction)
WALK_TYPE_SUPPORT(JointCommand)
WALK_TYPE_SUPPORT(NodeStatus)
WALK_TYPE_SUPPORT(Request)
WALK_TYPE_SUPPORT(Reply)
WALK_TYPE_SUPPORT(LauncherStatus)
WALK_TYPE_SUPPORT(RecordProgress)
#undef WALK_TYPE_SUPPORT
template <>
struct TypeSupportOf<foxglove::FrameTransforms> {
  using type = CheckedPubSubType<foxglove::FrameTransformsPubSubType>;
};
template <>
struct TypeSupportOf<foxglove::Log> {
  using type = CheckedPubSubType<foxglove::LogPubSubType>;
};
}  // namespace walk::msg
