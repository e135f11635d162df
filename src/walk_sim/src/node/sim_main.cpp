// walk_sim: the simulator process, the default sensor driver. Publishes walk/sensor/state and
// walk/sim/ground_truth per tick, consumes walk/commander/joint_command; tick protocol in README.md.
//   walk_sim [--name sim] [--config config/sim/sim.yaml] [--set key=value]... [--inactive]
#include <cstdio>
#include <thread>

#include "dds_tick_sink.hpp"
#include "fault_parameters.hpp"
#include "lockstep_gate.hpp"
#include "walk_kinematics/robot_model.hpp"

using namespace walk;
using namespace walk_sim::node;

int main(int argc, char** argv) {
  bool configured = false;  // exit 2 (configuration refused: not restarted) only before this
  try {
    runtime::NodeRuntime node(runtime::parse_node_args(argc, argv, "sim"));
    const SimNodeConfig config = load_sim_node_config(node.load_config());
    const auto model = walk_kinematics::RobotModel::loadUrdfFile(config.urdf_path);
    const auto sole = model.frame(model.requireFrame("r_sole")).parent_T_joint.translation();
    walk_sim::Simulation sim(config.urdf_path, config.sim);
    DdsTickSink sink(node, sim, config.snapshots);
    SimDriver driver(config, sim, standing_pose(config.stance, model), joint_ranges(model),
                     {sole.x(), sole.y(), sole.z()}, sink);

    double kp_scale = 1.0;
    double kd_scale = 1.0;
    const auto scale_setter = [&](double& target) {
      return [&](double value) {
        target = value;
        driver.set_gain_scales(kp_scale, kd_scale);
        return std::string();
      };
    };
    node.parameters().declare(
        {"stiffness_scale", "", 0.2, 5.0, true, "factor on every joint's PD kp"}, [&] { return kp_scale; },
        scale_setter(kp_scale));
    node.parameters().declare(
        {"damping_scale", "", 0.2, 5.0, true, "factor on every joint's PD kd"}, [&] { return kd_scale; },
        scale_setter(kd_scale));
    double compliance_scale = config.sim.compliance.scale;
    node.parameters().declare(
        {"compliance_scale", "", 0.0, 5.0, true,
         "structural compliance / its calibrated value (0 = rigid, at start only)"},
        [&] { return compliance_scale; },
        [&](double value) {
          if (config.sim.compliance.scale <= 0.0)
            return std::string("built rigid (compliance.scale 0): restart to add it");
          if (value <= 0.0) return std::string("0 (rigid) only at start: set compliance.scale 0 in the config");
          compliance_scale = value;
          sim.set_compliance_scale(value);
          return std::string();
        });
    // Injected sensor faults: the status message says what is injected (docs/decisions.md).
    const auto show_faults = [&] {
      const std::string injected = sim.sensor_faults().describe();
      node.set_message(injected.empty() ? "" : "injected faults: " + injected);
    };
    show_faults();
    walk_sim::SensorFaultConfig faults = config.sim.faults;
    walk_sim::node::declare_fault_parameters(node.parameters(), faults, [&](const walk_sim::SensorFaultConfig& f) {
      sim.set_sensor_faults(f);
      show_faults();
    });

    runtime::Inbox<msg::JointCommand> commands;
    // One commander: a second writer of joint commands is dropped and counted (docs/topics.md, Receivers).
    runtime::Reader<msg::JointCommand> command_reader(
        node.dds(), topics::kJointCommand, runtime::QosProfile::kControlLoop,
        [&](const msg::JointCommand& c) {
          commands.push(c);
          node.loop().notify();
        },
        {}, runtime::History::kWithHistory, runtime::Writers::kOnePerInstance);
    node.add_dropped_inputs([&] { return command_reader.dropped_samples() + commands.dropped(); });

    // Lockstep: the roll call before tick 0 and the recorder's back-pressure (lockstep_gate.hpp).
    const bool lockstep = config.timing == Timing::Lockstep;
    LockstepGate gate(node.name(),
                      {config.roll_call_timeout_s, config.roll_call_launcher_wait_s, config.recorder_window_ticks},
                      Clock::now());
    runtime::Inbox<msg::NodeStatus, 64> statuses;
    runtime::Inbox<msg::LauncherStatus, 8> tables;
    runtime::Inbox<msg::RecordProgress, 64> progress;
    const auto wake = [&] { node.loop().notify(); };
    runtime::Reader<msg::NodeStatus> status_reader(node.dds(), topics::kNodeStatus, runtime::QosProfile::kState,
                                                   [&](const msg::NodeStatus& s) { statuses.push(s), wake(); });
    runtime::Reader<msg::LauncherStatus> table_reader(node.dds(), topics::kLauncherStatus, runtime::QosProfile::kState,
                                                      [&](const msg::LauncherStatus& t) { tables.push(t), wake(); });
    runtime::Reader<msg::RecordProgress> progress_reader(
        node.dds(), topics::kRecordProgress, runtime::QosProfile::kControlLoop,
        [&](const msg::RecordProgress& p) { progress.push(p), wake(); });
    const auto recorders = [&] { return progress_reader.present_writers(); };
    const auto take_gate_inputs = [&] {
      statuses.drain([&](const msg::NodeStatus& s) { gate.roll().on_status(s); });
      tables.drain([&](const msg::LauncherStatus& t) { gate.roll().on_launcher(t); });
      progress.drain([&](const msg::RecordProgress& p) { gate.on_progress(p.stamp().tick()); });
    };

    node.configured();
    configured = true;
    bool started = false;
    const double idle_s = config.timing == Timing::Realtime ? 0.25 * config.tick_period_s() : 0.01;
    bool readers_ready = config.start_after_readers == 0;
    const int code = node.spin(
        [&] {
          take_gate_inputs();
          if (!started) {
            std::string why;
            if (lockstep && !gate.may_start(Clock::now(), recorders(), why)) return;
            if (!why.empty()) std::fprintf(stderr, "[%s] lockstep start: %s\n", node.name().c_str(), why.c_str());
            if (progress_reader.dds_alive_count() != recorders())  // the race writer_presence.hpp works around
              std::fprintf(stderr, "[%s] walk/record/progress: %d present writers, %d alive by DDS's count\n",
                           node.name().c_str(), recorders(), progress_reader.dds_alive_count());
            driver.start(Clock::now());
            started = true;
          }
          commands.drain([&](const msg::JointCommand& c) { driver.on_command(c); });
          readers_ready = readers_ready || sink.sensor_readers() >= config.start_after_readers;
          const bool may_step = !lockstep || gate.may_step(driver.tick(), recorders());
          driver.update(Clock::now(), node.active() && readers_ready, may_step);
          if (driver.finished()) node.loop().request_stop();
        },
        idle_s);

    // Lockstep: the recording holds the last tick before the simulator leaves (at most 5 s).
    const auto until = Clock::now() + std::chrono::seconds(5);
    while (lockstep && started && !gate.recorded(driver.tick(), recorders()) && Clock::now() < until) {
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
      take_gate_inputs();
    }
    sink.flush();
    const double wall_s = driver.wall_time_since_first_command_s(Clock::now());
    const double simulated_s = driver.ticks_since_first_command() * config.tick_period_s();
    std::fprintf(stderr, "[%s] %.3f s simulated in %.3f s wall since the first command: real-time factor %.2f\n",
                 node.name().c_str(), simulated_s, wall_s, wall_s > 0.0 ? simulated_s / wall_s : 0.0);
    return node.state() == runtime::NodeState::STATE_ERROR ? 1 : code;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "walk_sim: %s\n", e.what());
    return configured ? 1 : 2;
  }
}
