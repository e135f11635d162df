// walk_sim: the simulator process, the default sensor driver. Publishes walk/sensor/state and
// walk/sim/ground_truth per tick, consumes walk/commander/joint_command; tick protocol in README.md.
//   walk_sim [--name sim] [--config config/sim/sim.yaml] [--set key=value]... [--inactive]
#include <cstdio>

#include "dds_tick_sink.hpp"
#include "walk_kinematics/robot_model.hpp"

using namespace walk;
using namespace walk_sim::node;

int main(int argc, char** argv) {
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
    node.parameters().declare({"stiffness_scale", "", 0.2, 5.0, true, "factor on every joint's PD kp"},
                              [&] { return kp_scale; }, scale_setter(kp_scale));
    node.parameters().declare({"damping_scale", "", 0.2, 5.0, true, "factor on every joint's PD kd"},
                              [&] { return kd_scale; }, scale_setter(kd_scale));

    runtime::Inbox<msg::JointCommand> commands;
    runtime::Reader<msg::JointCommand> command_reader(
        node.dds(), topics::kJointCommand, runtime::QosProfile::kControlLoop, [&](const msg::JointCommand& c) {
          commands.push(c);
          node.loop().notify();
        });

    node.configured();
    driver.start(Clock::now());
    const double idle_s = config.timing == Timing::Realtime ? 0.25 * config.tick_period_s() : 0.01;
    bool readers_ready = config.start_after_readers == 0;
    const int code = node.spin([&] {
      commands.drain([&](const msg::JointCommand& c) { driver.on_command(c); });
      readers_ready = readers_ready || sink.sensor_readers() >= config.start_after_readers;
      driver.update(Clock::now(), node.active() && readers_ready);
      if (driver.finished()) node.loop().request_stop();
    }, idle_s);

    sink.flush();
    const double wall_s = driver.wall_time_since_first_command_s(Clock::now());
    const double simulated_s = driver.ticks_since_first_command() * config.tick_period_s();
    std::fprintf(stderr, "[%s] %.3f s simulated in %.3f s wall since the first command: real-time factor %.2f\n",
                 node.name().c_str(), simulated_s, wall_s, wall_s > 0.0 ? simulated_s / wall_s : 0.0);
    return node.state() == runtime::NodeState::STATE_ERROR ? 1 : code;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "walk_sim: %s\n", e.what());
    return 2;
  }
}
