#include "mujoco_backend.hpp"

#include <algorithm>
#include <cstdio>

#include "sim_messages.hpp"

#ifdef WALK_SIM_HAS_RENDER
#include "walk_sim/snapshot.hpp"
#endif

namespace walk_sim::node {

MujocoBackend::MujocoBackend(const SimNodeConfig& config, Simulation& sim, const JointArray& initial_pose,
                             const Vec3& sole_in_foot_m, std::string log_name)
    : config_(config),
      sim_(sim),
      initial_pose_(initial_pose),
      sole_in_foot_m_(sole_in_foot_m),
      log_name_(std::move(log_name)),
      snapshots_(config.snapshots) {
  std::sort(snapshots_.begin(), snapshots_.end(),
            [](const Snapshot& a, const Snapshot& b) { return a.time_s < b.time_s; });
}

void MujocoBackend::start() {
  const Placement& at = config_.placement;
  sim_.reset(initial_pose_, at.x_m, at.y_m);
  if (at.drop_height_m > 0.0) {
    sim_.read_ground_truth(truth_);
    Pose base = truth_.base_in_world;
    base.position_m[2] += at.drop_height_m;
    sim_.place(base, truth_.joint_position_rad);
  }
}

void MujocoBackend::set_joint_targets(const walk::runtime::JointTargets& q_rad) { sim_.set_joint_targets(q_rad); }

// Where the joints are as last read: the commander may have stopped on a point of a moving trajectory.
void MujocoBackend::hold_measured() { sim_.set_joint_targets(sample_.joint_position_rad); }

walk::runtime::DriverBackend::StepResult MujocoBackend::step(std::string& why) {
  if (sim_.step(config_.steps_per_tick()) == StepStatus::kOk) return StepResult::kOk;
  why = "physics diverged";
  return StepResult::kFailed;
}

void MujocoBackend::read(const walk::msg::TickStamp& stamp, walk::msg::SensorState& sensor,
                         walk::msg::GroundTruth& truth) {
  sim_.read_sensors(sample_);  // one noise draw per tick
  sim_.read_ground_truth(truth_);
  to_message(sample_, stamp, sensor);
  to_message(truth_, stamp, sole_in_foot_m_, truth);
  take_due_snapshots(stamp.time_s());
}

void MujocoBackend::set_gain_scales(double kp_scale, double kd_scale) {
  PdGains gains = config_.sim.gains;
  for (std::size_t j = 0; j < kJointCount; ++j) {
    gains.kp_nm_per_rad[j] *= kp_scale;
    gains.kd_nms_per_rad[j] *= kd_scale;
  }
  sim_.set_pd_gains(gains);
}

void MujocoBackend::take_due_snapshots(double time_s) {
  while (next_snapshot_ < snapshots_.size() && snapshots_[next_snapshot_].time_s <= time_s + 1e-9) {
    const Snapshot& shot = snapshots_[next_snapshot_++];
#ifdef WALK_SIM_HAS_RENDER
    try {
      CameraParams camera;  // follows the robot: looks at the point under the pelvis, 0.35 m up
      camera.lookat_m = {truth_.base_in_world.position_m[0], truth_.base_in_world.position_m[1], 0.35};
      camera.distance_m = 1.6;
      save_png(sim_, shot.file, 800, 600, camera);
      std::fprintf(stderr, "[%s] snapshot t=%.3f s -> %s\n", log_name_.c_str(), time_s, shot.file.c_str());
    } catch (const std::exception& e) {
      std::fprintf(stderr, "[%s] warning: snapshot %s failed: %s\n", log_name_.c_str(), shot.file.c_str(), e.what());
    }
#else
    std::fprintf(stderr, "[%s] warning: snapshot %s skipped: walk_sim_render (OSMesa) is not built\n",
                 log_name_.c_str(), shot.file.c_str());
#endif
  }
}

}  // namespace walk_sim::node
