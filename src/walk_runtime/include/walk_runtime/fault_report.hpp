#pragma once
// A layer's sensor-fault text is a list of items ("r_B frozen, r_C noisy; r_ft spikes"); NodeStatus.faults
// counts the items that appear, not the times the text changes (a fault that clears while another
// stays is not a new fault).

#include <string>
#include <vector>

namespace walk::runtime {

/// The items of a fault text, split at ", " and "; " (walk_controllers/sensor_checks.hpp writes them so).
std::vector<std::string> fault_items(const std::string& faults);

/// How many items of `now` were not in `before`.
unsigned new_fault_count(const std::string& before, const std::string& now);

}  // namespace walk::runtime
