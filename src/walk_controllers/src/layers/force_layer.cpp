// walk_force_layer: foot-length controller, force layer (paper eqs. 1-3, Kajita 2010). Measured vertical
// ankle forces against the planner's split of the weight; the output dz lowers the left ankle by dz/2
// and raises the right by dz/2.
#include "walk_control/foot_force_controller.hpp"
#include "walk_controllers/bind_params.hpp"
#include "walk_controllers/layers.hpp"
#include "walk_controllers/sensor_checks.hpp"
#include "walk_controllers/sensor_inputs.hpp"
#include "walk_runtime/controller_node.hpp"

namespace {

class ForceLayer : public walk::runtime::ControllerAdapter {
 public:
  void configure(const walk::config::ConfigReader& cfg, walk::runtime::ParameterTable& parameters) override {
    walk_controllers::configure_controller(controller_, cfg, parameters);
    // The robot's mass for the spike check (sum of Fz against the accelerometer), from `urdf`: the
    // description's, the mass the planner splits between the feet.
    const auto robot = walk_kinematics::describe_robot(walk_controllers::robot_model_from(cfg));
    forces_ = walk_controllers::ForceScreening(robot.total_mass_kg);
  }
  void reset(const walk::msg::SensorState&, const walk::msg::GaitReference&) override {
    controller_.reset();
    forces_.reset();
  }
  std::string update(const walk::msg::SensorState& sensor, const walk::msg::GaitReference& reference, double dt_s,
                     bool enabled, walk::msg::Correction& out) override {
    walk_control::FootForceInput input;
    input.desired_fz_n = {reference.desired_force_z()[0], reference.desired_force_z()[1]};
    const auto screened = forces_.fz_n(sensor, reference, dt_s);  // a spike held at the last accepted value
    // hold_ft_spikes is off by default: the check also fires while a healthy robot stumbles on an obstacle
    // (the pelvis accelerometer is not the CoM's acceleration), and holding good readings then changes the
    // paper's law. Spikes are detected and reported either way.
    input.measured_fz_n = controller_.params().hold_ft_spikes ? screened : walk_controllers::measured_fz(sensor);
    input.enabled = enabled;
    const auto result = controller_.update(input, dt_s);
    for (std::size_t f = 0; f < 2; ++f) out.feet()[f].ankle_dz(result.ankle_dz_m[f]);
    // Eq. (1)-(3): desired and measured foot forces, the difference the law integrates, dz.
    show("fd_right_n", input.desired_fz_n[0]);
    show("fd_left_n", input.desired_fz_n[1]);
    show("fm_right_n", input.measured_fz_n[0]);
    show("fm_left_n", input.measured_fz_n[1]);
    show("dz_m", result.dz_m);
    return walk_controllers::refusal(result.status, "force layer");
  }
  std::string sensor_faults() const override { return forces_.faults(); }

 private:
  walk_control::FootForceController controller_;
  walk_controllers::ForceScreening forces_;
};

}  // namespace

namespace walk_controllers {

std::unique_ptr<walk::runtime::ControllerAdapter> make_force_layer() { return std::make_unique<ForceLayer>(); }

}  // namespace walk_controllers
