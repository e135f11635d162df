// walk_zmp_admittance: ZMP-CoM admittance (paper eqs. 13-15, Choi 2007). The measured ZMP comes from
// both ankle F/T sensors, the measured CoM from the kinematic state estimator (encoders + IMU, anchored
// at the support foot: where the plan put it, or where an early touchdown held it, as the commander
// holds it, or where the step adjuster or the foothold keeper moved it); the output is a CoM offset, the
// integral of u = -kp e_zmp + kc e_com, and, with step_gain > 0, the swing foot's foothold moved by the DCM error
// (walk_control/step_adjuster.hpp), and with keep_gain > 0 the feet kept on their planned footholds
// against the landing errors that add up (walk_control/foothold_keeper.hpp; neither in the paper).
#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>

#include "walk_control/dcm_observer.hpp"
#include "walk_control/foothold_keeper.hpp"
#include "walk_control/step_adjuster.hpp"
#include "walk_control/touchdown_hold.hpp"
#include "walk_control/zmp_com_admittance.hpp"
#include "walk_control/zmp_estimator.hpp"
#include "walk_controllers/bind_params.hpp"
#include "walk_controllers/kinematic_state_estimator.hpp"
#include "walk_controllers/layers.hpp"
#include "walk_controllers/sensor_checks.hpp"
#include "walk_controllers/sensor_inputs.hpp"
#include "walk_runtime/controller_node.hpp"

namespace {

Eigen::Vector3d vec(const walk::msg::Vector3& v) { return {v.x(), v.y(), v.z()}; }

class ZmpAdmittance : public walk::runtime::ControllerAdapter {
 public:
  void configure(const walk::config::ConfigReader& cfg, walk::runtime::ParameterTable& parameters) override {
    model_ = std::make_unique<walk_kinematics::RobotModel>(walk_controllers::robot_model_from(cfg));
    const auto stiffness = walk_controllers::joint_stiffness_from(cfg, "joint_stiffness_nm_per_rad");
    estimator_ = std::make_unique<walk_controllers::KinematicStateEstimator>(*model_);
    deflection_estimator_ = std::make_unique<walk_controllers::KinematicStateEstimator>(*model_, stiffness);
    walk_control::ZmpEstimatorConfig zmp;
    zmp.sole_depth_m = walk_kinematics::describe_robot(*model_).sole_depth_m;
    sole_depth_m_ = zmp.sole_depth_m;
    zmp_estimator_.emplace(zmp);
    walk_controllers::configure_controller(controller_, cfg, parameters);
    touchdown_hold_ = walk_control::TouchdownHold({controller_.params().touchdown_hold});
    walk_controllers::configure_controller(step_adjuster_, cfg, parameters);
    walk_controllers::configure_controller(foothold_keeper_, cfg, parameters);
  }
  void reset(const walk::msg::SensorState&, const walk::msg::GaitReference&) override {
    controller_.reset();
    touchdown_hold_ = walk_control::TouchdownHold({controller_.params().touchdown_hold});  // as set now
    step_adjuster_.reset();
    foothold_keeper_.reset();
    dcm_observer_.reset();
    imu_.reset();
  }
  std::string update(const walk::msg::SensorState& sensor, const walk::msg::GaitReference& reference, double dt_s,
                     bool enabled, walk::msg::Correction& out) override {
    auto kinematic = walk_controllers::kinematic_input(sensor, reference);
    hold_support_feet(kinematic, sensor, reference);
    // The deflection estimate is the foothold keeper's; the law's CoM takes it too when asked, else the rigid one.
    const auto deflected = deflection_estimator_->estimate(kinematic);
    const auto state = controller_.params().deflection_in_com_estimate ? deflected : estimator_->estimate(kinematic);
    const Eigen::Vector2d shift = foothold_keeper_.reference_shift_m();  // last tick's, as the commander has it
    imu_.update(sensor, dt_s);  // the CoM estimate leans with the IMU: report a drifting one

    walk_control::PerFoot<walk_control::FootWrench> wrenches{};
    for (std::size_t f = 0; f < 2; ++f) {
      wrenches[f].force_in_ankle_n = vec(sensor.feet()[f].ankle_wrench().force());
      wrenches[f].moment_in_ankle_nm = vec(sensor.feet()[f].ankle_wrench().torque());
      wrenches[f].ankle_in_world = state.ankle_in_world[f];
    }
    const auto zmp = zmp_estimator_->estimate(wrenches);

    walk_control::ZmpComInput input;
    input.desired_zmp_xy = vec(reference.zmp()).head<2>() + shift;
    input.measured_zmp_xy = zmp.zmp_in_world.head<2>();
    input.measured_zmp_valid = zmp.valid;
    input.desired_com_xy = vec(reference.com()).head<2>() + shift;
    input.measured_com_xy = state.com_in_world.head<2>();
    input.measured_com_valid = true;
    input.enabled = enabled;
    const auto result = controller_.update(input, dt_s);
    show_law(input, result);
    adjust_steps(state, zmp, reference, dt_s, enabled, out);
    keep_footholds(kinematic, deflected, sensor, reference, dt_s, enabled, out);
    const Eigen::Vector2d com_offset = result.com_offset_xy_m + foothold_keeper_.reference_shift_m();
    out.com_offset().x(com_offset.x());
    out.com_offset().y(com_offset.y());
    out.com_offset().z(0.0);
    return walk_controllers::refusal(result.status, "ZMP-CoM admittance");
  }
  std::string sensor_faults() const override { return imu_.faults(); }

