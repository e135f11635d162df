#pragma once
// The three QoS profiles of the system, one per topics::Delivery (the topic table says which a topic
// uses; walk_interfaces/topics.hpp describes each): writers and readers of a topic always use the same
// one, so they always match.
#include "walk_interfaces/topics.hpp"

namespace walk::runtime {

using QosProfile = walk::topics::Delivery;

// Control-loop deadline and liveliness lease [s]: generous, because a lockstep simulation may run
// slower than real time on a loaded machine; the commander's own per-tick deadline is separate.
inline constexpr double kControlDeadline_s = 1.0;
inline constexpr double kLivelinessLease_s = 0.5;
inline constexpr int kControlLoopHistoryDepth = 32;
inline constexpr double kReliableHeartbeatPeriod_s = 0.1;  // RTPS heartbeat of reliable writers
inline constexpr double kDiscoveryAnnouncement_s = 0.5;    // participant announcements
inline constexpr int kMaxInstances = 256;                  // nodes per keyed state topic (NodeStatus)

}  // namespace walk::runtime
