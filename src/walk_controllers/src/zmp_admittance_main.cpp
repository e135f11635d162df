// walk_zmp_admittance: ZMP-CoM admittance (paper eqs. 13-15, Choi 2007). The measured ZMP comes from
// both ankle F/T sensors, the measured CoM from the kinematic state estimator (encoders + IMU, anchored
// at the support foot: where the plan put it, or where an early touchdown held it, as the commander
// holds it); the output is a CoM offset, the integral of u = -kp e_zmp + kc e_com.
#include <memory>
#include <optional>

#include "walk_control/touchdown_hold.hpp"
#include "walk_control/zmp_com_admittance.hpp"
#include "walk_control/zmp_estimator.hpp"
#include "walk_controllers/bind_params.hpp"
#include "walk_controllers/kinematic_state_estimator.hpp"
#include "walk_controllers/sensor_checks.hpp"
#include "walk_controllers/sensor_inputs.hpp"
#include "walk_runtime/controller_node.hpp"

namespace {

Eigen::Vector3d vec(const walk::msg::Vector3& v) { return {v.x(), v.y(), v.z()}; }

class ZmpAdmittance : public walk::runtime::ControllerAdapter {
 public:
  void configure(const walk::config::ConfigReader& cfg, walk::runtime::ParameterTable& parameters) override {
    model_ = std::make_unique<walk_kinematics::RobotModel>(walk_controllers::robot_model_from(cfg));
    estimator_ = std::make_unique<walk_controllers::KinematicStateEstimator>(*model_);
    walk_control::ZmpEstimatorConfig zmp;
    zmp.sole_depth_m = walk_kinematics::describe_robot(*model_).sole_depth_m;
    zmp_estimator_.emplace(zmp);
    touchdown_hold_ = walk_control::TouchdownHold({cfg.flag_or("touchdown_hold", true)});
    controller_ = walk_control::ZmpComAdmittance(walk_controllers::params_from_config<walk_control::ZmpComParams>(cfg));
    walk_controllers::declare_params(parameters, controller_);
  }
  void reset(const walk::msg::SensorState&, const walk::msg::GaitReference&) override {
    controller_.reset();
    touchdown_hold_.reset();
    imu_.reset();
  }
  std::string update(const walk::msg::SensorState& sensor, const walk::msg::GaitReference& reference, double dt_s,
                     bool enabled, walk::msg::Correction& out) override {
    auto kinematic = walk_controllers::kinematic_input(sensor, reference);
    hold_support_feet(kinematic, sensor, reference);
    const auto state = estimator_->estimate(kinematic);
    imu_.update(sensor, dt_s);  // the CoM estimate leans with the IMU: report a drifting one

    walk_control::PerFoot<walk_control::FootWrench> wrenches{};
    for (std::size_t f = 0; f < 2; ++f) {
      wrenches[f].force_in_ankle_n = vec(sensor.feet()[f].ankle_wrench().force());
      wrenches[f].moment_in_ankle_nm = vec(sensor.feet()[f].ankle_wrench().torque());
      wrenches[f].ankle_in_world = state.ankle_in_world[f];
    }
    const auto zmp = zmp_estimator_->estimate(wrenches);

    walk_control::ZmpComInput input;
    input.desired_zmp_xy = vec(reference.zmp()).head<2>();
    input.measured_zmp_xy = zmp.zmp_in_world.head<2>();
    input.measured_zmp_valid = zmp.valid;
    input.desired_com_xy = vec(reference.com()).head<2>();
    input.measured_com_xy = state.com_in_world.head<2>();
    input.measured_com_valid = true;
    input.enabled = enabled;
    const auto result = controller_.update(input, dt_s);
    show_law(input, result);
    out.com_offset().x(result.com_offset_xy_m.x());
    out.com_offset().y(result.com_offset_xy_m.y());
    out.com_offset().z(0.0);
    return walk_controllers::refusal(result.status, "ZMP-CoM admittance");
  }
  std::string sensor_faults() const override { return imu_.faults(); }

 private:
  // A foot the commander holds where it touched down early is anchored there, not at its plan.
  void hold_support_feet(walk_controllers::KinematicInput& kinematic, const walk::msg::SensorState& sensor,
                         const walk::msg::GaitReference& reference) {
    walk_control::PerFoot<Eigen::Vector2d> planned_xy;
    for (std::size_t f = 0; f < 2; ++f) planned_xy[f] = kinematic.planned_ankle_in_world[f].head<2>();
    const auto& offsets = touchdown_hold_.update(planned_xy, walk_controllers::planned_contact(reference),
                                                 walk_controllers::measured_fz(sensor));
    for (std::size_t f = 0; f < 2; ++f) kinematic.planned_ankle_in_world[f].head<2>() += offsets[f];
    show("held_right_x_m", offsets[0].x());
    show("held_left_x_m", offsets[1].x());
  }

  // Eq. (13)-(15): desired and measured ZMP and CoM (world xy), u and the offset.
  void show_law(const walk_control::ZmpComInput& input, const walk_control::ZmpComOutput& result) {
    show("zmp_d_x_m", input.desired_zmp_xy.x());
    show("zmp_d_y_m", input.desired_zmp_xy.y());
    show("zmp_m_x_m", input.measured_zmp_valid ? input.measured_zmp_xy.x() : 0.0);
    show("zmp_m_y_m", input.measured_zmp_valid ? input.measured_zmp_xy.y() : 0.0);
    show("zmp_valid", input.measured_zmp_valid ? 1.0 : 0.0);
    show("com_d_x_m", input.desired_com_xy.x());
    show("com_d_y_m", input.desired_com_xy.y());
    show("com_m_x_m", input.measured_com_xy.x());
    show("com_m_y_m", input.measured_com_xy.y());
    show("u_x_m_per_s", result.velocity_xy_m_per_s.x());
    show("u_y_m_per_s", result.velocity_xy_m_per_s.y());
    show("offset_x_m", result.com_offset_xy_m.x());
    show("offset_y_m", result.com_offset_xy_m.y());
  }

  std::unique_ptr<walk_kinematics::RobotModel> model_;
  std::unique_ptr<walk_controllers::KinematicStateEstimator> estimator_;
  std::optional<walk_control::ZmpEstimator> zmp_estimator_;  // the robot's sole depth, set at configure
  walk_control::ZmpComAdmittance controller_;
  walk_control::TouchdownHold touchdown_hold_;  // the commander's, on the same reference and F/T
  walk_controllers::ImuScreening imu_;
};

}  // namespace

int main(int argc, char** argv) {
  ZmpAdmittance layer;
  return walk::runtime::run_controller_node(argc, argv, "zmp_admittance", layer);
}
