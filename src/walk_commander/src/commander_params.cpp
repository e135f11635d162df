#include "walk_commander/commander_params.hpp"

namespace walk_commander {

const walk_control::ParamTable<CommanderParams>& CommanderParams::describe() {
  using P = CommanderParams;
  static const walk_control::ParamTable<P> table{
      {"blend_time_s", "s", &P::blend_time_s, 0.0, 10.0, false, "start-up blend from the measured joints to the plan"},
      {"velocity_limit_scale", "", &P::velocity_limit_scale, 0.05, 1.0, false,
       "fraction of the URDF joint velocity limits"},
      {"pelvis_pitch_rad", "rad", &P::pelvis_pitch_rad, -0.3, 0.3, false, "constant pelvis pitch, + leaning forward"},
      {"soft_reach_band_m", "m", &P::soft_reach_band_m, 0.0, 0.05, false,
       "ankle targets near full leg reach are pulled back within this band (0: off)"},
      {"correction_deadline_s", "s", &P::correction_deadline_s, 0.0005, 5.0, false,
       "wait this long after sensor tick k for the live layers' corrections, then drop the late ones"},
      {"reference_deadline_s", "s", &P::reference_deadline_s, 0.005, 60.0, false,
       "no gait reference this long after a sensor tick: the plan stopped, a safe stop begins"},
      {"first_command_deadline_s", "s", &P::first_command_deadline_s, 0.001, 600.0, false,
       "the first command waits this long at most for every running layer"},
      {"decay_time_constant_s", "s", &P::decay_time_constant_s, 0.005, 5.0, false,
       "a dropped layer's last correction decays, a rejoining one blends in, with this time constant"},
      {"safe_stop_lower_time_s", "s", &P::safe_stop_lower_time_s, 0.05, 5.0, false,
       "safe stop: the foot in the air is lowered to the other's height in this time"},
      {"safe_stop_shift_time_s", "s", &P::safe_stop_shift_time_s, 0.05, 10.0, false,
       "safe stop: then the CoM moves between the feet in this time"},
      {"safe_stop_contact_force_n", "N", &P::safe_stop_contact_force_n, 1.0, 1000.0, false,
       "safe stop: a foot whose F/T reads less than this (the other more) is in the air"},
      {"safe_stop_search_force_n", "N", &P::safe_stop_search_force_n, 1.0, 1000.0, false,
       "safe stop: the lowered foot feels for the ground while its F/T reads less than this"},
      {"safe_stop_search_speed_m_per_s", "m/s", &P::safe_stop_search_speed_m_per_s, 0.001, 0.1, false,
       "safe stop: how fast it feels for the ground"},
      {"safe_stop_search_depth_m", "m", &P::safe_stop_search_depth_m, 0.0, 0.05, false,
       "safe stop: at most this far below the other foot"},
      {"heading_fade_time_s", "s", &P::heading_fade_time_s, 0.02, 5.0, false,
       "heading keeper: a landed foot's correction fades in its stance with this time constant"},
      {"heading_ramp_fraction", "1", &P::heading_ramp_fraction, 0.05, 1.0, false,
       "heading keeper: the swing foot takes the stance foot's spin out over this much of the swing"},
      {"heading_max_correction_rad", "rad", &P::heading_max_correction_rad, 0.0, 0.5, false,
       "heading keeper: at most this much spin is taken out (a swing hip's yaw range is 0.28-0.4 rad)"},
      {"lift_yields_to_hip_limit", &P::lift_yields_to_hip_limit, false,
       "a lift the swing hip's flexion limit cannot reach is given up before the step's length"},
      {"touchdown_hold", &P::touchdown_hold, false,
       "a swing foot that touches down early stays where it met the ground (must agree with zmp_admittance's)"},
      {"heading_keeper", &P::heading_keeper, false,
       "the swing foot's target turned back by the stance foot's measured spin"},
  };
  return table;
}

const walk_control::ParamTable<SumLimitKeys>& SumLimitKeys::describe() {
  using K = SumLimitKeys;
  static const walk_control::ParamTable<K> table{
      {"ankle_dz_m", "m", &K::ankle_dz_m, 0.0, 0.2, false, "the layers' summed ankle height correction, per foot"},
      {"d_pitch_rad", "rad", &K::d_pitch_rad, 0.0, 0.6, false, "the summed ankle pitch correction, per foot"},
      {"d_roll_rad", "rad", &K::d_roll_rad, 0.0, 0.6, false, "the summed ankle roll correction, per foot"},
      {"ankle_dxy_m", "m", &K::ankle_dxy_m, 0.0, 0.2, false, "a foothold moved (step adjuster), per axis"},
  };
  return table;
}

walk_control::CorrectionLimits SumLimitKeys::applied_to(walk_control::CorrectionLimits limits) const {
  limits.ankle_dz_m = ankle_dz_m;
  limits.d_pitch_rad = d_pitch_rad;
  limits.d_roll_rad = d_roll_rad;
  limits.ankle_dxy_m = ankle_dxy_m;
  return limits;
}

CommanderConfig CommanderParams::core(CommanderConfig base) const {
  base.blend_time_s = blend_time_s;
  base.velocity_limit_scale = velocity_limit_scale;
  base.pelvis_pitch_rad = pelvis_pitch_rad;
  base.soft_reach_band_m = soft_reach_band_m;
  base.lift_yields_to_hip_limit = lift_yields_to_hip_limit;
  return base;
}

SafeStopConfig CommanderParams::safe_stop() const {
  SafeStopConfig config;
  config.lower_time_s = safe_stop_lower_time_s;
  config.shift_time_s = safe_stop_shift_time_s;
  config.contact_force_n = safe_stop_contact_force_n;
  config.search_force_n = safe_stop_search_force_n;
  config.search_speed_m_per_s = safe_stop_search_speed_m_per_s;
  config.search_depth_m = safe_stop_search_depth_m;
  return config;
}

walk_control::MixerConfig CommanderParams::mixer(walk_control::MixerConfig base) const {
  base.decay_time_constant_s = decay_time_constant_s;
  return base;
}

HeadingKeeperConfig CommanderParams::heading_keeper_config(HeadingKeeperConfig base) const {
  base.fade_time_s = heading_fade_time_s;
  base.ramp_fraction = heading_ramp_fraction;
  base.max_correction_rad = heading_max_correction_rad;
  base.enabled = heading_keeper;
  return base;
}

}  // namespace walk_commander
