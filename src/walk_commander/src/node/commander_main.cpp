// walk_commander: gait reference tick k + the corrections of every live controller for tick k ->
// joint command tick k (walk/commander/joint_command). It waits for the expected controllers up to
// correction_deadline_s after sensor tick k arrived; a controller that misses it is dropped and its
// last correction decays to zero (see correction_collector.hpp). Inactive (walkctl disable commander):
// it holds its last command; on enable it blends again from the measured joints. A swing foot that
// touches down early (its F/T) is held where it met the ground (walk_control/touchdown_hold.hpp).
// The plan stops mid-walk (the planner's status is gone, or no reference for a sensor tick within
// reference_deadline_s): a safe stop (walk_commander/safe_stop.hpp) lowers the foot in the air and
// holds the robot in double support, latched until the commander is re-enabled. A commander that starts
// while the plan is already walking (restarted after a crash) does the same from the measured posture.
// With deflection_stiffness_nm_per_rad (an option) the stance leg's drives are sent past the IK's angles by
// the deflection its load causes, so the links end where the IK put them.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <optional>

#include "commander_messages.hpp"
#include "correction_collector.hpp"
#include "walk_commander/commander_params.hpp"
#include "walk_commander/heading_keeper.hpp"
#include "walk_commander/joint_commander.hpp"
#include "walk_commander/measured_target.hpp"
#include "walk_commander/safe_stop.hpp"
#include "walk_config/robot_description_key.hpp"
#include "walk_control/touchdown_hold.hpp"
#include "walk_controllers/bind_params.hpp"
#include "walk_controllers/kinematic_state_estimator.hpp"
#include "walk_controllers/sensor_inputs.hpp"
#include "walk_runtime/input_checks.hpp"
#include "walk_runtime/node_input.hpp"
#include "walk_runtime/node_main.hpp"
#include "walk_runtime/tick_buffer.hpp"

using namespace walk;
using Clock = std::chrono::steady_clock;

namespace {

struct CommanderSettings {
  std::string urdf;
  walk_commander::CommanderParams params;  // every number, with its range (commander_params.hpp)
  walk_commander::CommanderConfig core;
  walk_control::MixerConfig mixer;
  walk_commander::SafeStopConfig safe_stop;
  walk_control::TouchdownHoldConfig touchdown_hold;
  walk_commander::HeadingKeeperConfig heading_keeper;
  /// The legs' identified joint stiffness for the deflection compensation; all 0 (absent): off.
  walk_kinematics::JointVector deflection_stiffness_nm_per_rad = walk_kinematics::JointVector::Zero();
};

CommanderSettings load_settings(const config::ConfigReader& cfg) {
  CommanderSettings s;
  s.urdf = walk::config::robot_description_path(cfg);
  s.params = walk_controllers::params_from_config<walk_commander::CommanderParams>(cfg);
  s.core = s.params.core(s.core);
  s.touchdown_hold = s.params.touchdown_hold_config();
  s.heading_keeper = s.params.heading_keeper_config(s.heading_keeper);
  s.safe_stop = s.params.safe_stop();
  s.mixer = s.params.mixer(s.mixer);
  s.deflection_stiffness_nm_per_rad = walk_controllers::joint_stiffness_from(cfg, "deflection_stiffness_nm_per_rad");
  if (cfg.has_section("sum_limits")) {
    const auto limits = cfg.section("sum_limits");
    walk_commander::SumLimitKeys keys;
    config::read_params(limits, walk_commander::SumLimitKeys::describe(), keys);
    s.mixer.sum_limits = keys.applied_to(s.mixer.sum_limits);
    if (limits.has("com_offset_m")) {
      const auto com = limits.numbers("com_offset_m", 3, 0.0, 0.3);
      s.mixer.sum_limits.com_offset_m = {com[0], com[1], com[2]};
    }
    limits.finish();
  }
  return s;
}

class CommanderLoop {
 public:
  CommanderLoop(runtime::NodeRuntime& node, const CommanderSettings& settings, const walk_kinematics::RobotModel& model)
      : node_(node),
        settings_(settings),
        model_(model),
        commander_(model, settings.core),
        touchdown_hold_(settings.touchdown_hold),
        heading_keeper_(settings.heading_keeper),
        estimator_(model),
        deflection_(model, settings.deflection_stiffness_nm_per_rad),
        safe_stop_(settings.safe_stop),
        collector_(settings.mixer),
        writer_(node.dds(), topics::kJointCommand),
        applied_writer_(node.dds(), topics::kAppliedCorrection),
        // One writer per stream (per layer for the corrections): a second one is dropped and counted.
        sensors_(node, topics::kSensorState, runtime::one_writer<msg::SensorState>()),
        references_(node, topics::kGaitReference, runtime::one_writer<msg::GaitReference>()),
        corrections_(node, topics::kCorrection, runtime::one_writer<msg::Correction>()),
        statuses_(node, topics::kNodeStatus,
                  {runtime::History::kWithHistory, runtime::Writers::kAny, [](const msg::NodeStatus& key) {
                     msg::NodeStatus gone = key;  // a node whose writers are all gone counts as finalized
                     gone.state(msg::NodeState::STATE_FINALIZED);
                     return gone;
                   }}) {
    node.on_activate([this] {
      needs_reset_ = true;
      safe_stop_.reset();  // re-enabling is the operator's word that the plan may drive again
    });
    node.add_dropped_inputs([this] { return sensors_.dropped() + references_.dropped() + corrections_.dropped(); });
  }

