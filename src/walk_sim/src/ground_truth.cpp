// Simulator-only truth (Simulation::read_ground_truth and the contact wrench bookkeeping).
#include <mujoco/mujoco.h>

#include <limits>

#include "terrain_mjcf.hpp"
#include "walk_sim/simulation.hpp"

namespace walk_sim {
namespace {

/// Distance along `direction` from `origin` to the nearest terrain geom, or +inf. Rays start
/// `backoff` behind the origin so that a point slightly inside the terrain still hits its surface
/// (the result is then negative).
double terrain_distance(const mjModel* m, const mjData* d, const double origin[3], const double direction[3],
                        double backoff) {
  mjtByte groups[mjNGROUP] = {0};
  groups[kTerrainGeomGroup] = 1;
  const double start[3] = {origin[0] - backoff * direction[0], origin[1] - backoff * direction[1],
                           origin[2] - backoff * direction[2]};
  int geom = -1;
  const double hit = mj_ray(m, d, start, direction, groups, 1, -1, &geom);
  return hit < 0.0 ? std::numeric_limits<double>::infinity() : hit - backoff;
}

Pose body_pose(const mjData* d, int body) {
  Pose pose;
  for (int i = 0; i < 3; ++i) pose.position_m[i] = d->xpos[3 * body + i];
  for (int i = 0; i < 4; ++i) pose.orientation_wxyz[i] = d->xquat[4 * body + i];
  return pose;
}

}  // namespace

void Simulation::record_contact_wrenches() {
  const mjModel* m = model_;
  const mjData* d = data_;
  contact_wrench_world_ = {};
  in_contact_ = {};
  for (int c = 0; c < d->ncon; ++c) {
    const mjContact& contact = d->contact[c];
    if (contact.efc_address < 0) continue;
    for (std::size_t f = 0; f < kFootCount; ++f) {
      const int body = foot_body_[f];
      const bool foot_is_geom2 = m->geom_bodyid[contact.geom2] == body;
      if (!foot_is_geom2 && m->geom_bodyid[contact.geom1] != body) continue;
      mjtNum local[6];
      mj_contactForce(m, d, c, local);
      // The contact frame's rows are its axes (normal first, from geom1 to geom2); the force in
      // it is the one geom1 exerts on geom2.
      double force[3], torque[3];
      mju_rotVecMatT(force, local, contact.frame);
      mju_rotVecMatT(torque, local + 3, contact.frame);
      const double sign = foot_is_geom2 ? 1.0 : -1.0;
      double lever[3], moment[3];
      mju_sub3(lever, contact.pos, d->xpos + 3 * body);
      mju_cross(moment, lever, force);
      Wrench& w = contact_wrench_world_[f];
      for (int i = 0; i < 3; ++i) {
        w.force_n[i] += sign * force[i];
        w.torque_nm[i] += sign * (moment[i] + torque[i]);
      }
      in_contact_[f] = true;
    }
  }
}

void Simulation::read_ground_truth(GroundTruth& out) const {
  const mjModel* m = model_;
  const mjData* d = data_;
  out.tick = tick_;
  out.time_s = d->time;
  out.joint_deflection_rad = deflection_rad();
  for (int i = 0; i < 3; ++i) out.base_in_world.position_m[i] = d->qpos[i];
  for (int i = 0; i < 4; ++i) out.base_in_world.orientation_wxyz[i] = d->qpos[3 + i];
  double angular_body[3] = {d->qvel[3], d->qvel[4], d->qvel[5]}, angular_world[3];
  mju_rotVecMat(angular_world, angular_body, d->xmat + 9 * pelvis_body_);
  for (int i = 0; i < 3; ++i) {
    out.base_linear_velocity_world_m_s[i] = d->qvel[i];
    out.base_angular_velocity_world_rad_s[i] = angular_world[i];
    out.com_world_m[i] = d->subtree_com[3 * pelvis_body_ + i];
  }
  for (std::size_t j = 0; j < kJointCount; ++j) out.joint_position_rad[j] = d->qpos[joint_qpos_adr_[j]];
  out.contact_wrench_world = contact_wrench_world_;
  out.contact_force_peak_n = contact_force_peak_n_;
  out.in_contact = in_contact_;
  static constexpr double kBackoffM = 1.0;
  const double down[3] = {0, 0, -1};
  for (std::size_t f = 0; f < kFootCount; ++f) {
    out.foot_in_world[f] = body_pose(d, foot_body_[f]);
    const int sole = sole_site_[f];
    out.sole_height_m[f] = terrain_distance(m, d, d->site_xpos + 3 * sole, down, kBackoffM);
    for (std::size_t c = 0; c < kCornerCount; ++c) {
      const int site = corner_site_[f][c];
      const mjtNum* r = d->site_xmat + 9 * site;
      const double sole_down[3] = {-r[2], -r[5], -r[8]};  // the corner frame's -z in world
      out.corner_distance_m[f][c] = terrain_distance(m, d, d->site_xpos + 3 * site, sole_down, kBackoffM);
    }
  }
}

}  // namespace walk_sim
