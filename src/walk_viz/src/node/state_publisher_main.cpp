// walk_state_publisher: the robot's frame tree for Foxglove's 3D panel, twice (ROS's
// robot_state_publisher, for a walking robot that also has a simulator):
//   walk/tf/ground_truth  every URDF link from the simulator's truth (base pose, true drive angle plus
//                         the elastic deflection no encoder sees); absent on hardware;
//   walk/tf/estimated     what the robot believes: the encoders, the IMU's orientation and the
//                         kinematic estimator's base (anchored at the planned support foot), frames
//                         prefixed "estimated/".
// Each at rate_hz (sensor time), not per tick: a viewer needs no more and the recording stays small.
// Not part of the control loop: nothing waits for it. Config keys: urdf, rate_hz (walk_viz/state_publisher_keys.hpp).
#include "transform_message.hpp"
#include "walk_controllers/kinematic_state_estimator.hpp"
#include "walk_controllers/sensor_inputs.hpp"
#include "walk_runtime/node_input.hpp"
#include "walk_runtime/node_main.hpp"
#include "walk_runtime/tick_buffer.hpp"
#include "walk_runtime/wall_clock.hpp"
#include "walk_viz/state_publisher_keys.hpp"

using namespace walk;

namespace {

// Publishes when the stamp has moved on by one period since the last publication (or went back: a
// restarted simulator).
class Throttle {
 public:
  explicit Throttle(double period_s) : period_s_(period_s) {}
  bool due(double time_s) {
    constexpr double kStampRounding_s = 1e-6;  // tick stamps are sums of 5 ms steps: 0.02 may read 0.0199999
    if (has_last_ && time_s >= last_s_ && time_s < last_s_ + period_s_ - kStampRounding_s) return false;
    last_s_ = time_s, has_last_ = true;
    return true;
  }

 private:
  double period_s_;
  double last_s_ = 0.0;
  bool has_last_ = false;
};

class StatePublisher {
 public:
  StatePublisher(runtime::NodeRuntime& node, const walk_kinematics::RobotModel& model, double rate_hz)
      : node_(node),
        estimator_(model),
        truth_tree_(model, ""),
        belief_tree_(model, "estimated/"),
        truth_due_(1.0 / rate_hz),
        belief_due_(1.0 / rate_hz),
        truth_writer_(node.dds(), topics::kGroundTruthTransforms),
        belief_writer_(node.dds(), topics::kEstimatedTransforms),
        sensors_(node, topics::kSensorState),
        references_(node, topics::kGaitReference),
        truths_(node, topics::kGroundTruth) {}

  void on_wake() {
    references_.drain([this](const msg::GaitReference& r) { reference_by_tick_.put(r.stamp().tick(), r); });
    truths_.drain([this](const msg::GroundTruth& t) { on_truth(t); });
    sensors_.drain([this](const msg::SensorState& s) { on_sensor(s); });
  }

 private:
  void on_truth(const msg::GroundTruth& truth) {
    if (!node_.active() || !truth_due_.due(truth.stamp().time_s())) return;
    walk_kinematics::JointVector q;
    for (std::size_t j = 0; j < 12; ++j)
      q(static_cast<Eigen::Index>(j)) = truth.joint_position()[j] + truth.joint_deflection()[j];
    const auto& p = truth.base_pose();
    Eigen::Isometry3d world_T_pelvis = Eigen::Isometry3d::Identity();
    world_T_pelvis.linear() =
        Eigen::Quaterniond(p.orientation().w(), p.orientation().x(), p.orientation().y(), p.orientation().z())
            .normalized()
            .toRotationMatrix();
    world_T_pelvis.translation() = Eigen::Vector3d(p.position().x(), p.position().y(), p.position().z());
    if (!q.allFinite() || !world_T_pelvis.matrix().allFinite()) return node_.count_rejected_input();
    truth_tree_.update(world_T_pelvis, q);
    walk_viz::to_message(truth_tree_.transforms(), runtime::wall_time_ns(), message_);
    truth_writer_.write(message_);
  }

  void on_sensor(const msg::SensorState& sensor) {
    const msg::GaitReference* reference = reference_by_tick_.find(sensor.stamp().tick());
    if (reference == nullptr || !node_.active() || !belief_due_.due(sensor.stamp().time_s())) return;
    const auto input = walk_controllers::kinematic_input(sensor, *reference);
    if (!input.q_rad.allFinite() || !input.pelvis_orientation_in_world.coeffs().allFinite()) {
      return node_.count_rejected_input();
    }
    belief_tree_.update(estimator_.estimate(input).world_T_pelvis, input.q_rad);
    walk_viz::to_message(belief_tree_.transforms(), runtime::wall_time_ns(), message_);
    belief_writer_.write(message_);
    node_.record_tick(sensor.stamp().tick());
  }

  runtime::NodeRuntime& node_;
  walk_controllers::KinematicStateEstimator estimator_;
  walk_viz::FrameTree truth_tree_;
  walk_viz::FrameTree belief_tree_;
  Throttle truth_due_;
  Throttle belief_due_;
  foxglove::FrameTransforms message_;
  runtime::TickBuffer<msg::GaitReference, 16> reference_by_tick_;
  runtime::Writer<foxglove::FrameTransforms> truth_writer_;
  runtime::Writer<foxglove::FrameTransforms> belief_writer_;
  runtime::NodeInput<msg::SensorState> sensors_;
  runtime::NodeInput<msg::GaitReference> references_;
  runtime::NodeInput<msg::GroundTruth> truths_;
};

}  // namespace

int main(int argc, char** argv) {
  return runtime::run_node(argc, argv, "state_publisher", msg::NodeRole::ROLE_OTHER, [](runtime::NodeRuntime& node) {
    const auto cfg = node.load_config();
    const auto model = walk_controllers::robot_model_from(cfg);
    walk_viz::StatePublisherKeys keys;
    config::read_params(cfg, walk_viz::StatePublisherKeys::describe(), keys);
    cfg.finish();
    StatePublisher publisher(node, model, keys.rate_hz);
    node.configured();
    return node.spin([&] { publisher.on_wake(); });
  });
}
