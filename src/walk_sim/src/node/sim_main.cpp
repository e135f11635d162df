// walk_sim: the simulator process, the default sensor driver. Publishes walk/sensor/state and
// walk/sim/ground_truth per tick, consumes walk/commander/joint_command; tick protocol in README.md.
//   walk_sim [--name sim] [--config config/sim/sim.yaml] [--set key=value]... [--inactive]
// A configuration error throws before node.configured(): run_node reports it as the node's error
// state and exits 2 (the launcher does not restart it).
#include <cstdio>

#include "fault_parameters.hpp"
#include "mujoco_backend.hpp"
#include "walk_kinematics/robot_model.hpp"
#include "walk_runtime/driver_process.hpp"
#include "walk_runtime/node_main.hpp"

using namespace walk;
using namespace walk_sim::node;

namespace {

walk_sim::Vec3 sole_in_foot(const walk_kinematics::RobotModel& model) {
  const auto sole = model.frame(model.require_frame("r_sole")).parent_T_joint.translation();
  return {sole.x(), sole.y(), sole.z()};
}

// The simulator is the tick driver's shell (walk_runtime/driver_process.hpp) over the MuJoCo back-end, with
// the simulation's own live parameters: PD gain scales, structural compliance, injected sensor faults.
class SimProcess {
 public:
  SimProcess(runtime::NodeRuntime& node, const SimNodeConfig& config)
      : node_(node),
        config_(config),
        model_(walk_kinematics::RobotModel::load_urdf_file(config.urdf_path)),
        sim_(config.urdf_path, config.sim),
        backend_(config, sim_, standing_pose(config.stance, model_), sole_in_foot(model_), node.name()),
        driver_(node, config.driver, backend_, joint_ranges(model_)),
        compliance_scale_(config.sim.compliance.scale),
        faults_(config.sim.faults) {
    declare_gain_parameters();
    declare_compliance_parameter();
    show_faults();
    declare_fault_parameters(node.parameters(), faults_, [this](const walk_sim::SensorFaultConfig& f) {
      sim_.set_sensor_faults(f);
      show_faults();
    });
  }

  int run() { return driver_.run(); }

 private:
  void declare_gain_parameters() {
    const auto scale_setter = [this](double& target) {
      return [this, &target](double value) {
        target = value;
        backend_.set_gain_scales(kp_scale_, kd_scale_);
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

  runtime::NodeRuntime& node_;
  const SimNodeConfig config_;
  const walk_kinematics::RobotModel model_;
  walk_sim::Simulation sim_;
  MujocoBackend backend_;
  runtime::DriverProcess driver_;
  double kp_scale_ = 1.0;
  double kd_scale_ = 1.0;
  double compliance_scale_;
  walk_sim::SensorFaultConfig faults_;
};

}  // namespace

int main(int argc, char** argv) {
  return runtime::run_node(argc, argv, "sim", msg::NodeRole::ROLE_DRIVER, [](runtime::NodeRuntime& node) {
    SimProcess sim(node, load_sim_node_config(node.load_config()));
    node.configured();
    return sim.run();
  });
}
