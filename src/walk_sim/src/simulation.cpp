#include "walk_sim/simulation.hpp"

#include <mujoco/mujoco.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "model_loader.hpp"
#include "sensor_readout.hpp"
#include "walk_sim/mjcf_builder.hpp"

namespace walk_sim {
namespace {

MjcfOptions mjcf_options(const SimConfig& config) {
  MjcfOptions options;
  options.timestep_s = config.timestep_s;
  options.gains = config.gains;
  options.joints = config.joints;
  options.compliance = config.compliance;
  options.contact = config.contact;
  return options;
}

/// Lowest world z over the corners of every colliding geom of a body (boxes exactly; other
/// shapes by their bounding box).
double lowest_collision_point_z(const mjModel* m, const mjData* d, int body) {
  double lowest = std::numeric_limits<double>::infinity();
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_bodyid[g] != body || m->geom_contype[g] == 0) continue;
    const mjtNum* size = m->geom_size + 3 * g;
    const mjtNum* r = d->geom_xmat + 9 * g;
    double half[3] = {size[0], size[1], size[2]};
    if (m->geom_type[g] == mjGEOM_CYLINDER) {  // size = radius, half length
      half[1] = size[0];
      half[2] = size[1];
    } else if (m->geom_type[g] == mjGEOM_SPHERE) {
      half[1] = half[2] = size[0];
    }
    for (int corner = 0; corner < 8; ++corner) {
      const double sx = (corner & 1) ? half[0] : -half[0];
      const double sy = (corner & 2) ? half[1] : -half[1];
      const double sz = (corner & 4) ? half[2] : -half[2];
      lowest = std::min(lowest, d->geom_xpos[3 * g + 2] + r[6] * sx + r[7] * sy + r[8] * sz);
    }
  }
  return lowest;
}

}  // namespace

Simulation::Simulation(const std::string& urdf_path, const SimConfig& config)
    : config_(config), faults_(config.faults) {
  const MjcfOptions options = mjcf_options(config);
  config_.terrain = randomised(config.terrain);
  mjcf_ = MjcfBuilder(urdf_path).build(options, config_.terrain);
  model_ = compile_mjcf(mjcf_);
  data_ = mj_makeData(model_);
  for (std::size_t j = 0; j < kJointCount; ++j) {
    const int joint = require_id(model_, mjOBJ_JOINT, kJointNames[j]);
    joint_qpos_adr_[j] = model_->jnt_qposadr[joint];
    joint_dof_adr_[j] = model_->jnt_dofadr[joint];
    actuator_id_[j] = require_id(model_, mjOBJ_ACTUATOR, std::string(kJointNames[j]) + "_pd");
  }
  for (std::size_t j = 0; j < kJointCount; ++j) {
    flex_joint_[j] = mj_name2id(model_, mjOBJ_JOINT, flex_joint_name(kJointNames[j]).c_str());
    axial_joint_[j] = mj_name2id(model_, mjOBJ_JOINT, axial_joint_name(kJointNames[j]).c_str());
  }
  const urdf::ModelInterfaceSharedPtr urdf_model = urdf::parseURDFFile(urdf_path);
  for (std::size_t j = 0; j < kJointCount; ++j) {
    const auto joint = urdf_model ? urdf_model->getJoint(kJointNames[j]) : nullptr;
    const bool limited = joint && joint->limits && joint->limits->velocity > 0.0;
    velocity_limit_rad_s_[j] = limited ? joint->limits->velocity : std::numeric_limits<double>::infinity();
  }
  for (std::size_t f = 0; f < kFootCount; ++f) {
    foot_body_[f] = require_id(model_, mjOBJ_BODY, kFootLinks[f]);
    sole_site_[f] = require_id(model_, mjOBJ_SITE, kSoleFrames[f]);
    for (std::size_t c = 0; c < kCornerCount; ++c) {
      corner_site_[f][c] = require_id(model_, mjOBJ_SITE, kBumpFrames[f][c]);
    }
  }
  pelvis_body_ = require_id(model_, mjOBJ_BODY, kBaseLink);
  readout_ = std::make_unique<SensorReadout>(model_, config.noise, config.encoder_offset_rad, config.noise_seed,
                                             options.bump_ray_offset_m);
  reset(std::array<double, kJointCount>{});
}

Simulation::~Simulation() {
  if (data_ != nullptr) mj_deleteData(data_);
  if (model_ != nullptr) mj_deleteModel(model_);
}

void Simulation::reset(const std::array<double, kJointCount>& standing_pose_rad, double base_x_m, double base_y_m) {
  mj_resetData(model_, data_);
  data_->qpos[0] = base_x_m;
  data_->qpos[1] = base_y_m;
  data_->qpos[2] = 1.0;
  data_->qpos[3] = 1.0;
  data_->qpos[4] = data_->qpos[5] = data_->qpos[6] = 0.0;
  for (std::size_t j = 0; j < kJointCount; ++j) {
    data_->qpos[joint_qpos_adr_[j]] = standing_pose_rad[j] - config_.encoder_offset_rad[j];
  }
  mj_kinematics(model_, data_);
  double lowest = std::numeric_limits<double>::infinity();
  for (int body : foot_body_) lowest = std::min(lowest, lowest_collision_point_z(model_, data_, body));
  data_->qpos[2] += ground_z_at(config_.terrain, base_x_m) - lowest;
  set_joint_targets(standing_pose_rad);
  setpoint_from_rad_ = setpoint_to_rad_;  // at rest: no ramp
  ramp_pending_ = false;
  mj_forward(model_, data_);
  tick_ = 0;
  readout_->reseed();
  faults_.reset();
  contact_wrench_world_ = {};
  contact_force_peak_n_ = {};
  in_contact_ = {};
}