 private:
  // A foot the step adjuster moved (last tick: the commander moves it by this layer's output) is anchored
  // where it was moved to, and one the commander holds where it touched down early is anchored there.
  void hold_support_feet(walk_controllers::KinematicInput& kinematic, const walk::msg::SensorState& sensor,
                         const walk::msg::GaitReference& reference) {
    for (std::size_t f = 0; f < 2; ++f) {
      kinematic.planned_ankle_in_world[f].head<2>() += step_adjuster_.offset_m()[f] + foothold_keeper_.offset_m()[f];
    }
    walk_control::PerFoot<Eigen::Vector2d> planned_xy;
    for (std::size_t f = 0; f < 2; ++f) planned_xy[f] = kinematic.planned_ankle_in_world[f].head<2>();
    const auto& offsets = touchdown_hold_.update(planned_xy, walk_controllers::planned_contact(reference),
                                                 walk_controllers::measured_fz(sensor));
    for (std::size_t f = 0; f < 2; ++f) kinematic.planned_ankle_in_world[f].head<2>() += offsets[f];
    show("held_right_x_m", offsets[0].x());
    show("held_left_x_m", offsets[1].x());
  }

  // The measured DCM against the plan's moves the swing foot's foothold (a correction of its x, y).
  void adjust_steps(const walk_controllers::KinematicEstimate& state, const walk_control::ZmpEstimate& zmp,
                    const walk::msg::GaitReference& reference, double dt_s, bool enabled, walk::msg::Correction& out) {
    walk_control::DcmObserverInput observed;
    observed.com_m = state.com_in_world.head<2>();
    observed.support = walk_controllers::support_state(reference).support;
    observed.zmp_m =
        zmp.valid ? Eigen::Vector2d(zmp.zmp_in_world.head<2>()) : Eigen::Vector2d(vec(reference.zmp()).head<2>());
    observed.planned_velocity_mps = vec(reference.com_velocity()).head<2>();
    observed.omega_per_s = omega(reference);
    observed.observer_rate_per_s = step_adjuster_.params().observer_rate_per_s;
    const Eigen::Vector2d dcm = dcm_observer_.update(observed, dt_s);
    walk_control::StepAdjusterInput input;
    input.plan = walk_controllers::planned_contact(reference);
    input.dcm_error_m = dcm - vec(reference.dcm()).head<2>();
    input.enabled = enabled;
    for (std::size_t f = 0; f < 2; ++f) input.planned_yaw_rad[f] = planned_yaw_rad(reference, f);
    const auto& offsets = step_adjuster_.update(input, dt_s);
    for (std::size_t f = 0; f < 2; ++f) {
      out.feet()[f].ankle_dx(offsets[f].x());
      out.feet()[f].ankle_dy(offsets[f].y());
    }
    show("dcm_err_x_m", input.dcm_error_m.x());
    show("dcm_err_y_m", input.dcm_error_m.y());
    show("step_right_dx_m", offsets[0].x());
    show("step_right_dy_m", offsets[0].y());
    show("step_left_dx_m", offsets[1].x());
    show("step_left_dy_m", offsets[1].y());
  }

