#pragma once
// Validation of what arrives over DDS, before any of it reaches a controller or a joint: non-finite
// values and physically impossible readings are rejected (and counted by the caller).
#include <string>

#include "walk_interfaces/topics.hpp"

namespace walk::runtime {

// "" when every field is finite and in range, else which field is not.
std::string check_sensor_state(const msg::SensorState& s);
std::string check_gait_reference(const msg::GaitReference& r);
std::string check_correction(const msg::Correction& c);

}  // namespace walk::runtime
