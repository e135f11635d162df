#pragma once
// Deterministic samples of every topic type for the recorder bench and the conformance run: values
// are simple functions of the tick, so that tests/mcap_conformance/verify_recording.mjs (--bench)
// can recompute them from the decoded message and check every recorded sample field by field.
// Keep the two in step.
#include <cstdint>
#include <string>

#include "walk_interfaces/topics.hpp"

namespace walk_record::bench {

inline double tick_value(std::uint64_t tick, int i) { return static_cast<double>(tick) * 1e-3 + i; }

inline walk::msg::TickStamp stamp_of(std::uint64_t tick) {
  walk::msg::TickStamp stamp;
  stamp.tick(tick);
  stamp.time_s(static_cast<double>(tick) * 1e-3);
  return stamp;
}

inline walk::msg::SensorState sensor_state(std::uint64_t tick) {
  walk::msg::SensorState m;
  m.stamp(stamp_of(tick));
  for (int i = 0; i < 12; ++i) {
    m.joint_position()[i] = tick_value(tick, i);
    m.joint_velocity()[i] = -i;
  }
  for (int f = 0; f < 2; ++f) {
    m.feet()[f].ankle_wrench().force().z(300.0 + f + static_cast<double>(tick % 7));
    for (int c = 0; c < 4; ++c) {
      m.feet()[f].bump_compression_m()[c] = 0.005 * c;
      m.feet()[f].bump_valid()[c] = c != 2;
    }
  }
  m.imu().orientation().w(1.0);
  return m;
}

inline walk::msg::GroundTruth ground_truth(std::uint64_t tick) {
  walk::msg::GroundTruth m;
  m.stamp(stamp_of(tick));
  m.com().z(0.68);
  m.sole_height_m()[1] = tick_value(tick, 1);
  return m;
}

inline walk::msg::GaitReference gait_reference(std::uint64_t tick) {
  walk::msg::GaitReference m;
  m.stamp(stamp_of(tick));
  m.phase(static_cast<uint32_t>(tick % 5));
  m.ankle_pose()[1].position().y(0.1);
  m.desired_force_z()[0] = tick_value(tick, 2);
  return m;
}

inline walk::msg::JointCommand joint_command(std::uint64_t tick) {
  walk::msg::JointCommand m;
  m.stamp(stamp_of(tick));
  for (int i = 0; i < 12; ++i) m.position()[i] = tick_value(tick, i);
  return m;
}

inline walk::msg::Correction correction(std::uint64_t tick, int source) {
  walk::msg::Correction m;
  m.stamp(stamp_of(tick));
  m.source("bench_ctrl" + std::to_string(source));
  m.feet()[0].ankle_dz(1e-6 * static_cast<double>(tick));
  m.com_offset().x(source);
  return m;
}

inline walk::msg::LayerTelemetry layer_telemetry(std::uint64_t tick, int source) {
  walk::msg::LayerTelemetry m;
  m.stamp(stamp_of(tick));
  m.source("bench_ctrl" + std::to_string(source));
  m.enabled(source != 1);
  for (int i = 0; i < 3; ++i) {
    walk::msg::TelemetryValue v;
    v.name("value" + std::to_string(i) + "_m");
    v.value(tick_value(tick, i + source));
    m.values().push_back(v);
  }
  return m;
}

inline walk::msg::NodeStatus node_status(std::uint64_t tick, int node) {
  walk::msg::NodeStatus m;
  m.name("bench_node" + std::to_string(node));
  m.state(walk::msg::NodeState::STATE_ACTIVE);
  m.last_tick(tick);
  m.rate_hz(1000.0);
  for (int p = 0; p < 2; ++p) {
    walk::msg::ParameterValue value;
    value.name("gain" + std::to_string(p));
    value.value(0.5 * p);
    value.max(10.0);
    value.live(true);
    value.unit("1/s");
    value.description("bench gain " + std::to_string(p));
    m.parameters().push_back(value);
  }
  m.message("bench, node " + std::to_string(node));
  return m;
}

inline walk::msg::LauncherStatus launcher_status(std::uint64_t tick) {
  walk::msg::LauncherStatus m;
  for (int p = 0; p < 3; ++p) {
    walk::msg::ProcessInfo info;
    info.name("bench_process" + std::to_string(p));
    info.running(true);
    info.pid(static_cast<int32_t>(1000 + p));
    info.restarts(static_cast<uint32_t>(tick % 3));
    m.processes().push_back(info);
  }
  return m;
}

// Two frames: world -> bench_pelvis moving along x, bench_pelvis -> bench_foot fixed.
inline foxglove::FrameTransforms frame_transforms(std::uint64_t tick) {
  foxglove::Time stamp;
  stamp.sec(static_cast<uint32_t>(tick / 1000));
  stamp.nsec(static_cast<uint32_t>((tick % 1000) * 1000000));
  foxglove::FrameTransforms m;
  for (int i = 0; i < 2; ++i) {
    foxglove::FrameTransform t;
    t.timestamp(stamp);
    t.parent_frame_id(i == 0 ? "world" : "bench_pelvis");
    t.child_frame_id(i == 0 ? "bench_pelvis" : "bench_foot");
    t.translation().x(i == 0 ? 1e-3 * static_cast<double>(tick) : 0.0);
    t.translation().y(i == 0 ? 0.0 : -0.1);
    t.translation().z(i == 0 ? 0.7 : -0.6);
    t.rotation().w(1.0);
    m.transforms().push_back(t);
  }
  return m;
}

inline foxglove::Log log_line(std::uint64_t n) {
  foxglove::Log m;
  m.timestamp().sec(static_cast<uint32_t>(n));
  m.level(foxglove::LogLevel::WARNING);
  m.message("bench line " + std::to_string(n) + ", with a comma");
  m.name("bench");
  m.file("bench.cpp");
  m.line(static_cast<uint32_t>(n));
  return m;
}

inline walk::msg::Request request(std::uint64_t id) {
  walk::msg::Request m;
  m.id(id);
  m.client("bench");
  m.target("bench_nobody");  // no node answers: the request is only recorded
  m.kind(walk::msg::RequestKind::REQUEST_GET);
  return m;
}

inline walk::msg::Reply reply(std::uint64_t id) {
  walk::msg::Reply m;
  m.id(id);
  m.client("bench");
  m.target("bench_nobody");
  m.ok(true);
  m.message("reply, with a comma and \"quotes\"");
  return m;
}

inline walk::msg::WalkCommand walk_command(std::uint64_t id) {
  walk::msg::WalkCommand m;
  m.id(id);
  m.kind(walk::msg::WalkCommandKind::WALK_SET_STEP_LENGTH);
  m.step_length_m(0.25);
  return m;
}

}  // namespace walk_record::bench