  void on_wake() {
    references_.drain([this](const msg::GaitReference& r) { reference_by_tick_.put(r.stamp().tick(), r); });
    statuses_.drain([this](const msg::NodeStatus& s) { on_status(s); });  // first: who is a controller
    corrections_.drain([this](const msg::Correction& c) { count(collector_.on_correction(c)); });
    sensors_.drain([this](const msg::SensorState& s) { on_sensor(s); });
    if (pending_) try_tick();
  }

  std::size_t expected_controllers() const { return collector_.expected_count(); }

 private:
  void count(walk_commander::Receipt receipt) {
    if (receipt == walk_commander::Receipt::kRejected) node_.count_rejected_input();
    if (receipt == walk_commander::Receipt::kDropped) node_.count_dropped_input();
  }

  // Before the first command every running controller is expected (the lockstep roll call counts them
  // through the expected_controllers parameter); afterwards a controller joins with its first correction.
  void on_status(const msg::NodeStatus& status) {
    const bool running =
        status.state() == msg::NodeState::STATE_ACTIVE || status.state() == msg::NodeState::STATE_INACTIVE;
    if (!has_last_ && running && status.role() == msg::NodeRole::ROLE_CONTROLLER) {
      collector_.expect(status.name().to_string());
    }
    collector_.on_status(status);
    // A lost writer's status carries only its key (the name), not the role: match the planner by name.
    if (status.role() == msg::NodeRole::ROLE_PLANNER) planner_name_ = status.name().to_string();
    if (!planner_name_.empty() && status.name().to_string() == planner_name_)
      planner_gone_ = status.state() == msg::NodeState::STATE_FINALIZED;
  }

  void on_sensor(const msg::SensorState& sensor) {
    if (has_last_ && sensor.stamp().tick() == last_.stamp().tick()) {
      writer_.write(last_);  // the simulator re-sent tick k: answer again
      return;
    }
    if (!pending_ || pending_->stamp().tick() != sensor.stamp().tick()) tick_arrival_ = Clock::now();
    if (!has_first_sensor_) first_sensor_time_ = Clock::now(), has_first_sensor_ = true;
    pending_ = sensor;
  }

  void try_tick() {
    const std::uint64_t tick = pending_->stamp().tick();
    const msg::GaitReference* reference = reference_by_tick_.find(tick);
    if (reference != nullptr && joins_mid_walk(*reference)) begin_mid_walk_stop(*pending_);
    if (!safe_stop_.engaged() && reference == nullptr && plan_lost()) {
      safe_stop_.begin(last_target_, walk_controllers::measured_fz(*pending_));
      announce_safe_stop(
          tick, planner_gone_ ? "no plan (the planner is gone)" : "no plan (no reference within reference_deadline_s)");
    }
    if (safe_stop_.engaged()) {
      compute_safe_stop(*pending_);
      pending_.reset();
      return;
    }
    if (reference == nullptr) return;
    // The first command waits for every expected controller (nothing has been commanded yet; in lockstep
    // this makes tick 0 the same in every run), but not forever: a controller that runs and never
    // delivers is dropped first_command_deadline_s after the first sensor tick.
    const bool late =
        has_last_ ? Clock::now() - tick_arrival_ > std::chrono::duration<double>(settings_.params.correction_deadline_s)
                  : Clock::now() - first_sensor_time_ >
                        std::chrono::duration<double>(settings_.params.first_command_deadline_s);
    if (!collector_.complete(tick) && !late) return;
    if (late) node_.count_missed_deadline();
    compute(*pending_, *reference);
    pending_.reset();
  }

