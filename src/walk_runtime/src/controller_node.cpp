#include "walk_runtime/controller_node.hpp"

#include <optional>

#include "walk_runtime/fault_report.hpp"
#include "walk_runtime/input_checks.hpp"
#include "walk_runtime/node.hpp"
#include "walk_runtime/node_input.hpp"
#include "walk_runtime/node_main.hpp"
#include "walk_runtime/tick_buffer.hpp"

namespace walk::runtime {
namespace {

// The per-tick logic of a controller process, on the loop thread.
class ControllerLoop {
 public:
  ControllerLoop(NodeRuntime& node, ControllerAdapter& adapter)
      : node_(node),
        adapter_(adapter),
        writer_(node.dds(), topics::kCorrection),
        telemetry_writer_(node.dds(), topics::kLayerTelemetry),
        // One sensor driver, one planner: a second writer is dropped and counted (docs/topics.md).
        sensors_(node, topics::kSensorState, one_writer<msg::SensorState>()),
        references_(node, topics::kGaitReference, one_writer<msg::GaitReference>()) {
    node.add_dropped_inputs([this] { return sensors_.dropped() + references_.dropped(); });
    // No reset on (re)activation: a disabled layer keeps stepping with its error at zero, so its state
    // is the decayed correction; resetting it on enable would step the joint targets by what is left.
  }

  void on_wake() {
    references_.drain([this](const msg::GaitReference& r) { reference_by_tick_.put(r.stamp().tick(), r); });
    sensors_.drain([this](const msg::SensorState& s) { pending_sensor_ = s; });
    if (pending_sensor_) try_tick(*pending_sensor_);
  }

 private:
  void try_tick(const msg::SensorState& sensor) {
    const std::uint64_t tick = sensor.stamp().tick();
    if (has_last_ && tick == last_.stamp().tick()) {  // a re-sent tick: answer again
      writer_.write(last_);
      pending_sensor_.reset();
      return;
    }
    const msg::GaitReference* reference = reference_by_tick_.find(tick);
    if (reference == nullptr) return;  // wait for the reference of this tick
    pending_sensor_.reset();
    compute(sensor, *reference);
  }

  void compute(const msg::SensorState& sensor, const msg::GaitReference& reference) {
    std::string problem = check_sensor_state(sensor);
    if (problem.empty()) problem = check_gait_reference(reference);
    msg::Correction out = has_last_ ? last_ : msg::Correction{};
    if (problem.empty()) {
      if (needs_reset_) {
        adapter_.reset(sensor, reference);
        needs_reset_ = false;
      }
      // The first tick only sets the time base: the correction starts at zero.
      if (has_last_) {
        const double dt_s = sensor.stamp().time_s() - last_time_s_;
        adapter_.telemetry().values().clear();
        problem = adapter_.update(sensor, reference, dt_s, node_.active(), out);
      }
    }
    if (problem.empty() && has_last_) report_sensor_faults(adapter_.sensor_faults());
    if (!problem.empty()) {
      node_.count_rejected_input();
      node_.set_message("rejected input: " + problem);
      out = has_last_ ? last_ : msg::Correction{};
    }
    const bool computed = problem.empty() && has_last_;
    out.stamp(sensor.stamp());
    out.source(node_.name());
    writer_.write(out);
    if (computed) publish_telemetry(sensor);
    last_ = out;
    last_time_s_ = sensor.stamp().time_s();
    has_last_ = true;
    node_.record_tick(sensor.stamp().tick());
  }

  void publish_telemetry(const msg::SensorState& sensor) {
    msg::LayerTelemetry& telemetry = adapter_.telemetry();
    telemetry.stamp(sensor.stamp());
    telemetry.source(node_.name());
    telemetry.enabled(node_.active());
    telemetry_writer_.write(telemetry);
  }

  // Each fault item that appears is counted once (fault_report.hpp); the end of all clears the message.
  void report_sensor_faults(const std::string& faults) {
    if (faults == sensor_faults_) return;
    if (!faults.empty()) {
      node_.count_fault(new_fault_count(sensor_faults_, faults));
      node_.set_message("sensor fault: " + faults);
    } else {
      node_.set_message("sensor faults cleared (were: " + sensor_faults_ + ")");
    }
    sensor_faults_ = faults;
  }

  NodeRuntime& node_;
  ControllerAdapter& adapter_;
  std::string sensor_faults_;
  Writer<msg::Correction> writer_;
  Writer<msg::LayerTelemetry> telemetry_writer_;
  NodeInput<msg::SensorState> sensors_;
  NodeInput<msg::GaitReference> references_;
  TickBuffer<msg::GaitReference, 16> reference_by_tick_;
  std::optional<msg::SensorState> pending_sensor_;
  msg::Correction last_;
  double last_time_s_ = 0.0;
  bool has_last_ = false;
  bool needs_reset_ = true;  // the core starts from the first valid tick's measurements
};

// Attached for the node's whole run, detached before its loop is gone (also when configuring throws).
class StopperAttachment {
 public:
  StopperAttachment(LoopStopper* stopper, EventLoop& loop) : stopper_(stopper) {
    if (stopper_ != nullptr) stopper_->attach(loop);
  }
  ~StopperAttachment() {
    if (stopper_ != nullptr) stopper_->detach();
  }
  StopperAttachment(const StopperAttachment&) = delete;
  StopperAttachment& operator=(const StopperAttachment&) = delete;

 private:
  LoopStopper* stopper_;
};

}  // namespace

void ControllerAdapter::show(const char* name, double value) {
  if (telemetry_.values().size() >= kMaxTelemetryValues) return;
  msg::TelemetryValue shown;
  shown.name(name);
  shown.value(value);
  telemetry_.values().push_back(shown);
}

int run_controller_node(int argc, char** argv, const std::string& default_name, ControllerAdapter& adapter,
                        LoopStopper* stopper) {
  return run_node(argc, argv, default_name, msg::NodeRole::ROLE_CONTROLLER, [&](NodeRuntime& node) {
    const StopperAttachment attachment(stopper, node.loop());
    const auto cfg = node.load_config();
    adapter.configure(cfg, node.parameters());
    cfg.finish();
    ControllerLoop loop(node, adapter);
    node.configured();
    return node.spin([&] { loop.on_wake(); });
  });
}

}  // namespace walk::runtime
