#include "walk_record/node/replay_backend.hpp"

#include <cmath>
#include <map>
#include <stdexcept>

#include "walk_record/mcap_reader.hpp"

namespace walk_record::node {
namespace {

template <class T>
bool decode(const mcap::MessageView& m, T& out) {
  static typename walk::msg::TypeSupportOf<T>::type support;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<uint32_t>(m.size));
  std::copy(m.data, m.data + m.size, payload.data);
  payload.length = static_cast<uint32_t>(m.size);
  try {
    return support.deserialize(&payload, &out);
  } catch (const std::exception&) {
    return false;
  }
}

/// The first sample of each tick (a lockstep driver re-publishes a tick while it waits).
template <class T>
std::vector<T> consecutive(const std::map<std::uint64_t, T>& by_tick, const std::string& what) {
  std::vector<T> out;
  if (by_tick.empty()) return out;
  const std::uint64_t first = by_tick.begin()->first;
  for (const auto& [tick, sample] : by_tick) {
    if (tick != first + out.size())
      throw std::runtime_error(what + ": tick " + std::to_string(first + out.size()) + " is missing");
    out.push_back(sample);
  }
  return out;
}

}  // namespace

RecordedTicks read_recorded_ticks(const std::string& path) {
  mcap::McapReader reader;
  if (const mcap::Status status = reader.open(path); !status) throw std::runtime_error(status.message());
  std::map<std::uint16_t, std::string> topic_of;
  for (const auto& [id, channel] : reader.channels()) topic_of[id] = channel.topic;
  std::map<std::uint64_t, walk::msg::SensorState> sensor;
  std::map<std::uint64_t, walk::msg::GroundTruth> truth;
  unsigned long undecodable = 0;
  mcap::MessageCursor cursor = reader.messages();
  for (mcap::MessageView m; cursor.next(m);) {
    const std::string& topic = topic_of[m.channel_id];
    if (topic == walk::topics::kSensorState.name) {
      walk::msg::SensorState s;
      if (!decode(m, s))
        ++undecodable;
      else
        sensor.emplace(s.stamp().tick(), s);
    } else if (topic == walk::topics::kGroundTruth.name) {
      walk::msg::GroundTruth t;
      if (!decode(m, t))
        ++undecodable;
      else
        truth.emplace(t.stamp().tick(), t);
    }
  }
  if (undecodable > 0) throw std::runtime_error(path + ": " + std::to_string(undecodable) + " messages did not decode");
  RecordedTicks out;
  out.sensor = consecutive(sensor, path + ": walk/sensor/state");
  if (out.sensor.size() < 2) throw std::runtime_error(path + ": fewer than two walk/sensor/state ticks");
  out.truth = consecutive(truth, path + ": walk/sim/ground_truth");
  if (!out.truth.empty() && out.truth.size() != out.sensor.size())
    throw std::runtime_error(path + ": walk/sim/ground_truth holds other ticks than walk/sensor/state");
  const auto& last = out.sensor.back().stamp();
  const auto& first = out.sensor.front().stamp();
  const double rate = static_cast<double>(last.tick() - first.tick()) / (last.time_s() - first.time_s());
  if (!std::isfinite(rate) || std::abs(rate - std::round(rate)) > 1e-6 || rate < 1.0)
    throw std::runtime_error(path + ": the stamps give no whole control rate (" + std::to_string(rate) + " Hz)");
  out.control_rate_hz = static_cast<int>(std::lround(rate));
  return out;
}

walk::runtime::DriverBackend::StepResult ReplayBackend::step(std::string& why) {
  if (next_ + 1 >= ticks_.sensor.size()) {
    why = "the recording ended";
    return StepResult::kEnded;
  }
  ++next_;
  return StepResult::kOk;
}

void ReplayBackend::read(const walk::msg::TickStamp& stamp, walk::msg::SensorState& sensor,
                         walk::msg::GroundTruth& truth) {
  sensor = ticks_.sensor[next_];
  sensor.stamp(stamp);
  // A recording without ground truth still gets it stamped with the tick: empty, but never a stale tick.
  if (!ticks_.truth.empty()) truth = ticks_.truth[next_];
  truth.stamp(stamp);
}

}  // namespace walk_record::node