  void compute(const msg::SensorState& sensor, const msg::GaitReference& reference) {
    const std::string problem = runtime::check_sensor_state(sensor) + runtime::check_gait_reference(reference);
    if (!problem.empty()) {
      node_.count_rejected_input();
      node_.set_message("rejected input: " + problem);
      if (has_last_) publish(sensor, last_);
      return;
    }
    if (needs_reset_) {
      commander_.reset(walk_commander::measured_joints(sensor));
      touchdown_hold_.reset();
      heading_keeper_.reset();
      needs_reset_ = false;
    }
    const double dt_s = has_last_ ? sensor.stamp().time_s() - last_.stamp().time_s() : 0.0;
    const auto mixed = collector_.mix(sensor.stamp().tick(), dt_s > 0.0 ? dt_s : 1e-3);
    publish_applied(sensor, mixed.sum);
    msg::JointCommand command = has_last_ ? last_ : msg::JointCommand{};
    if (node_.active()) {
      const auto corrected = walk_commander::apply_correction(walk_commander::to_gait_target(reference), mixed.sum);
      const auto plan = walk_controllers::planned_contact(reference);
      const auto held = walk_commander::with_ankles_moved(
          corrected,
          touchdown_hold_.update(walk_commander::ankle_xy(corrected), plan, walk_controllers::measured_fz(sensor)));
      const auto target = heading_keeper_.apply(held, plan, measured_foot_yaw(sensor, reference), dt_s);
      const auto out = commander_.compute(target, dt_s);
      if (out.status == walk_commander::CommandStatus::kNotReset) return;
      last_target_ = target;
      if (out.status != walk_commander::CommandStatus::kOk) report_fault(sensor, out);
      const walk_control::JointVector q = compensated(out.q_rad, sensor, reference);
      for (std::size_t j = 0; j < 12; ++j) command.position()[j] = q[j];
    } else if (!has_last_) {
      return;  // inactive from the start: nothing to hold yet
    }
    publish(sensor, command);
  }

  // Deflection compensation (off unless deflection_stiffness_nm_per_rad is set): each loaded leg's joints
  // deflect by J^T w / k out of the encoders' view (the stance hip's roll by 1.5-2 deg, which rolls the
  // pelvis and carries the swing foot 2 cm inward), and every leg's by its links' weight / k; the drives
  // are sent that much further, within the URDF ranges, so the links end where the IK put them.
  walk_control::JointVector compensated(const walk_control::JointVector& q_rad, const msg::SensorState& sensor,
                                        const msg::GaitReference& reference) {
    if ((settings_.deflection_stiffness_nm_per_rad.array() <= 0.0).all()) return q_rad;
    // The ground's wrench on the stance leg of single support only: with both feet down the F/T also reads
    // the forces the legs push each other with, which the compensation itself changes (it diverged at
    // start-up).
    auto input = walk_controllers::kinematic_input(sensor, reference);
    const auto support = walk_controllers::support_state(reference).support;
    for (std::size_t f = 0; f < 2; ++f) {
      const bool stance = (support == walk_control::Support::kRightFoot && f == 0) ||
                          (support == walk_control::Support::kLeftFoot && f == 1);
      if (!stance) input.ankle_force_n[f].setZero();
    }
    const double alpha = 0.005 / (0.05 + 0.005);  // 50 ms low-pass at 200 Hz: no step at a support change
    compensation_rad_ += alpha * (deflection_.deflection(input) - compensation_rad_);
    walk_control::JointVector q = q_rad;
    for (int j = 0; j < walk_kinematics::kJointCount; ++j) {
      const auto& limits = model_.joint_limits(j);
      const auto i = static_cast<std::size_t>(j);
      q[i] = std::clamp(q_rad[i] - compensation_rad_(j), limits.lower_rad, limits.upper_rad);
    }
    return q;
  }

