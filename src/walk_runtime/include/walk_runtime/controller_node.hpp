#pragma once
// The shape every feedback-controller process shares, made once: sensor tick k and gait reference
// tick k in, one Correction for tick k out (walk/control/correction). A controller is only its
// ControllerAdapter: the maths lives in a pure core class; the adapter converts messages to the core's
// inputs and back.
//
// Tick rules: tick k is computed once both inputs for k are in. A repeated sensor tick (the lockstep
// simulator re-sends while it waits) re-sends the correction already computed for it. Invalid inputs
// (NaN, out of range) are rejected and counted, and the previous correction is sent again for tick k.
// Inactive (walkctl disable NAME): the adapter runs with its error forced to zero, so the correction
// decays smoothly to zero instead of jumping. Each computed tick the layer's telemetry (what its law saw
// and did, as named numbers) follows the correction on walk/control/telemetry, for the recording.
#include <string>

#include "walk_config/config_reader.hpp"
#include "walk_interfaces/topics.hpp"
#include "walk_runtime/event_loop.hpp"
#include "walk_runtime/parameters.hpp"

namespace walk::runtime {

inline constexpr std::size_t kMaxTelemetryValues = 32;  // the bound of LayerTelemetry.values (walk_msgs.idl)

class ControllerAdapter {
 public:
  virtual ~ControllerAdapter() = default;
  // Reads the controller's config (validated; unknown keys rejected by the caller) and declares its
  // live parameters. Throws config::ConfigError on bad config.
  virtual void configure(const config::ConfigReader& cfg, ParameterTable& parameters) = 0;
  // On activation: start from the measured state so nothing jumps.
  virtual void reset(const msg::SensorState& sensor, const msg::GaitReference& reference) = 0;
  // One tick. Fills out.feet() and out.com_offset(). Returns "" or why the inputs were refused.
  virtual std::string update(const msg::SensorState& sensor, const msg::GaitReference& reference, double dt_s,
                             bool enabled, msg::Correction& out) = 0;
  // The sensor faults the layer detected and works around after the last update, "" when none (e.g.
  // "r_B frozen"). The shell counts each new report as a fault and shows it as the status message.
  virtual std::string sensor_faults() const { return ""; }

  // What update() showed of the law this tick; the shell publishes it on walk/control/telemetry after
  // the correction and clears it before the next update.
  msg::LayerTelemetry& telemetry() { return telemetry_; }

 protected:
  // Shows one named number of the law this tick (an error, a state, an output; SI, the unit in the
  // name: "du_left_m"). At most 32 a tick; more are not shown.
  void show(const char* name, double value);

 private:
  msg::LayerTelemetry telemetry_;
};

// Runs a controller process until SIGINT/SIGTERM (or `stopper`'s request, for a node of a component
// container); returns the exit code (2 on bad arguments/config, 0 on a requested stop).
int run_controller_node(int argc, char** argv, const std::string& default_name, ControllerAdapter& adapter,
                        LoopStopper* stopper = nullptr);

}  // namespace walk::runtime
