#pragma once
// The simulator's live sensor-fault parameters (walkctl set sim fault_...): each edits one field of the
// injected SensorFaultConfig and hands the whole config to the simulation (docs/decisions.md).
#include <functional>

#include "walk_runtime/parameters.hpp"
#include "walk_sim/sensor_faults.hpp"

namespace walk_sim::node {

/// Declares the fault_* parameters on `table`, starting from `faults` (the config's). `apply` gets the
/// edited config after every change (the simulation's set_sensor_faults, and the status message).
void declare_fault_parameters(walk::runtime::ParameterTable& table, SensorFaultConfig& faults,
                              const std::function<void(const SensorFaultConfig&)>& apply);

}  // namespace walk_sim::node