  // Only while walking on a plan: before the first command the driver holds the robot anyway.
  bool plan_lost() const {
    if (!has_last_ || !node_.active() || needs_reset_) return false;
    return planner_gone_ ||
           Clock::now() - tick_arrival_ > std::chrono::duration<double>(settings_.params.reference_deadline_s);
  }

  // The first reference this commander hears is already walking: it was restarted after a crash (or
  // started very late). A running plan is not taken over from a posture it did not place.
  bool joins_mid_walk(const msg::GaitReference& reference) const {
    const bool walking =
        reference.phase() == msg::PHASE_DOUBLE_SUPPORT || reference.phase() == msg::PHASE_SINGLE_SUPPORT;
    return walking && !has_last_ && node_.active() && !safe_stop_.engaged() &&
           runtime::check_sensor_state(*pending_).empty();
  }

  void begin_mid_walk_stop(const msg::SensorState& sensor) {
    const auto q = walk_commander::measured_joints(sensor);
    commander_.reset(q);
    needs_reset_ = false;
    const Eigen::Matrix3d pelvis = walk_commander::measured_pelvis_rotation(sensor);
    // The start-up blend from the measured joints runs out before the stop moves (the target starts
    // where the joints are, but the IK places the pelvis upright: the blend spreads that change).
    safe_stop_.begin(walk_commander::measured_target(model_, q, walk_commander::level_heading(pelvis)),
                     walk_controllers::measured_fz(sensor), settings_.core.blend_time_s);
    announce_safe_stop(sensor.stamp().tick(), "started mid-walk (a running plan is not taken over)");
  }

  void announce_safe_stop(std::uint64_t tick, const std::string& why) {
    const std::string what = "safe stop at tick " + std::to_string(tick) + ": " + why + ", " +
                             walk_commander::to_string(safe_stop_.phase()) + "; re-enable the commander to walk again";
    node_.count_fault();
    node_.set_message(what);
    std::fprintf(stderr, "[%s] %s\n", node_.name().c_str(), what.c_str());
  }

  // The safe stop's target through the same IK and limits as a planned one, without the layers'
  // corrections (they follow the plan too; their last sum is in the target it started from).
  void compute_safe_stop(const msg::SensorState& sensor) {
    msg::JointCommand command = last_;
    if (node_.active()) {
      const double dt_s = has_last_ ? sensor.stamp().time_s() - last_.stamp().time_s() : 0.0;
      const auto phase = safe_stop_.phase();
      const auto out = commander_.compute(safe_stop_.step(dt_s, walk_controllers::measured_fz(sensor)), dt_s);
      if (out.status != walk_commander::CommandStatus::kOk) report_fault(sensor, out);
      if (!has_last_ && out.status == walk_commander::CommandStatus::kRejected) return;  // the driver holds
      if (out.status != walk_commander::CommandStatus::kRejected)
        for (std::size_t j = 0; j < 12; ++j) command.position()[j] = out.q_rad[j];
      if (safe_stop_.phase() != phase) {
        const std::string what = std::string("safe stop: ") + walk_commander::to_string(safe_stop_.phase());
        if (safe_stop_.phase() == walk_commander::SafeStop::Phase::kHeldOnOneFoot) node_.count_fault();
        node_.set_message(what);
        std::fprintf(stderr, "[%s] %s (tick %llu)\n", node_.name().c_str(), what.c_str(),
                     static_cast<unsigned long long>(sensor.stamp().tick()));
      }
    }
    publish(sensor, command);
  }

  // Counted every time, printed the first time and then every 200th, so a fault storm stays readable.
  void report_fault(const msg::SensorState& sensor, const walk_commander::CommandOutput& out) {
    node_.count_fault();
    const std::string what = std::string("tick ") + std::to_string(sensor.stamp().tick()) + ": " +
                             walk_commander::to_string(out.status) +
                             (out.limited_joint >= 0 ? ", joint " + std::to_string(out.limited_joint) : std::string()) +
                             " (CoM error " + std::to_string(out.com_error_m) + " m)";
    node_.set_message(what);
    if (faults_++ % 200 == 0) std::fprintf(stderr, "[%s] %s\n", node_.name().c_str(), what.c_str());
  }

