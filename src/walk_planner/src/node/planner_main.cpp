// walk_planner: the walking pattern as a process. When sensor tick k arrives it publishes the gait
// reference for tick k+1 (and for k itself the first time), so the reference is already there when
// the controllers and the commander get tick k+1: a tick crosses three DDS hops, not four. Walk commands
// (walkctl walk start|stop|step-length X) are applied at the top of the next tick. `auto_start_s`
// starts the walk by itself at that time (for scripted experiments). Disabling the planner
// (walkctl disable planner) is a stop: the current step ends and the robot comes to rest.
#include <cmath>
#include <cstdio>

#include "planner_messages.hpp"
#include "walk_config/robot_description_key.hpp"
#include "walk_planner/planner_keys.hpp"
#include "walk_planner/walking_pattern.hpp"
#include "walk_runtime/node_input.hpp"
#include "walk_runtime/node_main.hpp"

using namespace walk;

namespace {

class PlannerLoop {
 public:
  PlannerLoop(runtime::NodeRuntime& node, const walk_planner::GaitConfig& gait, double auto_start_s)
      : node_(node),
        pattern_(gait),
        auto_start_s_(auto_start_s),
        writer_(node.dds(), topics::kGaitReference),
        // One sensor driver: a second writer's ticks are dropped and counted (docs/topics.md).
        sensors_(node, topics::kSensorState, runtime::one_writer<msg::SensorState>()),
        commands_(node, topics::kWalkCommand) {
    node.on_deactivate([this] { stop_requested_ = true; });
    node.add_dropped_inputs([this] { return sensors_.dropped(); });
  }

  void on_wake() {
    sensors_.drain([this](const msg::SensorState& s) { on_sensor(s); });
  }

 private:
  void on_sensor(const msg::SensorState& sensor) {
    const std::uint64_t tick = sensor.stamp().tick();
    const double time_s = sensor.stamp().time_s();
    if (!std::isfinite(time_s) || (started_ && tick < last_tick_)) {
      node_.count_rejected_input();
      return;
    }
    if (!started_) {
      t0_s_ = time_s;
      period_s_ = 0.0;
      publish(tick, time_s);
    } else if (tick == last_tick_) {
      publish(tick + 1, time_s + period_s_);  // a re-sent tick: send again
      return;
    } else {
      period_s_ = (time_s - last_time_s_) / static_cast<double>(tick - last_tick_);
    }
    started_ = true;
    last_tick_ = tick;
    last_time_s_ = time_s;
    apply_commands(time_s - t0_s_);
    publish(tick + 1, time_s + period_s_);
    node_.record_tick(tick);
  }

  void apply_commands(double now_s) {
    if (auto_start_s_ >= 0.0 && !auto_started_ && now_s >= auto_start_s_) {
      auto_started_ = true;
      report("auto start", pattern_.start(now_s));
    }
    if (stop_requested_) {
      stop_requested_ = false;
      report("stop (planner disabled)", pattern_.stop(now_s));
    }
    commands_.drain([&](const msg::WalkCommand& c) {
      switch (c.kind()) {
        case msg::WalkCommandKind::WALK_START: report("start", pattern_.start(now_s)); break;
        case msg::WalkCommandKind::WALK_STOP: report("stop", pattern_.stop(now_s)); break;
        case msg::WalkCommandKind::WALK_SET_STEP_LENGTH:
          report("step length", pattern_.set_step_length(now_s, c.step_length_m()));
          break;
      }
    });
  }

  void report(const char* what, walk_planner::CommandStatus status) {
    node_.set_message(std::string(what) + ": " + walk_planner::to_string(status));
    std::fprintf(stderr, "[%s] %s: %s\n", node_.name().c_str(), what, walk_planner::to_string(status));
  }

  void publish(std::uint64_t tick, double time_s) {
    walk_planner::to_message(pattern_.sample(time_s - t0_s_), tick, time_s, reference_);
    writer_.write(reference_);
  }

  runtime::NodeRuntime& node_;
  walk_planner::WalkingPattern pattern_;
  double auto_start_s_;
  runtime::Writer<msg::GaitReference> writer_;
  runtime::NodeInput<msg::SensorState> sensors_;
  runtime::NodeInput<msg::WalkCommand> commands_;
  msg::GaitReference reference_;
  bool started_ = false;
  bool auto_started_ = false;
  bool stop_requested_ = false;
  std::uint64_t last_tick_ = 0;
  double last_time_s_ = 0.0;
  double t0_s_ = 0.0;
  double period_s_ = 0.0;
};

}  // namespace

int main(int argc, char** argv) {
  return runtime::run_node(argc, argv, "planner", msg::NodeRole::ROLE_PLANNER, [](runtime::NodeRuntime& node) {
    const auto cfg = node.load_config();
    walk_planner::PlannerKeys keys;
    config::read_params(cfg, walk_planner::PlannerKeys::describe(), keys);
    const auto robot = walk_kinematics::load_robot_description(walk::config::robot_description_path(cfg));
    const auto gait = walk_planner::gait_config_from(cfg.section("gait"), robot);
    cfg.finish();
    PlannerLoop loop(node, gait, keys.auto_start_s);
    node.configured();
    return node.spin([&] { loop.on_wake(); });
  });
}
