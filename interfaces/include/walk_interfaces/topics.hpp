#pragma once
// Every topic of the system in one table: its name, the type that travels on it and how it is
// delivered. Readers and writers take a row (`runtime::Reader<T>(dds, topics::kSensorState, ...)`: the
// type is checked at compile time and the QoS comes with the row), and the recorder, the player,
// walkctl and docs/topics.md read the same rows through all(). A new topic is one row here (and its
// type's TypeSupportOf line below when the type is new).
#include <array>
#include <string_view>

#include <fastcdr/exceptions/Exception.h>

#include "foxglove_msgs.h"
#include "foxglove_msgsPubSubTypes.h"
#include "walk_msgs.h"
#include "walk_msgsPubSubTypes.h"

namespace walk::topics {

// How a topic is delivered: one QoS profile each (walk_runtime/qos.hpp builds them), the same on both
// ends, so writers and readers always match (a reader asking for more than a writer offers would
// silently never connect).
enum class Delivery {
  // Per-tick data (sensor state, reference, corrections, joint command): RELIABLE, KEEP_LAST
  // kControlLoopHistoryDepth, VOLATILE, a deadline, AUTOMATIC liveliness so a dead writer is noticed
  // within the lease.
  kControlLoop,
  // Latched state (node status, launcher status): RELIABLE + TRANSIENT_LOCAL on both ends, so a late
  // joiner (walkctl, the recorder) gets the current value at once.
  kState,
  // One-off events (requests, replies, walk commands, log lines): RELIABLE, VOLATILE, a deep queue.
  kEvent,
};

// As docs/topics.md and `walkctl topics` name it.
constexpr const char* delivery_name(Delivery delivery) {
  switch (delivery) {
    case Delivery::kControlLoop: return "control loop";
    case Delivery::kState: return "state (latched)";
    case Delivery::kEvent: return "event";
  }
  return "?";
}

// One row of the table, typed: what a Reader<T> or Writer<T> is created from.
template <class T>
struct Topic {
  using Message = T;
  const char* name;
  Delivery delivery;
};

// The table: identifier, name, type, delivery. New rows go at the end: a topic's index in it is the
// first byte of the committed fuzz seeds (tests/fuzz/corpus/fuzz_cdr_topics). The applied correction is
// the commander's telemetry (the sum of the live controllers' corrections it applied this tick), the
// layer telemetry each layer's (its law's internals). The two transform trees are for Foxglove's 3D
// panel: every URDF link from the simulator's truth, and as the robot believes it, frames prefixed
// "estimated/", from walk_state_publisher. walk/log carries every process's output lines (walk_launch).
#define WALK_TOPIC_TABLE(ROW)                                                                       \
  ROW(kSensorState, "walk/sensor/state", walk::msg::SensorState, kControlLoop)                      \
  ROW(kGroundTruth, "walk/sim/ground_truth", walk::msg::GroundTruth, kControlLoop)                  \
  ROW(kGaitReference, "walk/planner/reference", walk::msg::GaitReference, kControlLoop)             \
  ROW(kWalkCommand, "walk/planner/command", walk::msg::WalkCommand, kEvent)                         \
  ROW(kCorrection, "walk/control/correction", walk::msg::Correction, kControlLoop)                  \
  ROW(kJointCommand, "walk/commander/joint_command", walk::msg::JointCommand, kControlLoop)         \
  ROW(kAppliedCorrection, "walk/commander/applied_correction", walk::msg::Correction, kControlLoop) \
  ROW(kNodeStatus, "walk/node/status", walk::msg::NodeStatus, kState)                               \
  ROW(kRequest, "walk/node/request", walk::msg::Request, kEvent)                                    \
  ROW(kReply, "walk/node/reply", walk::msg::Reply, kEvent)                                          \
  ROW(kLauncherStatus, "walk/launcher/status", walk::msg::LauncherStatus, kState)                   \
  ROW(kRecordProgress, "walk/record/progress", walk::msg::RecordProgress, kControlLoop)             \
  ROW(kGroundTruthTransforms, "walk/tf/ground_truth", foxglove::FrameTransforms, kControlLoop)      \
  ROW(kEstimatedTransforms, "walk/tf/estimated", foxglove::FrameTransforms, kControlLoop)           \
  ROW(kLog, "walk/log", foxglove::Log, kEvent)                                                      \
  ROW(kLayerTelemetry, "walk/control/telemetry", walk::msg::LayerTelemetry, kControlLoop)

#define WALK_TOPIC_CONSTANT(id, topic_name, Type, how) inline constexpr Topic<Type> id{topic_name, Delivery::how};
WALK_TOPIC_TABLE(WALK_TOPIC_CONSTANT)
#undef WALK_TOPIC_CONSTANT

// Name the launcher answers to on walk/node/request.
inline constexpr const char* kLauncherName = "launcher";

// A row untyped, for tools that handle every topic by name (the recorder, the player, walkctl).
struct TopicInfo {
  std::string_view topic;
  std::string_view type_name;  // fully qualified IDL name, as registered with DDS
  Delivery delivery;
};

// NOLINTNEXTLINE(bugprone-macro-parentheses): a term of the sum 0 +1 +1 ..., not an expression alone
#define WALK_TOPIC_COUNT(id, topic_name, Type, how) +1
inline constexpr std::size_t kTopicCount = 0 WALK_TOPIC_TABLE(WALK_TOPIC_COUNT);
#undef WALK_TOPIC_COUNT

// Every topic of the system, in the table's order.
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
WALK_TYPE_SUPPORT(LayerTelemetry)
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
