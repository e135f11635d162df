#include "planner_messages.hpp"

#include <Eigen/Geometry>

namespace walk_planner {
namespace {

void set(walk::msg::Vector3& out, const Eigen::Vector3d& v) {
  out.x(v.x());
  out.y(v.y());
  out.z(v.z());
}

void set(walk::msg::Pose& out, const AnklePose& ankle) {
  set(out.position(), ankle.position);
  const Eigen::Quaterniond q(Eigen::AngleAxisd(ankle.yaw, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(ankle.pitch, Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(ankle.roll, Eigen::Vector3d::UnitX()));
  out.orientation().w(q.w());
  out.orientation().x(q.x());
  out.orientation().y(q.y());
  out.orientation().z(q.z());
}

std::uint32_t phase_of(const GaitSample& s) {
  if (s.walking_finished) return walk::msg::PHASE_FINISHED;
  switch (s.phase) {
    case PatternPhase::kLowering: return walk::msg::PHASE_LOWERING;
    case PatternPhase::kStanding: return walk::msg::PHASE_STANDING;
    case PatternPhase::kDoubleSupport: return walk::msg::PHASE_DOUBLE_SUPPORT;
    case PatternPhase::kSingleSupport: return walk::msg::PHASE_SINGLE_SUPPORT;
  }
  return walk::msg::PHASE_STANDING;
}

}  // namespace

GaitConfig gait_config_from(const walk::config::ConfigReader& gait, const walk_kinematics::RobotDescription& robot) {
  GaitConfig c = with_robot(GaitConfig{}, robot);
  walk::config::read_params(gait, GaitConfig::describe(), c);
  c.first_swing = gait.choice_or("first_swing", "left", {"left", "right"}) == "left" ? Foot::kLeft : Foot::kRight;
  gait.finish();
  if (const auto error = validate(c)) {
    throw walk::config::ConfigError(gait.file() + ": gait: " + error->message());
  }
  return c;
}

void to_message(const GaitSample& s, std::uint64_t tick, double time_s, walk::msg::GaitReference& out) {
  out.stamp().tick(tick);
  out.stamp().time_s(time_s);
  out.phase(phase_of(s));
  out.support(s.support == Support::kDouble      ? walk::msg::SUPPORT_BOTH
              : s.support == Support::kRightFoot ? walk::msg::SUPPORT_RIGHT
                                                 : walk::msg::SUPPORT_LEFT);
  out.step_index(static_cast<std::uint32_t>(s.step_index));
  out.phase_progress(s.phase_progress);
  const AnklePose& swing = s.support == Support::kLeftFoot ? s.right_ankle : s.left_ankle;
  out.swing_descending(s.phase == PatternPhase::kSingleSupport && swing.velocity.z() < 0.0 ? 1u : 0u);
  set(out.com(), s.com_position);
  set(out.com_velocity(), s.com_velocity);
  set(out.dcm(), Eigen::Vector3d(s.dcm_xy.x(), s.dcm_xy.y(), s.com_position.z()));
  set(out.zmp(), Eigen::Vector3d(s.zmp_xy.x(), s.zmp_xy.y(), 0.0));
  set(out.ankle_pose()[0], s.right_ankle);
  set(out.ankle_pose()[1], s.left_ankle);
  out.desired_force_z()[0] = s.desired_forces.right_n;
  out.desired_force_z()[1] = s.desired_forces.left_n;
}

}  // namespace walk_planner
