// walk_sim: the simulator process, the default sensor driver. Publishes walk/sensor/state and
// walk/sim/ground_truth per tick, consumes walk/commander/joint_command; tick protocol in README.md.
//   walk_sim [--name sim] [--config config/sim/sim.yaml] [--set key=value]... [--inactive]
// A configuration error throws before node.configured(): run_node reports it as the node's error
// state and exits 2 (the launcher does not restart it).
#include <cstdio>
#include <thread>

#include "dds_tick_sink.hpp"
#include "fault_parameters.hpp"
#include "lockstep_gate.hpp"
#include "walk_kinematics/robot_model.hpp"
#include "walk_runtime/node_main.hpp"

using namespace walk;
using namespace walk_sim::node;

namespace {

walk_sim::Vec3 sole_in_foot(const walk_kinematics::RobotModel& model) {
  const auto sole = model.frame(model.require_frame("r_sole")).parent_T_joint.translation();
  return {sole.x(), sole.y(), sole.z()};
}

class SimProcess {
 public:
  SimProcess(runtime::NodeRuntime& node, const SimNodeConfig& config)
      : node_(node),
        config_(config),
        model_(walk_kinematics::RobotModel::load_urdf_file(config.urdf_path)),
        sim_(config.urdf_path, config.sim),
        sink_(node, sim_, config.snapshots),
        driver_(config, sim_, standing_pose(config.stance, model_), joint_ranges(model_), sole_in_foot(model_), sink_),
        compliance_scale_(config.sim.compliance.scale),
        faults_(config.sim.faults),
        // One commander: a second writer of joint commands is dropped and counted (docs/topics.md, Receivers).
        command_reader_(
            node.dds(), topics::kJointCommand, [this](const msg::JointCommand& c) { commands_.push(c), wake(); }, {},
            runtime::History::kWithHistory, runtime::Writers::kOnePerInstance),
        // Lockstep: the roll call before tick 0 and the recorder's back-pressure (lockstep_gate.hpp).
        gate_(node.name(), {config.roll_call_timeout_s, config.roll_call_launcher_wait_s, config.recorder_window_ticks},
              Clock::now()),
        status_reader_(node.dds(), topics::kNodeStatus,
                       [this](const msg::NodeStatus& s) { statuses_.push(s), wake(); }),
        table_reader_(node.dds(), topics::kLauncherStatus,
                      [this](const msg::LauncherStatus& t) { tables_.push(t), wake(); }),
        progress_reader_(node.dds(), topics::kRecordProgress,
                         [this](const msg::RecordProgress& p) { progress_.push(p), wake(); }) {
    declare_gain_parameters();
    declare_compliance_parameter();
    show_faults();
    declare_fault_parameters(node.parameters(), faults_, [this](const walk_sim::SensorFaultConfig& f) {
      sim_.set_sensor_faults(f);
      show_faults();
    });
    node.add_dropped_inputs([this] { return command_reader_.dropped_samples() + commands_.dropped(); });
  }

  int run() {
    const double idle_s = config_.timing == Timing::kRealtime ? 0.25 * config_.tick_period_s() : 0.01;
    const int code = node_.spin([this] { on_wake(); }, idle_s);
    wait_for_recording();
    sink_.flush();
    const double wall_s = driver_.wall_time_since_first_command_s(Clock::now());
    const double simulated_s = driver_.ticks_since_first_command() * config_.tick_period_s();
    std::fprintf(stderr, "[%s] %.3f s simulated in %.3f s wall since the first command: real-time factor %.2f\n",
                 node_.name().c_str(), simulated_s, wall_s, wall_s > 0.0 ? simulated_s / wall_s : 0.0);
    return node_.state() == runtime::NodeState::STATE_ERROR ? 1 : code;
  }

 private:
  void wake() { node_.loop().notify(); }
  bool lockstep() const { return config_.timing == Timing::kLockstep; }
  int recorders() const { return progress_reader_.present_writers(); }

  void declare_gain_parameters() {
    const auto scale_setter = [this](double& target) {
      return [this, &target](double value) {
        target = value;
        driver_.set_gain_scales(kp_scale_, kd_scale_);
        return std::string();
      };
    };
    node_.parameters().declare(
        {"stiffness_scale", "", 0.2, 5.0, true, "factor on every joint's PD kp"}, [this] { return kp_scale_; },
        scale_setter(kp_scale_));
    node_.parameters().declare(
        {"damping_scale", "", 0.2, 5.0, true, "factor on every joint's PD kd"}, [this] { return kd_scale_; },
        scale_setter(kd_scale_));
  }

