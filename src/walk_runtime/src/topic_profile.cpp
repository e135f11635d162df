#include "walk_runtime/topic_profile.hpp"

namespace walk::runtime {

QosProfile profile_for(const topics::TopicInfo& topic) {
  if (topic.topic == topics::kRequest || topic.topic == topics::kReply || topic.topic == topics::kWalkCommand ||
      topic.topic == topics::kLog) {
    return QosProfile::kEvent;
  }
  return topic.latched ? QosProfile::kState : QosProfile::kControlLoop;
}

}  // namespace walk::runtime
