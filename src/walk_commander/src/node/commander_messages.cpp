#include "commander_messages.hpp"

#include <Eigen/Geometry>

namespace walk_commander {

GaitTarget to_gait_target(const walk::msg::GaitReference& reference) {
  GaitTarget target;
  const auto& c = reference.com();
  target.com_in_world = {c.x(), c.y(), c.z()};
  for (std::size_t foot = 0; foot < 2; ++foot) {
    const auto& pose = reference.ankle_pose()[foot];
    const auto& q = pose.orientation();
    auto& ankle = target.ankle[foot];
    ankle.position_in_world = {pose.position().x(), pose.position().y(), pose.position().z()};
    ankle.rotation_in_world = Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()).normalized().toRotationMatrix();
  }
  return target;
}

walk_control::Correction to_correction(const walk::msg::Correction& correction) {
  walk_control::Correction out;
  for (std::size_t foot = 0; foot < 2; ++foot) {
    const auto& f = correction.feet()[foot];
    out.foot[foot] = {f.ankle_dz(), f.ankle_dpitch(), f.ankle_droll(), f.ankle_dx(), f.ankle_dy()};
  }
  const auto& c = correction.com_offset();
  out.com_offset_m = {c.x(), c.y(), c.z()};
  out.source = walk_control::SourceName(correction.source().c_str());
  return out;
}

void to_message(const walk_control::Correction& correction, walk::msg::Correction& out) {
  for (std::size_t foot = 0; foot < 2; ++foot) {
    const auto& f = correction.foot[foot];
    out.feet()[foot].ankle_dz(f.ankle_dz_m);
    out.feet()[foot].ankle_dpitch(f.d_pitch_rad);
    out.feet()[foot].ankle_droll(f.d_roll_rad);
    out.feet()[foot].ankle_dx(f.ankle_dx_m);
    out.feet()[foot].ankle_dy(f.ankle_dy_m);
  }
  out.com_offset().x(correction.com_offset_m.x());
  out.com_offset().y(correction.com_offset_m.y());
  out.com_offset().z(correction.com_offset_m.z());
}

Eigen::Matrix3d measured_pelvis_rotation(const walk::msg::SensorState& sensor) {
  const auto& o = sensor.imu().orientation();
  return Eigen::Quaterniond(o.w(), o.x(), o.y(), o.z()).normalized().toRotationMatrix();
}

walk_control::JointVector measured_joints(const walk::msg::SensorState& sensor) {
  walk_control::JointVector q{};
  for (std::size_t j = 0; j < q.size(); ++j) q[j] = sensor.joint_position()[j];
  return q;
}

}  // namespace walk_commander
