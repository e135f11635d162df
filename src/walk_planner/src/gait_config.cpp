#include "walk_planner/gait_config.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace walk_planner {

std::string ConfigError::message() const {
  std::ostringstream text;
  text << "GaitConfig." << field << " = " << value << ": expected " << expected;
  return text.str();
}

namespace {

/// One rule: the field is acceptable when `ok` holds (and the value is finite).
struct Rule {
  const char* field;
  double value;
  bool ok;
  const char* expected;
};

}  // namespace

const walk::config::ParamTable<GaitConfig>& GaitConfig::describe() {
  using C = GaitConfig;
  static const walk::config::ParamTable<GaitConfig> table = {
      {"step_length_m", "m", &C::step_length_m, 0.0, kMaxStepLength_m, false,
       "forward distance from the stance ankle to the swing foot's touchdown"},
      {"first_step_fraction", "1", &C::first_step_fraction, 0.01, 1.0, false,
       "first step from standstill as a fraction of step_length_m (0.5 fell here)"},
      {"step_width_m", "m", &C::step_width_m, 0.0, kMaxStepWidth_m, false,
       "lateral distance between the ankles; at least the sole width (checked with the robot)"},
      {"step_time_s", "s", &C::step_time_s, 0.2, 5.0, false, "one step: single support + double support"},
      {"double_support_s", "s", &C::double_support_s, 0.01, 4.0, false,
       "double support between two steps; less than step_time_s"},
      {"com_height_m", "m", &C::com_height_m, 0.3, 1.2, false,
       "whole-body CoM height while walking (sets the LIPM's omega)"},
      {"initial_com_height_m", "m", &C::initial_com_height_m, 0.3, 1.2, false,
       "CoM height at t = 0, lowered to com_height_m before walking"},
      {"com_lowering_s", "s", &C::com_lowering_s, 0.0, 20.0, false, "duration of the CoM lowering, from t = 0"},
      {"swing_height_m", "m", &C::swing_height_m, 0.0, kMaxSwingHeight_m, false,
       "swing-foot apex above the ground at mid-swing"},
      {"initial_transfer_s", "s", &C::initial_transfer_s, 0.05, 5.0, false,
       "double support moving the DCM onto the first stance foot"},
      {"final_transfer_s", "s", &C::final_transfer_s, 0.05, 5.0, false,
       "double support bringing the DCM and CoM to rest between the feet"},
      {"num_steps", "1", &C::num_steps, 1, kMaxSteps, false, "swings, including the final side-by-side step"},
      {"touchdown_toe_up_rad", "rad", &C::touchdown_toe_up_rad, 0.0, 0.2, false,
       "heel strike: toe up at touchdown, rolled flat about the heel in double support; 0 = flat"},
  };
  return table;
}

GaitConfig with_robot(GaitConfig config, const walk_kinematics::RobotDescription& robot) {
  config.total_mass_kg = robot.total_mass_kg;
  config.ankle_height_m = robot.sole_depth_m;
  config.heel_back_m = robot.heel_back_m;
  config.sole_width_m = robot.sole_width_m;
  return config;
}

std::optional<ConfigError> validate(const GaitConfig& c) {
  const double single_support_s = c.step_time_s - c.double_support_s;
  const Rule rules[] = {
      {"step_length_m", c.step_length_m, c.step_length_m >= 0.0 && c.step_length_m <= kMaxStepLength_m,
       "in [0, 0.40] m"},
      {"first_step_fraction", c.first_step_fraction, c.first_step_fraction > 0.0 && c.first_step_fraction <= 1.0,
       "in (0, 1]"},
      {"step_width_m", c.step_width_m, c.step_width_m >= c.sole_width_m && c.step_width_m <= kMaxStepWidth_m,
       "in [sole_width_m, 0.40] m"},
      {"step_time_s", c.step_time_s, c.step_time_s > 0.0, "> 0 s"},
      {"double_support_s", c.double_support_s, c.double_support_s > 0.0, "> 0 s"},
      {"double_support_s", c.double_support_s, single_support_s > 0.0, "< step_time_s"},
      {"num_steps", static_cast<double>(c.num_steps), c.num_steps >= 1 && c.num_steps <= kMaxSteps,
       "an integer in [1, 1000]"},
      {"com_height_m", c.com_height_m, c.com_height_m > 0.0, "> 0 m"},
      {"initial_com_height_m", c.initial_com_height_m, c.initial_com_height_m > 0.0, "> 0 m"},
      {"com_lowering_s", c.com_lowering_s, c.com_lowering_s > 0.0, "> 0 s"},
      {"swing_height_m", c.swing_height_m, c.swing_height_m >= 0.0 && c.swing_height_m <= kMaxSwingHeight_m,
       "in [0, 0.20] m"},
      {"initial_transfer_s", c.initial_transfer_s, c.initial_transfer_s > 0.0, "> 0 s"},
      {"final_transfer_s", c.final_transfer_s, c.final_transfer_s > 0.0, "> 0 s"},
      {"total_mass_kg", c.total_mass_kg, c.total_mass_kg > 0.0, "> 0 kg (with_robot)"},
      {"sole_width_m", c.sole_width_m, c.sole_width_m > 0.0, "> 0 m (with_robot)"},
      {"ankle_height_m", c.ankle_height_m, c.ankle_height_m > 0.0, "> 0 m (with_robot)"},
      {"touchdown_toe_up_rad", c.touchdown_toe_up_rad, c.touchdown_toe_up_rad >= 0.0 && c.touchdown_toe_up_rad <= 0.2,
       "in [0, 0.2] rad"},
      {"heel_back_m", c.heel_back_m, c.heel_back_m > 0.0 && c.heel_back_m <= 0.3, "in (0, 0.3] m (with_robot)"},
      {"gravity_mps2", c.gravity_mps2, c.gravity_mps2 > 0.0, "> 0 m/s^2"},
  };
  for (const Rule& rule : rules) {
    if (!std::isfinite(rule.value)) {
      return ConfigError{rule.field, "a finite number", rule.value};
    }
    if (!rule.ok) {
      return ConfigError{rule.field, rule.expected, rule.value};
    }
  }
  return std::nullopt;
}

void validate_or_throw(const GaitConfig& config) {
  if (const auto error = validate(config)) {
    throw std::invalid_argument(error->message());
  }
}

}  // namespace walk_planner
