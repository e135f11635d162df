// walk_sim_hold_commander: a test fixture standing in for the joint commander. Answers every
// SensorState tick k (re-publishes included: a duplicate means "resend") with JointCommand k = the
// initial pose of the same sim config. Optionally injects one NaN and one out-of-range command.
//   walk_sim_hold_commander --set sim_config=config/sim/sim.yaml [--set nan_at_tick=100]
//                           [--set out_of_limit_at_tick=200] [--set stream_hash_file=/tmp/h.txt]
// stream_hash_file: at exit, writes the number of distinct ticks answered and an FNV-1a hash of the
// raw bits of every field of each first-seen SensorState: the lockstep protocol guarantees this
// process sees every tick, so two runs can be compared exactly (tests/system/sim_determinism_test.sh).
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>

#include "initial_pose.hpp"
#include "walk_runtime/node.hpp"

using namespace walk;
using namespace walk_sim::node;

namespace {

/// FNV-1a over the bit patterns of the doubles (and flags) of a SensorState.
class StreamHash {
 public:
  void add(const msg::SensorState& s) {
    add(static_cast<double>(s.stamp().tick()));
    add(s.stamp().time_s());
    for (double v : s.joint_position()) add(v);
    for (double v : s.joint_velocity()) add(v);
    for (const auto& f : s.feet()) {
      for (const auto* v : {&f.ankle_wrench().force(), &f.ankle_wrench().torque()}) add3(*v);
      for (double b : f.bump_compression_m()) add(b);
      for (bool b : f.bump_valid()) add(b ? 1.0 : 0.0);
    }
    const auto& q = s.imu().orientation();
    add(q.w());
    add(q.x());
    add(q.y());
    add(q.z());
    add3(s.imu().angular_velocity());
    add3(s.imu().linear_acceleration());
  }
  unsigned long long value() const { return hash_; }

 private:
  void add3(const msg::Vector3& v) {
    add(v.x());
    add(v.y());
    add(v.z());
  }
  void add(double v) {
    unsigned char bytes[sizeof v];
    std::memcpy(bytes, &v, sizeof v);
    for (unsigned char b : bytes) hash_ = (hash_ ^ b) * 1099511628211ULL;
  }
  unsigned long long hash_ = 14695981039346656037ULL;
};

}  // namespace

int main(int argc, char** argv) {
  try {
    runtime::NodeRuntime node(runtime::parse_node_args(argc, argv, "hold_commander"));
    const auto cfg = node.load_config();
    const std::string sim_config = cfg.text_or("sim_config", "config/sim/sim.yaml");
    const int nan_at_tick = cfg.integer_or("nan_at_tick", -1, -1, 1 << 30);
    const int out_of_limit_at_tick = cfg.integer_or("out_of_limit_at_tick", -1, -1, 1 << 30);
    const std::string hash_file = cfg.text_or("stream_hash_file", "");
    cfg.finish();
    const SimNodeConfig sim = load_sim_node_config(config::ConfigReader::load(sim_config));
    const auto model = walk_kinematics::RobotModel::load_urdf_file(sim.urdf_path);
    const JointArray pose = standing_pose(sim.stance, model);
    const double knee_beyond_limit = model.joint_limits(3).upper_rad + 0.2;

    runtime::Writer<msg::JointCommand> writer(node.dds(), topics::kJointCommand);
    runtime::Inbox<msg::SensorState> inbox;
    runtime::Reader<msg::SensorState> reader(node.dds(), topics::kSensorState, [&](const msg::SensorState& s) {
      inbox.push(s);
      node.loop().notify();
    });
    node.configured();
    msg::JointCommand command;
    StreamHash hash;
    unsigned long hashed_ticks = 0;
    long long last_hashed = -1;
    const int code = node.spin(
        [&] {
          inbox.drain([&](const msg::SensorState& s) {
            const auto tick = static_cast<long long>(s.stamp().tick());
            if (tick > last_hashed) {  // first sight of a tick (a re-publish repeats the last one)
              hash.add(s);
              ++hashed_ticks;
              last_hashed = tick;
            }
            command.stamp(s.stamp());
            command.position(pose);
            if (tick == nan_at_tick) command.position()[3] = std::numeric_limits<double>::quiet_NaN();
            if (tick == out_of_limit_at_tick) command.position()[9] = knee_beyond_limit;
            writer.write(command);
            node.record_tick(s.stamp().tick());
          });
        },
        0.1);
    if (!hash_file.empty()) {
      std::FILE* out = std::fopen(hash_file.c_str(), "w");
      if (!out) throw std::runtime_error(hash_file + ": cannot write");
      std::fprintf(out, "ticks=%lu last_tick=%lld hash=%016llx\n", hashed_ticks, last_hashed, hash.value());
      std::fclose(out);
    }
    return code;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "walk_sim_hold_commander: %s\n", e.what());
    return 2;
  }
}
