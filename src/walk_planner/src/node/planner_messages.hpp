#pragma once
// The planner process's conversions: YAML -> GaitConfig, GaitSample -> msg::GaitReference.
#include "walk_config/config_reader.hpp"
#include "walk_interfaces/topics.hpp"
#include "walk_planner/gait_config.hpp"
#include "walk_planner/gait_sample.hpp"

namespace walk_planner {

// Reads the gait: section of a planner config (every key optional, defaults from GaitConfig); the
// robot's numbers come from its description, not from the gait.
GaitConfig gait_config_from(const walk::config::ConfigReader& gait, const walk_kinematics::RobotDescription& robot);
void to_message(const GaitSample& sample, std::uint64_t tick, double time_s, walk::msg::GaitReference& out);

}  // namespace walk_planner