  void declare_compliance_parameter() {
    node_.parameters().declare(
        {"compliance_scale", "", 0.0, 5.0, true,
         "structural compliance / its calibrated value (0 = rigid, at start only)"},
        [this] { return compliance_scale_; },
        [this](double value) {
          if (config_.sim.compliance.scale <= 0.0)
            return std::string("built rigid (compliance.scale 0): restart to add it");
          if (value <= 0.0) return std::string("0 (rigid) only at start: set compliance.scale 0 in the config");
          compliance_scale_ = value;
          sim_.set_compliance_scale(value);
          return std::string();
        });
  }

  // Injected sensor faults: the status message says what is injected (docs/decisions.md).
  void show_faults() {
    const std::string injected = sim_.sensor_faults().describe();
    node_.set_message(injected.empty() ? "" : "injected faults: " + injected);
  }

  void take_gate_inputs() {
    statuses_.drain([this](const msg::NodeStatus& s) { gate_.roll().on_status(s); });
    tables_.drain([this](const msg::LauncherStatus& t) { gate_.roll().on_launcher(t); });
    progress_.drain([this](const msg::RecordProgress& p) { gate_.on_progress(p.stamp().tick()); });
  }

  // Tick 0 goes out once the lockstep roll call is complete (or timed out, said why), at once otherwise.
  bool start_if_ready() {
    std::string why;
    if (lockstep() && !gate_.may_start(Clock::now(), recorders(), why)) return false;
    if (!why.empty()) std::fprintf(stderr, "[%s] lockstep start: %s\n", node_.name().c_str(), why.c_str());
    if (progress_reader_.dds_alive_count() != recorders())  // the race writer_presence.hpp works around
      std::fprintf(stderr, "[%s] walk/record/progress: %d present writers, %d alive by DDS's count\n",
                   node_.name().c_str(), recorders(), progress_reader_.dds_alive_count());
    driver_.start(Clock::now());
    return true;
  }

  void on_wake() {
    take_gate_inputs();
    if (!started_ && !(started_ = start_if_ready())) return;
    commands_.drain([this](const msg::JointCommand& c) { driver_.on_command(c); });
    readers_ready_ = readers_ready_ || sink_.sensor_readers() >= config_.start_after_readers;
    const bool may_step = !lockstep() || gate_.may_step(driver_.tick(), recorders());
    driver_.update(Clock::now(), node_.active() && readers_ready_, may_step);
    if (driver_.finished()) node_.loop().request_stop();
  }

  // Lockstep: the recording holds the last tick before the simulator leaves (at most 5 s).
  void wait_for_recording() {
    const auto until = Clock::now() + std::chrono::seconds(5);
    while (lockstep() && started_ && !gate_.recorded(driver_.tick(), recorders()) && Clock::now() < until) {
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
      take_gate_inputs();
    }
  }

  runtime::NodeRuntime& node_;
  const SimNodeConfig config_;
  const walk_kinematics::RobotModel model_;
  walk_sim::Simulation sim_;
  DdsTickSink sink_;
  SimDriver driver_;
  double kp_scale_ = 1.0;
  double kd_scale_ = 1.0;
  double compliance_scale_;
  walk_sim::SensorFaultConfig faults_;
  runtime::Inbox<msg::JointCommand> commands_;
  runtime::Reader<msg::JointCommand> command_reader_;
  LockstepGate gate_;
  runtime::Inbox<msg::NodeStatus, 64> statuses_;
  runtime::Inbox<msg::LauncherStatus, 8> tables_;
  runtime::Inbox<msg::RecordProgress, 64> progress_;
  runtime::Reader<msg::NodeStatus> status_reader_;
  runtime::Reader<msg::LauncherStatus> table_reader_;
  runtime::Reader<msg::RecordProgress> progress_reader_;
  bool started_ = false;
  bool readers_ready_ = config_.start_after_readers == 0;
};

}  // namespace

int main(int argc, char** argv) {
  return runtime::run_node(argc, argv, "sim", msg::NodeRole::ROLE_DRIVER, [](runtime::NodeRuntime& node) {
    SimProcess sim(node, load_sim_node_config(node.load_config()));
    node.configured();
    return sim.run();
  });
}
