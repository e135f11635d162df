// A misbehaving process with the right types, for the limits system test (tests/system/limits_test.sh).
// It is a controller node (so the commander takes its corrections at all) that answers every sensor tick
// like a layer with a zero correction, except on ticks [start_tick, stop_tick), where per tick it
//   - floods walk/control/correction under its own name at `flood` times the tick rate: the first one
//     NaN on even ticks and zero on odd ticks, the rest NaN or 5 m (out of range);
//   - writes `flood` corrections under the name `impersonate` (another layer's), NaN;
//   - writes four joint commands as a second commander: a knee beyond its range and a NaN for tick k, one
//     for tick k + 1, and an in-range crouch for tick k;
// and then, on the `sensor_flood_ticks` ticks from stop_tick on, floods walk/sensor/state as a second
// sensor driver: `flood` copies of sensor k stamped k + 1 (a receiver that took one would compute the
// next tick early, from stale data). It reads the sensor bound to the first writer (the sim), so it never
// hears its own copies.
// What it sent is in its status (read-only parameters) and printed at exit.
#include <cmath>
#include <cstdio>
#include <limits>

#include "walk_runtime/node.hpp"
#include "walk_runtime/node_main.hpp"

using namespace walk;

namespace {

constexpr double kOutOfRange_m = 5.0;  // an ankle offset no layer produces
constexpr double kKneeBeyondRange_rad = 3.5;
constexpr std::size_t kKnee = 3;

struct Sent {
  double corrections = 0, impersonations = 0, commands = 0, sensors = 0;
};

msg::Correction correction(const msg::SensorState& s, const std::string& source, double dz) {
  msg::Correction c;
  c.stamp(s.stamp());
  c.source(source);
  c.feet()[0].ankle_dz(dz);
  return c;
}

msg::JointCommand command(std::uint64_t tick, double value, std::size_t joint) {
  msg::JointCommand c;
  c.stamp().tick(tick);
  for (std::size_t j = 0; j < 12; ++j) c.position()[j] = j % 6 == kKnee ? 0.8 : 0.0;  // a crouch, in range
  c.position()[joint] = value;
  return c;
}

class Rogue {
 public:
  Rogue(runtime::NodeRuntime& node, const std::string& impersonate, std::uint64_t start, std::uint64_t stop, int flood,
        std::uint64_t sensor_flood_ticks)
      : node_(node),
        impersonate_(impersonate),
        start_(start),
        stop_(stop),
        flood_(flood),
        sensor_flood_end_(stop + sensor_flood_ticks) {}

  void on_tick(const msg::SensorState& s) {
    const std::uint64_t k = s.stamp().tick();
    if (k < start_ || k >= stop_) {
      corrections_.write(correction(s, node_.name(), 0.0));
    } else {
      flood(s);
    }
    if (k >= stop_ && k < sensor_flood_end_) flood_sensor(s);
    node_.record_tick(k);
  }
  const Sent& sent() const { return sent_; }

 private:
  void flood(const msg::SensorState& s) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const std::uint64_t k = s.stamp().tick();
    corrections_.write(correction(s, node_.name(), k % 2 == 0 ? nan : 0.0));
    for (int i = 1; i < flood_; ++i) corrections_.write(correction(s, node_.name(), i % 2 ? nan : kOutOfRange_m));
    for (int i = 0; i < flood_; ++i) corrections_.write(correction(s, impersonate_, nan));
    sent_.corrections += flood_;
    sent_.impersonations += flood_;
    commands_.write(command(k, kKneeBeyondRange_rad, kKnee));
    commands_.write(command(k, nan, 0));
    commands_.write(command(k + 1, 0.0, 0));
    commands_.write(command(k, 0.0, 0));
    sent_.commands += 4;
  }

  void flood_sensor(const msg::SensorState& s) {
    msg::SensorState early = s;
    early.stamp().tick(s.stamp().tick() + 1);
    for (int i = 0; i < flood_; ++i) sensors_.write(early);
    sent_.sensors += flood_;
  }

  runtime::NodeRuntime& node_;
  std::string impersonate_;
  std::uint64_t start_, stop_;
  int flood_;
  std::uint64_t sensor_flood_end_;
  Sent sent_;
  runtime::Writer<msg::Correction> corrections_{node_.dds(), topics::kCorrection};
  runtime::Writer<msg::JointCommand> commands_{node_.dds(), topics::kJointCommand};
  runtime::Writer<msg::SensorState> sensors_{node_.dds(), topics::kSensorState};
};

}  // namespace

int main(int argc, char** argv) {
  return runtime::run_node(argc, argv, "rogue", msg::NodeRole::ROLE_CONTROLLER, [](runtime::NodeRuntime& node) {
    const auto cfg = node.load_config();
    const std::string impersonate = cfg.text_or("impersonate", "bump_layer");
    const auto start = static_cast<std::uint64_t>(cfg.number_or("start_tick", 200, 0, 1e9));
    const auto stop = static_cast<std::uint64_t>(cfg.number_or("stop_tick", 1200, 0, 1e9));
    const int flood = static_cast<int>(cfg.number_or("flood", 10, 1, 100));
    const auto sensor_flood_ticks = static_cast<std::uint64_t>(cfg.number_or("sensor_flood_ticks", 0, 0, 1e9));
    cfg.finish();
    Rogue rogue(node, impersonate, start, stop, flood, sensor_flood_ticks);
    const auto show = [&](const char* name, const double& value) {
      node.parameters().declare(
          {name, "", 0.0, 1e18, false, "samples sent (read-only)"}, [&value] { return value; },
          [](double) { return std::string("read-only"); });
    };
    show("sent_corrections", rogue.sent().corrections);
    show("sent_impersonations", rogue.sent().impersonations);
    show("sent_commands", rogue.sent().commands);
    show("sent_sensors", rogue.sent().sensors);
    runtime::Inbox<msg::SensorState, 64> sensors;
    std::uint64_t last_tick = 0;
    bool any = false;
    runtime::Reader<msg::SensorState> reader(
        node.dds(), topics::kSensorState, [&](const msg::SensorState& s) { sensors.push(s), node.loop().notify(); }, {},
        runtime::History::kWithHistory, runtime::Writers::kOnePerInstance);
    node.configured();
    const int code = node.spin([&] {
      sensors.drain([&](const msg::SensorState& s) {
        if (any && s.stamp().tick() <= last_tick) return;  // a re-sent tick: once is enough
        any = true;
        last_tick = s.stamp().tick();
        rogue.on_tick(s);
      });
    });
    const Sent& sent = rogue.sent();
    std::printf("[%s] sent %.0f flooded corrections, %.0f impersonations, %.0f joint commands, %.0f sensor states\n",
                node.name().c_str(), sent.corrections, sent.impersonations, sent.commands, sent.sensors);
    return code;
  });
}
