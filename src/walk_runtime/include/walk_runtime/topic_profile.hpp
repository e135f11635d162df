#pragma once
// The QoS profile every writer of a topic uses, so that any reader (walkctl, the recorder, the player)
// subscribes to a topic by name with a profile that matches.
#include "walk_interfaces/topics.hpp"
#include "walk_runtime/qos.hpp"

namespace walk::runtime {

QosProfile profile_for(const topics::TopicInfo& topic);

}  // namespace walk::runtime
