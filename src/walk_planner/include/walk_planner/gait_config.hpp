#pragma once

#include "walk_config/param_table.hpp"
#include "walk_kinematics/foot.hpp"
#include "walk_kinematics/robot_description.hpp"

#include <optional>
#include <string>

namespace walk_planner {

using walk_kinematics::Foot;
using walk_kinematics::other;

/// Every parameter of the walking pattern. Plain data; check it with validate() before use.
/// Units are SI unless the name says otherwise. Defaults are the authors' gait (design brief, sec. 2);
/// the robot's numbers (mass, ankle height, heel, sole width) have none: with_robot() sets them from the URDF.
struct GaitConfig {
  double step_length_m = 0.25;  ///< forward distance stance ankle -> swing touchdown [m], 0..0.40
  /// The first step from standstill is this fraction of step_length_m, (0, 1]. 1 is the paper's
  /// gait; with it the first swing leg lands 0.22 m ahead of the pelvis, at full stretch. 0.5 (the
  /// usual half first step) was measured to make this simulation fall (docs/decisions.md).
  double first_step_fraction = 1.0;
  double step_width_m = 0.195;         ///< lateral distance between the two ankles [m], sole_width_m..0.40
  double step_time_s = 0.9;            ///< one step = single support + double support [s]
  double double_support_s = 0.1;       ///< double support between two steps [s], 0 < ds < step_time_s
  int num_steps = 10;                  ///< swings, including the final side-by-side step, 1..kMaxSteps
  Foot first_swing = Foot::kLeft;      ///< foot that swings first
  double com_height_m = 0.68;          ///< constant CoM height while walking (sets omega) [m]
  double initial_com_height_m = 0.71;  ///< CoM height at t = 0, lowered before walking [m]
  double com_lowering_s = 2.0;         ///< duration of the CoM lowering, from t = 0 [s]
  double swing_height_m = 0.03;        ///< swing-foot apex above the ground at mid-swing [m], 0..0.20
  double initial_transfer_s = 0.6;     ///< double support moving the DCM onto the first stance foot [s]
  double final_transfer_s = 1.0;       ///< double support bringing DCM and CoM to rest between the feet [s]
  double total_mass_kg = 0.0;          ///< robot mass carried by the feet [kg] (robot description)
  double ankle_height_m = 0.0;         ///< ankle joint above the sole [m] (robot description: sole depth)
  double touchdown_toe_up_rad = 0.0;   ///< heel strike (heel_strike.hpp): toe up at touchdown, [0, 0.2]; 0 = flat
  double heel_back_m = 0.0;            ///< ankle to the sole's heel [m], the heel strike's pivot (robot description)
  double sole_width_m = 0.0;           ///< feet closer than this would collide [m] (robot description)
  double gravity_mps2 = 9.81;          ///< gravitational acceleration [m/s^2]

  /// The numbers the `gait:` section of a gait file (config/gait/*.yaml) sets, as schema rows (unit,
  /// range, description; the default is the initializer above). Beside them the section takes
  /// `num_steps` (an integer) and `first_swing` (left | right); the robot's numbers are not settings.
  /// None is live: a new gait is a new planner (walk_launch restart planner).
  static const walk::config::ParamTable<GaitConfig>& describe();
};

/// Hard limits that validate() enforces (also used by the live step-length command).
constexpr double kMaxStepLength_m = 0.40;
constexpr double kMaxStepWidth_m = 0.40;
constexpr double kMaxSwingHeight_m = 0.20;
constexpr int kMaxSteps = 1000;

/// What is wrong with a GaitConfig: the field, what was expected, and the offending value.
struct ConfigError {
  std::string field;
  std::string expected;
  double value = 0.0;
  std::string message() const;  ///< e.g. "GaitConfig.step_time_s = -1: expected > 0"
};

/// `config` with the robot's numbers of the description: total mass, sole depth, heel, sole width.
GaitConfig with_robot(GaitConfig config, const walk_kinematics::RobotDescription& robot);

/// First violated constraint, or nullopt when the config is usable.
std::optional<ConfigError> validate(const GaitConfig& config);

/// Throws std::invalid_argument carrying ConfigError::message() when validate() fails.
void validate_or_throw(const GaitConfig& config);

}  // namespace walk_planner
