#pragma once
// SensorSample / GroundTruth of the core -> the wire types of walk/sensor/state and
// walk/sim/ground_truth (interfaces/idl/walk_msgs.idl). No allocation: both are fixed-size types.
#include <cstdint>

#include "walk_interfaces/topics.hpp"
#include "walk_sim/sensor_sample.hpp"

namespace walk_sim::node {

void to_message(const SensorSample& sample, const walk::msg::TickStamp& stamp, walk::msg::SensorState& out);

/// `sole_in_foot_m`: the sole centre in the ankle frame (0, 0, -0.055 for Surena V). The core's contact
/// torque is about the ankle origin; the wire carries it about the sole centre (world axes).
void to_message(const GroundTruth& truth, const walk::msg::TickStamp& stamp, const Vec3& sole_in_foot_m,
                walk::msg::GroundTruth& out);

}  // namespace walk_sim::node
