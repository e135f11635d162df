// walk_sim_hold_commander: a test fixture standing in for the joint commander. Answers every
// SensorState tick k (re-publishes included: a duplicate means "resend") with JointCommand k = the
// initial pose of the same sim config. Optionally injects one NaN and one out-of-range command.
//   walk_sim_hold_commander --set sim_config=config/sim/sim.yaml [--set nan_at_tick=100]
//                           [--set out_of_limit_at_tick=200]
#include <cmath>
#include <cstdio>
#include <limits>

#include "initial_pose.hpp"
#include "walk_runtime/node.hpp"

using namespace walk;
using namespace walk_sim::node;

int main(int argc, char** argv) {
  try {
    runtime::NodeRuntime node(runtime::parse_node_args(argc, argv, "hold_commander"));
    const auto cfg = node.load_config();
    const std::string sim_config = cfg.text_or("sim_config", "config/sim/sim.yaml");
    const int nan_at_tick = cfg.integer_or("nan_at_tick", -1, -1, 1 << 30);
    const int out_of_limit_at_tick = cfg.integer_or("out_of_limit_at_tick", -1, -1, 1 << 30);
    cfg.finish();
    const SimNodeConfig sim = load_sim_node_config(config::ConfigReader::load(sim_config));
    const auto model = walk_kinematics::RobotModel::loadUrdfFile(sim.urdf_path);
    const JointArray pose = standing_pose(sim.stance, model);
    const double knee_beyond_limit = model.jointLimits(3).upper_rad + 0.2;

    runtime::Writer<msg::JointCommand> writer(node.dds(), topics::kJointCommand, runtime::QosProfile::kControlLoop);
    runtime::Inbox<msg::SensorState> inbox;
    runtime::Reader<msg::SensorState> reader(node.dds(), topics::kSensorState, runtime::QosProfile::kControlLoop,
                                             [&](const msg::SensorState& s) {
                                               inbox.push(s);
                                               node.loop().notify();
                                             });
    node.configured();
    msg::JointCommand command;
    return node.spin([&] {
      inbox.drain([&](const msg::SensorState& s) {
        const auto tick = static_cast<long long>(s.stamp().tick());
        command.stamp(s.stamp());
        command.position(pose);
        if (tick == nan_at_tick) command.position()[3] = std::numeric_limits<double>::quiet_NaN();
        if (tick == out_of_limit_at_tick) command.position()[9] = knee_beyond_limit;
        writer.write(command);
        node.record_tick(s.stamp().tick());
      });
    }, 0.1);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "walk_sim_hold_commander: %s\n", e.what());
    return 2;
  }
}
