// walk_ankle_orientation: ankle orientation controller (paper eqs. 8-12, with e = alpha_m - alpha_d and
// alpha_d = 0): the sole-to-ground pitch and roll measured by the four bump sensors of each foot turn
// the ankle so the sole lies parallel to what it is about to stand on. With the stance law on
// (stance_above > 0) a loaded foot follows the ground under it, its sole tilt measured by the IMU and the
// forward kinematics of the encoders plus the legs' deflection (joint_stiffness_nm_per_rad); with the balance law
// (balance_gain > 0 as well) it drives its F/T centre of pressure to where it rights the body (IMU tilt and rate);
// with the landing settle (settle_gain > 0) a landing foot's roll yields to its F/T centre of pressure.
#include <optional>

#include "walk_control/ankle_orientation_controller.hpp"
#include "walk_control/zmp_estimator.hpp"
#include "walk_controllers/bind_params.hpp"
#include "walk_controllers/bump_feet.hpp"
#include "walk_controllers/layers.hpp"
#include "walk_controllers/sensor_inputs.hpp"
#include "walk_runtime/controller_node.hpp"

namespace {

class AnkleOrientation : public walk::runtime::ControllerAdapter {
 public:
  void configure(const walk::config::ConfigReader& cfg, walk::runtime::ParameterTable& parameters) override {
    walk_controllers::configure_controller(controller_, cfg, parameters);
    // The stance law's sole tilt sees the loaded legs' deflection when their stiffness is given.
    feet_.emplace(cfg);
  }
  // The balance law's inputs (the landing settle's too: the CoP): F/T centres of pressure, the body's tilt
  // and rates (IMU), the CoM height.
  void add_balance_inputs(const walk::msg::SensorState& sensor, const walk::msg::GaitReference& reference,
                          walk_control::AnkleOrientationInput& input) const {
    constexpr double kMinCopFz_n = 20.0;  // below this the CoP is mostly noise
    const auto cop = walk_controllers::measured_cop(sensor, feet_->sole_depth_m(), kMinCopFz_n);
    input.cop_in_ankle_m = cop.in_ankle_m;
    input.cop_valid = cop.valid;
    input.body_tilt = walk_control::tilt_of(walk_controllers::imu_orientation(sensor).toRotationMatrix());
    input.body_roll_rate_rad_s = sensor.imu().angular_velocity().x();
    input.body_pitch_rate_rad_s = sensor.imu().angular_velocity().y();
    input.com_height_m = reference.com().z();
  }
  void reset(const walk::msg::SensorState&, const walk::msg::GaitReference&) override {
    controller_.reset();
    feet_->reset();
    imu_.reset();
  }
  std::string update(const walk::msg::SensorState& sensor, const walk::msg::GaitReference& reference, double dt_s,
                     bool enabled, walk::msg::Correction& out) override {
    walk_control::AnkleOrientationInput input;
    input.bump = feet_->estimate(sensor, dt_s);  // the plane through the trusted corners
    input.fz_n = walk_controllers::measured_fz(sensor);
    const auto& params = controller_.params();
    if (params.balance_gain > 0.0 || params.settle_gain > 0.0) add_balance_inputs(sensor, reference, input);
    imu_.update(sensor, dt_s);
    // The kinematics only for the stance law, and only from an IMU that does not drift: a sole tilt that
    // leans with it would lean the body (a loaded sole then keeps the hold).
    if (params.stance_above_n > 0.0 && params.balance_gain <= 0.0 && !imu_.drifting()) {
      const auto soles = feet_->soles(sensor);
      for (std::size_t f = 0; f < 2; ++f)
        input.sole_tilt[f] = walk_control::tilt_of(soles.ankle_in_world[f].rotation());
      input.sole_tilt_valid = true;
    }
    input.enabled = enabled;
    const auto result = controller_.update(input, dt_s);
    for (std::size_t f = 0; f < 2; ++f) {
      out.feet()[f].ankle_dpitch(result.d_pitch_rad[f]);
      out.feet()[f].ankle_droll(result.d_roll_rad[f]);
    }
    show_law(input, result);
    return walk_controllers::refusal(result.status, "ankle orientation");
  }
  std::string sensor_faults() const override { return walk_controllers::join_faults(feet_->faults(), imu_.faults()); }

 private:
  // Eq. (8)-(12) per foot: the measured sole-ground angles while the plane is valid, whether the law
  // acted, and its output.
  void show_law(const walk_control::AnkleOrientationInput& input, const walk_control::AnkleOrientationOutput& result) {
    const char* names[2][5] = {
        {"alpha_pitch_right_rad", "alpha_roll_right_rad", "acting_right", "d_pitch_right_rad", "d_roll_right_rad"},
        {"alpha_pitch_left_rad", "alpha_roll_left_rad", "acting_left", "d_pitch_left_rad", "d_roll_left_rad"}};
    for (std::size_t f = 0; f < 2; ++f) {
      const bool plane = input.bump[f].plane_valid;
      show(names[f][0], plane ? input.bump[f].pitch_rad : 0.0);
      show(names[f][1], plane ? input.bump[f].roll_rad : 0.0);
      show(names[f][2], result.active[f] ? 1.0 : 0.0);
      show(names[f][3], result.d_pitch_rad[f]);
      show(names[f][4], result.d_roll_rad[f]);
    }
  }

  std::optional<walk_controllers::BumpFeet> feet_;  // set at configure
  walk_controllers::ImuScreening imu_;
  walk_control::AnkleOrientationController controller_;
};

}  // namespace

namespace walk_controllers {

std::unique_ptr<walk::runtime::ControllerAdapter> make_ankle_orientation() {
  return std::make_unique<AnkleOrientation>();
}

}  // namespace walk_controllers
