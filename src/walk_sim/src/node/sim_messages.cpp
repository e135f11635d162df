#include "sim_messages.hpp"

namespace walk_sim::node {
namespace {

walk::msg::Vector3 vector3(const Vec3& v) {
  walk::msg::Vector3 out;
  out.x(v[0]);
  out.y(v[1]);
  out.z(v[2]);
  return out;
}

walk::msg::Quaternion quaternion(const QuatWxyz& q) {
  walk::msg::Quaternion out;
  out.w(q[0]);
  out.x(q[1]);
  out.y(q[2]);
  out.z(q[3]);
  return out;
}

walk::msg::Pose pose(const Pose& p) {
  walk::msg::Pose out;
  out.position(vector3(p.position_m));
  out.orientation(quaternion(p.orientation_wxyz));
  return out;
}

walk::msg::Wrench wrench(const Wrench& w) {
  walk::msg::Wrench out;
  out.force(vector3(w.force_n));
  out.torque(vector3(w.torque_nm));
  return out;
}

Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

/// v rotated by the unit quaternion q: v + 2 w (u x v) + 2 u x (u x v), u = vector part.
Vec3 rotate(const QuatWxyz& q, const Vec3& v) {
  const Vec3 u{q[1], q[2], q[3]};
  const Vec3 t = cross(u, v);
  const Vec3 ut = cross(u, t);
  return {v[0] + 2 * (q[0] * t[0] + ut[0]), v[1] + 2 * (q[0] * t[1] + ut[1]), v[2] + 2 * (q[0] * t[2] + ut[2])};
}

}  // namespace

void to_message(const SensorSample& sample, const walk::msg::TickStamp& stamp, walk::msg::SensorState& out) {
  out.stamp(stamp);
  out.joint_position(sample.joint_position_rad);
  out.joint_velocity(sample.joint_velocity_rad_s);
  for (std::size_t f = 0; f < kFootCount; ++f) {
    walk::msg::FootSensors& foot = out.feet()[f];
    foot.ankle_wrench(wrench(sample.ankle_wrench[f]));
    foot.bump_compression_m(sample.bump_compression_m[f]);
    foot.bump_valid(sample.bump_valid[f]);
  }
  out.imu().orientation(quaternion(sample.imu_orientation_wxyz));
  out.imu().angular_velocity(vector3(sample.imu_angular_velocity_rad_s));
  out.imu().linear_acceleration(vector3(sample.imu_linear_acceleration_m_s2));
}

void to_message(const GroundTruth& truth, const walk::msg::TickStamp& stamp, const Vec3& sole_in_foot_m,
                walk::msg::GroundTruth& out) {
  out.stamp(stamp);
  out.base_pose(pose(truth.base_in_world));
  out.base_linear_velocity(vector3(truth.base_linear_velocity_world_m_s));
  out.base_angular_velocity(vector3(truth.base_angular_velocity_world_rad_s));
  out.com(vector3(truth.com_world_m));
  for (std::size_t f = 0; f < kFootCount; ++f) {
    // tau_sole = tau_ankle + (p_ankle - p_sole) x F, with p_ankle - p_sole = -R * sole_in_foot.
    const Vec3 sole_offset_world = rotate(truth.foot_in_world[f].orientation_wxyz, sole_in_foot_m);
    const Vec3 ankle_from_sole{-sole_offset_world[0], -sole_offset_world[1], -sole_offset_world[2]};
    Wrench at_sole = truth.contact_wrench_world[f];
    const Vec3 moment = cross(ankle_from_sole, at_sole.force_n);
    for (int i = 0; i < 3; ++i) at_sole.torque_nm[i] += moment[i];
    out.contact_wrench()[f] = wrench(at_sole);
    out.sole_height_m()[f] = truth.sole_height_m[f];
    out.foot_pose()[f] = pose(truth.foot_in_world[f]);
  }
  out.joint_deflection(truth.joint_deflection_rad);
  out.joint_position(truth.joint_position_rad);
  out.contact_force_peak_n(truth.contact_force_peak_n);
}

}  // namespace walk_sim::node