  // The feet's measured places (the kinematics with the deflection of joint_stiffness_nm_per_rad, anchored
  // at the support's target) against their targets: the foothold keeper's offsets, added to the step
  // adjuster's.
  void keep_footholds(const walk_controllers::KinematicInput& kinematic,
                      const walk_controllers::KinematicEstimate& deflected, const walk::msg::SensorState& sensor,
                      const walk::msg::GaitReference& reference, double dt_s, bool enabled,
                      walk::msg::Correction& out) {
    walk_control::FootholdKeeperInput input;
    input.plan = walk_controllers::planned_contact(reference);
    input.force_z_n = walk_controllers::measured_fz(sensor);
    for (std::size_t f = 0; f < 2; ++f) {
      input.measured_ankle_xy_m[f] = deflected.ankle_in_world[f].translation().head<2>();
      input.target_ankle_xy_m[f] = kinematic.planned_ankle_in_world[f].head<2>();
    }
    const double right_yaw = planned_yaw_rad(reference, 0), left_yaw = planned_yaw_rad(reference, 1);
    input.heading_rad = std::atan2(std::sin(right_yaw) + std::sin(left_yaw), std::cos(right_yaw) + std::cos(left_yaw));
    input.enabled = enabled;
    const auto& offsets = foothold_keeper_.update(input, dt_s);
    for (std::size_t f = 0; f < 2; ++f) {
      out.feet()[f].ankle_dx(out.feet()[f].ankle_dx() + offsets[f].x());
      out.feet()[f].ankle_dy(out.feet()[f].ankle_dy() + offsets[f].y());
    }
    show("drift_x_m", foothold_keeper_.drift_m().x());
    show("drift_y_m", foothold_keeper_.drift_m().y());
    show("keep_right_dx_m", offsets[0].x());
    show("keep_right_dy_m", offsets[0].y());
    show("keep_left_dx_m", offsets[1].x());
    show("keep_left_dy_m", offsets[1].y());
    show("keep_com_x_m", foothold_keeper_.reference_shift_m().x());  // added to the law's offset
    show("keep_com_y_m", foothold_keeper_.reference_shift_m().y());
  }

  static double planned_yaw_rad(const walk::msg::GaitReference& reference, std::size_t foot) {
    const auto& q = reference.ankle_pose()[foot].orientation();
    return std::atan2(2.0 * (q.w() * q.z() + q.x() * q.y()), 1.0 - 2.0 * (q.y() * q.y() + q.z() * q.z()));
  }

  // sqrt(g / h), h the plan's CoM height over the supporting soles (the lower one in double support).
  double omega(const walk::msg::GaitReference& reference) const {
    const auto support = walk_controllers::support_state(reference).support;
    const double right_z = reference.ankle_pose()[0].position().z();
    const double left_z = reference.ankle_pose()[1].position().z();
    const double ankle_z = support == walk_control::Support::kRightFoot  ? right_z
                           : support == walk_control::Support::kLeftFoot ? left_z
                                                                         : std::min(right_z, left_z);
    const double height_m = std::max(reference.com().z() - (ankle_z - sole_depth_m_), 0.1);
    return std::sqrt(walk_control::kGravityMps2 / height_m);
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
  std::unique_ptr<walk_controllers::KinematicStateEstimator> estimator_;             // rigid
  std::unique_ptr<walk_controllers::KinematicStateEstimator> deflection_estimator_;  // with the deflection
  std::optional<walk_control::ZmpEstimator> zmp_estimator_;  // the robot's sole depth, set at configure
  walk_control::ZmpComAdmittance controller_;
  walk_control::TouchdownHold touchdown_hold_;  // the commander's, on the same reference and F/T
  walk_control::StepAdjuster step_adjuster_;
  walk_control::FootholdKeeper foothold_keeper_;
  walk_control::DcmObserver dcm_observer_;
  double sole_depth_m_ = 0.0;
  walk_controllers::ImuScreening imu_;
};

}  // namespace

namespace walk_controllers {

std::unique_ptr<walk::runtime::ControllerAdapter> make_zmp_admittance() { return std::make_unique<ZmpAdmittance>(); }

}  // namespace walk_controllers
