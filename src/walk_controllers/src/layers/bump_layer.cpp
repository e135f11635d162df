// walk_bump_layer: foot-length controller, bump-sensor layer (paper eqs. 4-7, sign of eq. 5 fixed: the
// swing foot is LIFTED when the measured distance to the ground is smaller than its commanded height,
// i.e. an unseen obstacle is closer than planned). Single support, descending swing foot, inside the
// 2 cm travel only. The commanded sole height is the planned one: the other layers' small ankle_dz are
// not known here and close through the measurement (docs/decisions.md).
#include <optional>

#include "walk_control/bump_foot_length_controller.hpp"
#include "walk_control/sole_tilt.hpp"
#include "walk_controllers/bind_params.hpp"
#include "walk_controllers/bump_feet.hpp"
#include "walk_controllers/layers.hpp"
#include "walk_controllers/sensor_inputs.hpp"
#include "walk_runtime/controller_node.hpp"

namespace {

class BumpLayer : public walk::runtime::ControllerAdapter {
 public:
  void configure(const walk::config::ConfigReader& cfg, walk::runtime::ParameterTable& parameters) override {
    walk_controllers::configure_controller(controller_, cfg, parameters);
    feet_.emplace(cfg);
    if (controller_.params().level_height && controller_.params().nearest_corner) {
      throw walk::config::ConfigError(cfg.file() +
                                      ": level_height and nearest_corner: expected at most one of them true");
    }
  }
  void reset(const walk::msg::SensorState&, const walk::msg::GaitReference&) override {
    controller_.reset();
    feet_->reset();
  }
  std::string update(const walk::msg::SensorState& sensor, const walk::msg::GaitReference& reference, double dt_s,
                     bool enabled, walk::msg::Correction& out) override {
    walk_control::BumpFootLengthInput input;
    input.support_state = walk_controllers::support_state(reference);
    input.bump = feet_->estimate(sensor, dt_s);  // eq. 4 over the trusted corners
    // At most one of the two (checked at configure; set over DDS both, level_height counts).
    if (controller_.params().level_height) {
      take_out_sole_tilt(sensor, input);
    } else if (controller_.params().nearest_corner) {
      for (auto& bump : input.bump) bump.mean_height_m = bump.min_distance_m;
    }
    for (std::size_t f = 0; f < 2; ++f) {
      input.commanded_sole_height_m[f] = reference.ankle_pose()[f].position().z() - feet_->sole_depth_m();
    }
    input.enabled = enabled;
    const auto result = controller_.update(input, dt_s);
    for (std::size_t f = 0; f < 2; ++f) out.feet()[f].ankle_dz(result.du_m[f]);
    show_law(input, result);
    return walk_controllers::refusal(result.status, "bump layer");
  }
  std::string sensor_faults() const override { return feet_->faults(); }

 private:
  void take_out_sole_tilt(const walk::msg::SensorState& sensor, walk_control::BumpFootLengthInput& input) {
    const auto soles = feet_->soles(sensor);
    for (std::size_t f = 0; f < 2; ++f) {
      const auto tilt = walk_control::tilt_of(soles.ankle_in_world[f].rotation());
      input.bump[f].mean_height_m = feet_->geometry().level_height_m(input.bump[f], tilt);
    }
  }

  // Eq. (4)-(7) per foot: p_mod (commanded), p_m (measured) while valid, whether the law acted, du.
  void show_law(const walk_control::BumpFootLengthInput& input, const walk_control::BumpFootLengthOutput& result) {
    show("p_mod_right_m", input.commanded_sole_height_m[0]);
    show("p_mod_left_m", input.commanded_sole_height_m[1]);
    show("p_m_right_m", input.bump[0].height_valid ? input.bump[0].mean_height_m : 0.0);
    show("p_m_left_m", input.bump[1].height_valid ? input.bump[1].mean_height_m : 0.0);
    show("acting_right", result.active[0] ? 1.0 : 0.0);
    show("acting_left", result.active[1] ? 1.0 : 0.0);
    show("du_right_m", result.du_m[0]);
    show("du_left_m", result.du_m[1]);
  }

  std::optional<walk_controllers::BumpFeet> feet_;  // set at configure
  walk_control::BumpFootLengthController controller_;
};

}  // namespace

namespace walk_controllers {

std::unique_ptr<walk::runtime::ControllerAdapter> make_bump_layer() { return std::make_unique<BumpLayer>(); }

}  // namespace walk_controllers
