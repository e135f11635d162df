#pragma once
// The three QoS profiles of the system; writers and readers of a topic always use the same one, so
// they always match (a reader asking for more than a writer offers would silently never connect).
namespace walk::runtime {

enum class QosProfile {
  // Per-tick data (sensor state, reference, corrections, joint command): RELIABLE, KEEP_LAST
  // kControlLoopHistoryDepth, VOLATILE, a deadline, AUTOMATIC liveliness so a dead writer is noticed
  // within the lease.
  kControlLoop,
  // Latched state (node status, launcher status): RELIABLE + TRANSIENT_LOCAL on both ends, so a late
  // joiner (walkctl, the recorder) gets the current value at once.
  kState,
  // One-off events (requests, replies, walk commands): RELIABLE, VOLATILE, a deep queue.
  kEvent,
};

// Control-loop deadline and liveliness lease [s]: generous, because a lockstep simulation may run
// slower than real time on a loaded machine; the commander's own per-tick deadline is separate.
inline constexpr double kControlDeadline_s = 1.0;
inline constexpr double kLivelinessLease_s = 0.5;
inline constexpr int kControlLoopHistoryDepth = 32;
inline constexpr double kReliableHeartbeatPeriod_s = 0.1;  // RTPS heartbeat of reliable writers
inline constexpr double kDiscoveryAnnouncement_s = 0.5;    // participant announcements
inline constexpr int kMaxInstances = 256;                  // nodes per keyed state topic (NodeStatus)

}  // namespace walk::runtime