void Simulation::place(const Pose& base_in_world, const std::array<double, kJointCount>& joint_true_rad) {
  for (int i = 0; i < 3; ++i) data_->qpos[i] = base_in_world.position_m[i];
  for (int i = 0; i < 4; ++i) data_->qpos[3 + i] = base_in_world.orientation_wxyz[i];
  mju_normalize4(data_->qpos + 3);
  for (int i = 0; i < model_->nv; ++i) data_->qvel[i] = 0.0;
  for (std::size_t j = 0; j < kJointCount; ++j) {
    data_->qpos[joint_qpos_adr_[j]] = joint_true_rad[j];
    data_->ctrl[actuator_id_[j]] = joint_true_rad[j];
    setpoint_from_rad_[j] = setpoint_to_rad_[j] = joint_true_rad[j];
    if (flex_joint_[j] >= 0) data_->qpos[model_->jnt_qposadr[flex_joint_[j]]] = 0.0;
    if (axial_joint_[j] >= 0) data_->qpos[model_->jnt_qposadr[axial_joint_[j]]] = 0.0;
  }
  ramp_pending_ = false;
  mj_forward(model_, data_);
}

void Simulation::set_joint_targets(const std::array<double, kJointCount>& target_rad) {
  for (std::size_t j = 0; j < kJointCount; ++j) {
    setpoint_from_rad_[j] = setpoint_to_rad_[j];
    setpoint_to_rad_[j] = target_rad[j] - config_.encoder_offset_rad[j];
    if (!config_.joints.servo_tracks_velocity) data_->ctrl[actuator_id_[j]] = setpoint_to_rad_[j];
  }
  ramp_pending_ = config_.joints.servo_tracks_velocity;
}

// ctrl of the affine actuator kp ctrl - kp q - kd qdot: with ctrl = q* + (kd / kp) qdot* its torque is
// kp (q* - q) + kd (qdot* - qdot). The ramp's speed is capped at the URDF velocity limit (the motor's).
void Simulation::apply_servo_setpoint(int i, int n) {
  const double ramp_s = n * model_->opt.timestep;
  for (std::size_t j = 0; j < kJointCount; ++j) {
    const double span = setpoint_to_rad_[j] - setpoint_from_rad_[j];
    const double v_max = velocity_limit_rad_s_[j];
    const double velocity = std::clamp(span / ramp_s, -v_max, v_max);
    const double position = setpoint_from_rad_[j] + velocity * (i + 1) * model_->opt.timestep;
    const double kp = config_.gains.kp_nm_per_rad[j];
    const double kd = config_.gains.kd_nms_per_rad[j];
    data_->ctrl[actuator_id_[j]] = position + (kp > 0.0 ? kd / kp * velocity : 0.0);
  }
}

void Simulation::set_pd_gains(const PdGains& gains) {
  for (std::size_t j = 0; j < kJointCount; ++j) {
    const int a = actuator_id_[j];
    model_->actuator_gainprm[a * mjNGAIN] = gains.kp_nm_per_rad[j];
    model_->actuator_biasprm[a * mjNBIAS + 1] = -gains.kp_nm_per_rad[j];
    model_->actuator_biasprm[a * mjNBIAS + 2] = -gains.kd_nms_per_rad[j];
  }
  config_.gains = gains;
}

void Simulation::set_compliance_scale(double scale) {
  if (!(scale > 0.0)) return;
  for (std::size_t j = 0; j < kJointCount; ++j) {
    if (flex_joint_[j] >= 0) model_->jnt_stiffness[flex_joint_[j]] = config_.compliance.stiffness_nm_per_rad[j] / scale;
    if (axial_joint_[j] >= 0)
      model_->jnt_stiffness[axial_joint_[j]] = config_.compliance.foot_axial_stiffness_n_per_m / scale;
  }
  config_.compliance.scale = scale;
}

std::array<double, kJointCount> Simulation::deflection_rad() const {
  std::array<double, kJointCount> out{};
  for (std::size_t j = 0; j < kJointCount; ++j) {
    if (flex_joint_[j] >= 0) out[j] = data_->qpos[model_->jnt_qposadr[flex_joint_[j]]];
  }
  return out;
}

StepStatus Simulation::step(int n) {
  const int bad_before = data_->warning[mjWARN_BADQACC].number;
  const bool ramp = ramp_pending_;
  ramp_pending_ = false;
  if (!ramp && config_.joints.servo_tracks_velocity) {
    // No new setpoint this tick: hold the last one with zero velocity target.
    for (std::size_t j = 0; j < kJointCount; ++j) data_->ctrl[actuator_id_[j]] = setpoint_to_rad_[j];
  }
  contact_force_peak_n_ = {};
  for (int i = 0; i < n; ++i) {
    if (ramp) apply_servo_setpoint(i, n);
    mj_step2(model_, data_);
    record_contact_wrenches();  // contacts and efc_force of the same (pre-integration) state
    for (std::size_t f = 0; f < kFootCount; ++f) {
      contact_force_peak_n_[f] = std::max(contact_force_peak_n_[f], contact_wrench_world_[f].force_n[2]);
    }
    mj_step1(model_, data_);
    ++tick_;
  }
  return data_->warning[mjWARN_BADQACC].number > bad_before ? StepStatus::kDiverged : StepStatus::kOk;
}

void Simulation::read_sensors(SensorSample& out) {
  readout_->read(model_, data_, out);
  out.tick = tick_;
  out.time_s = data_->time;
  faults_.apply(out);  // after the normal noise, from their own generator
}

double Simulation::time_s() const { return data_->time; }
double Simulation::timestep_s() const { return model_->opt.timestep; }
double Simulation::total_mass_kg() const { return mj_getTotalmass(model_); }

}  // namespace walk_sim
