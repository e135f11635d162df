#include "walk_runtime/input_checks.hpp"

#include <cmath>

namespace walk::runtime {
namespace {

constexpr double kMaxJointSpeed_rad_s = 50.0;
constexpr double kMaxForce_N = 5000.0;
constexpr double kBumpTravel_m = 0.02;
// A correction beyond these is garbage, not a large correction: they are the largest sum limits the
// commander's configuration accepts (walk_commander, sum_limits), and every layer saturates below them.
constexpr double kMaxAnkleDz_m = 0.2;
constexpr double kMaxAnkleDxy_m = 0.2;
constexpr double kMaxAnkleAngle_rad = 0.6;
constexpr double kMaxComOffset_m = 0.3;

bool within(double value, double bound) { return std::isfinite(value) && std::fabs(value) <= bound; }

bool finite(const msg::Vector3& v) { return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z()); }
bool finite(const msg::Quaternion& q) {
  return std::isfinite(q.w()) && std::isfinite(q.x()) && std::isfinite(q.y()) && std::isfinite(q.z());
}
bool finite(const msg::Pose& p) { return finite(p.position()) && finite(p.orientation()); }

}  // namespace

std::string check_sensor_state(const msg::SensorState& s) {
  for (std::size_t j = 0; j < 12; ++j) {
    if (!std::isfinite(s.joint_position()[j]) || std::fabs(s.joint_position()[j]) > M_PI) {
      return "joint_position[" + std::to_string(j) + "]";
    }
    if (!std::isfinite(s.joint_velocity()[j]) || std::fabs(s.joint_velocity()[j]) > kMaxJointSpeed_rad_s) {
      return "joint_velocity[" + std::to_string(j) + "]";
    }
  }
  for (std::size_t f = 0; f < 2; ++f) {
    const auto& foot = s.feet()[f];
    const std::string name = "feet[" + std::to_string(f) + "]";
    if (!finite(foot.ankle_wrench().force()) || !finite(foot.ankle_wrench().torque()) ||
        std::fabs(foot.ankle_wrench().force().z()) > kMaxForce_N) {
      return name + ".ankle_wrench";
    }
    for (std::size_t c = 0; c < 4; ++c) {
      // A dropped reading (valid = false) may hold anything; a valid one must be inside the travel.
      const double d = foot.bump_compression_m()[c];
      if (foot.bump_valid()[c] && !(d >= -1e-9 && d <= kBumpTravel_m + 1e-9)) {
        return name + ".bump_compression_m[" + std::to_string(c) + "]";
      }
    }
  }
  const auto& q = s.imu().orientation();
  const double norm = std::sqrt(q.w() * q.w() + q.x() * q.x() + q.y() * q.y() + q.z() * q.z());
  if (!finite(q) || std::fabs(norm - 1.0) > 1e-3) return "imu.orientation";
  if (!finite(s.imu().angular_velocity()) || !finite(s.imu().linear_acceleration())) return "imu";
  return "";
}

std::string check_gait_reference(const msg::GaitReference& r) {
  if (!finite(r.com()) || !finite(r.com_velocity()) || !finite(r.dcm()) || !finite(r.zmp())) return "com/dcm/zmp";
  for (std::size_t f = 0; f < 2; ++f) {
    if (!finite(r.ankle_pose()[f])) return "ankle_pose[" + std::to_string(f) + "]";
    if (!std::isfinite(r.desired_force_z()[f]) || r.desired_force_z()[f] < 0.0) {
      return "desired_force_z[" + std::to_string(f) + "]";
    }
  }
  if (r.phase() > msg::PHASE_FINISHED || r.support() > msg::SUPPORT_LEFT) return "phase/support";
  return "";
}

std::string check_correction(const msg::Correction& c) {
  for (std::size_t f = 0; f < 2; ++f) {
    const auto& foot = c.feet()[f];
    if (!within(foot.ankle_dz(), kMaxAnkleDz_m) || !within(foot.ankle_dpitch(), kMaxAnkleAngle_rad) ||
        !within(foot.ankle_droll(), kMaxAnkleAngle_rad) || !within(foot.ankle_dx(), kMaxAnkleDxy_m) ||
        !within(foot.ankle_dy(), kMaxAnkleDxy_m)) {
      return "feet[" + std::to_string(f) + "]";
    }
  }
  const auto& com = c.com_offset();
  if (!within(com.x(), kMaxComOffset_m) || !within(com.y(), kMaxComOffset_m) || !within(com.z(), kMaxComOffset_m)) {
    return "com_offset";
  }
  return "";
}

}  // namespace walk::runtime
