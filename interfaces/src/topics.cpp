#include "walk_interfaces/topics.hpp"

namespace walk::topics {

const std::array<TopicInfo, kTopicCount>& all() {
#define WALK_TOPIC_INFO(id, topic_name, Type, how) TopicInfo{topic_name, #Type, Delivery::how},
  static const std::array<TopicInfo, kTopicCount> table{{WALK_TOPIC_TABLE(WALK_TOPIC_INFO)}};
#undef WALK_TOPIC_INFO
  return table;
}

const TopicInfo* find(std::string_view topic) {
  for (const auto& info : all()) {
    if (info.topic == topic) return &info;
  }
  return nullptr;
}

}  // namespace walk::topics