  // What the layers' corrections summed to this tick, after drops, decays and saturation (telemetry).
  void publish_applied(const msg::SensorState& sensor, const walk_control::Correction& sum) {
    walk_commander::to_message(sum, applied_);
    applied_.stamp(sensor.stamp());
    applied_.source(node_.name());
    applied_writer_.write(applied_);
  }

  // Each foot's heading in world from the IMU and the encoders (the heading keeper uses the stance foot's).
  walk_control::PerFoot<double> measured_foot_yaw(const msg::SensorState& sensor, const msg::GaitReference& reference) {
    if (!settings_.heading_keeper.enabled) return {0.0, 0.0};
    const auto feet = estimator_.estimate(walk_controllers::kinematic_input(sensor, reference)).ankle_in_world;
    walk_control::PerFoot<double> yaw{};
    for (std::size_t f = 0; f < 2; ++f) yaw[f] = walk_commander::heading_rad(feet[f].linear());
    return yaw;
  }

  void publish(const msg::SensorState& sensor, msg::JointCommand command) {
    command.stamp(sensor.stamp());
    writer_.write(command);
    last_ = command;
    has_last_ = true;
    node_.record_tick(sensor.stamp().tick());
  }

  runtime::NodeRuntime& node_;
  const CommanderSettings& settings_;
  const walk_kinematics::RobotModel& model_;
  walk_commander::JointCommander commander_;
  walk_control::TouchdownHold touchdown_hold_;  // early touchdowns: the same in the ZMP layer's estimator
  walk_commander::HeadingKeeper heading_keeper_;
  walk_controllers::KinematicStateEstimator estimator_;   // the feet's measured headings
  walk_controllers::KinematicStateEstimator deflection_;  // the loaded legs' deflection
  walk_kinematics::JointVector compensation_rad_ = walk_kinematics::JointVector::Zero();
  walk_commander::SafeStop safe_stop_;
  walk_commander::GaitTarget last_target_;  // the last corrected target placed: where a safe stop starts
  std::string planner_name_;
  bool planner_gone_ = false;
  walk_commander::CorrectionCollector collector_;
  runtime::Writer<msg::JointCommand> writer_;
  runtime::Writer<msg::Correction> applied_writer_;
  msg::Correction applied_;
  runtime::NodeInput<msg::SensorState> sensors_;
  runtime::NodeInput<msg::GaitReference> references_;
  runtime::NodeInput<msg::Correction, 64> corrections_;
  runtime::NodeInput<msg::NodeStatus, 32> statuses_;
  runtime::TickBuffer<msg::GaitReference, 16> reference_by_tick_;
  std::optional<msg::SensorState> pending_;
  Clock::time_point tick_arrival_;
  Clock::time_point first_sensor_time_;
  bool has_first_sensor_ = false;
  msg::JointCommand last_;
  bool has_last_ = false;
  bool needs_reset_ = true;
  unsigned long faults_ = 0;
};

}  // namespace

int main(int argc, char** argv) {
  return runtime::run_node(argc, argv, "commander", msg::NodeRole::ROLE_COMMANDER, [](runtime::NodeRuntime& node) {
    const auto cfg = node.load_config();
    const CommanderSettings settings = load_settings(cfg);
    cfg.finish();
    const auto model = walk_kinematics::RobotModel::load_urdf_file(settings.urdf);
    CommanderLoop loop(node, settings, model);
    node.parameters().declare(
        {"expected_controllers", "", 0.0, 64.0, false, "controllers the commander waits for (read-only)"},
        [&] { return static_cast<double>(loop.expected_controllers()); },
        [](double) { return std::string("read-only: counted from the controllers' status"); });
    node.configured();
    const double idle_s = std::min(0.1, settings.params.correction_deadline_s / 4.0);
    return node.spin([&] { loop.on_wake(); }, idle_s);
  });
}
