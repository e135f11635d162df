#pragma once
// The commander's numbers as one declared schema (walk_control::ParamTable rows: name, unit, range,
// description), read from config/control/commander.yaml and rendered into docs/parameters.md. A default
// is stated once: the core structs' own (CommanderConfig, SafeStopConfig, MixerConfig), or here for the
// node's deadlines. None is live: the core takes them when the commander is configured. The sum_limits
// section (per-axis clamps) has rows of its own (SumLimitKeys).
#include "walk_commander/heading_keeper.hpp"
#include "walk_commander/joint_commander.hpp"
#include "walk_commander/safe_stop.hpp"
#include "walk_control/correction_mixer.hpp"
#include "walk_control/param_table.hpp"
#include "walk_control/touchdown_hold.hpp"

namespace walk_commander {

/// The `sum_limits:` section's scalar rows: the saturation of the summed correction (MixerConfig's defaults).
/// `com_offset_m` (3 values: x, y, z) is read beside them.
struct SumLimitKeys {
  double ankle_dz_m = walk_control::MixerConfig{}.sum_limits.ankle_dz_m;
  double d_pitch_rad = walk_control::MixerConfig{}.sum_limits.d_pitch_rad;
  double d_roll_rad = walk_control::MixerConfig{}.sum_limits.d_roll_rad;
  double ankle_dxy_m = walk_control::MixerConfig{}.sum_limits.ankle_dxy_m;

  static const walk_control::ParamTable<SumLimitKeys>& describe();
  /// `limits` with these four.
  walk_control::CorrectionLimits applied_to(walk_control::CorrectionLimits limits) const;
};

struct CommanderParams {
  double blend_time_s = CommanderConfig{}.blend_time_s;
  double velocity_limit_scale = CommanderConfig{}.velocity_limit_scale;
  double pelvis_pitch_rad = CommanderConfig{}.pelvis_pitch_rad;
  double soft_reach_band_m = CommanderConfig{}.soft_reach_band_m;
  double correction_deadline_s = 0.5;
  double reference_deadline_s = 0.5;
  double first_command_deadline_s = 10.0;
  double decay_time_constant_s = walk_control::MixerConfig{}.decay_time_constant_s;
  double safe_stop_lower_time_s = SafeStopConfig{}.lower_time_s;
  double safe_stop_shift_time_s = SafeStopConfig{}.shift_time_s;
  double safe_stop_contact_force_n = SafeStopConfig{}.contact_force_n;
  double safe_stop_search_force_n = SafeStopConfig{}.search_force_n;
  double safe_stop_search_speed_m_per_s = SafeStopConfig{}.search_speed_m_per_s;
  double safe_stop_search_depth_m = SafeStopConfig{}.search_depth_m;
  double heading_fade_time_s = HeadingKeeperConfig{}.fade_time_s;
  double heading_ramp_fraction = HeadingKeeperConfig{}.ramp_fraction;
  double heading_max_correction_rad = HeadingKeeperConfig{}.max_correction_rad;
  bool lift_yields_to_hip_limit = CommanderConfig{}.lift_yields_to_hip_limit;
  bool touchdown_hold = walk_control::TouchdownHoldConfig{}.enabled;
  bool heading_keeper = HeadingKeeperConfig{}.enabled;

  static const walk_control::ParamTable<CommanderParams>& describe();
  walk_control::ErrorMessage validate() const { return walk_control::validate_in(*this, describe()); }

  /// `base` with these numbers and flags.
  CommanderConfig core(CommanderConfig base) const;
  SafeStopConfig safe_stop() const;
  walk_control::MixerConfig mixer(walk_control::MixerConfig base) const;
  HeadingKeeperConfig heading_keeper_config(HeadingKeeperConfig base) const;
  walk_control::TouchdownHoldConfig touchdown_hold_config() const { return {touchdown_hold}; }
};

}  // namespace walk_commander
