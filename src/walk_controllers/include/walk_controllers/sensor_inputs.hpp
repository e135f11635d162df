#pragma once
// Wire messages -> the inputs the walk_control cores take (shared by the four layer processes).
#include "walk_control/bump_geometry.hpp"
#include <string>

#include "walk_control/foot.hpp"
#include "walk_interfaces/topics.hpp"

namespace walk_controllers {

walk_control::PerFoot<walk_control::BumpReading> bump_readings(const walk::msg::SensorState& sensor);
walk_control::GaitPhase gait_phase(const walk::msg::GaitReference& reference);
walk_control::PerFoot<double> measured_fz(const walk::msg::SensorState& sensor);
// What a layer process reports for a core's update status: "" when the inputs were used (or the layer
// is disabled and decaying), else why they were refused.
std::string refusal(walk_control::UpdateStatus status, const char* layer);

}  // namespace walk_controllers
