#include "walk_commander/gait_target.hpp"

#include <cmath>

namespace walk_commander {

Eigen::Isometry3d AnkleTarget::pose() const {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = position_in_world;
  pose.linear() = rotation_in_world;
  return pose;
}

double heading_rad(const Eigen::Matrix3d& rotation_in_world) {
  return std::atan2(rotation_in_world(1, 0), rotation_in_world(0, 0));
}

double AnkleTarget::yaw_rad() const { return heading_rad(rotation_in_world); }

GaitTarget apply_correction(const GaitTarget& planned, const walk_control::Correction& correction) {
  GaitTarget out = planned;
  out.com_in_world += correction.com_offset_m;
  for (std::size_t foot = 0; foot < 2; ++foot) {
    const auto& c = correction.foot[foot];
    out.ankle[foot].position_in_world += Eigen::Vector3d(c.ankle_dx_m, c.ankle_dy_m, c.ankle_dz_m);
    out.ankle[foot].correction_dz_m = planned.ankle[foot].correction_dz_m + c.ankle_dz_m;
    out.ankle[foot].rotation_in_world = planned.ankle[foot].rotation_in_world *
                                        Eigen::AngleAxisd(c.d_pitch_rad, Eigen::Vector3d::UnitY()).toRotationMatrix() *
                                        Eigen::AngleAxisd(c.d_roll_rad, Eigen::Vector3d::UnitX()).toRotationMatrix();
  }
  return out;
}

walk_control::PerFoot<Eigen::Vector2d> ankle_xy(const GaitTarget& target) {
  return {target.ankle[0].position_in_world.head<2>(), target.ankle[1].position_in_world.head<2>()};
}

GaitTarget with_ankles_moved(const GaitTarget& target, const walk_control::PerFoot<Eigen::Vector2d>& offset_m) {
  GaitTarget out = target;
  for (std::size_t foot = 0; foot < 2; ++foot) out.ankle[foot].position_in_world.head<2>() += offset_m[foot];
  return out;
}

}  // namespace walk_commander
