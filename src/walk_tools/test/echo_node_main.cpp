// A two-role test node for the runtime's system test: `role: source` publishes SensorState ticks at
// `rate_hz` like a sensor driver; `role: relay` answers each tick with a Correction whose ankle_dz is
// gain * tick while active and 0 while inactive. Small, but it is the same NodeRuntime every process uses.
#include <chrono>
#include <cstdio>

#include "walk_runtime/node.hpp"

using namespace walk;

int main(int argc, char** argv) {
  try {
    runtime::NodeRuntime node(runtime::parse_node_args(argc, argv, "echo"));
    const auto cfg = node.load_config();
    const std::string role = cfg.choice_or("role", "relay", {"source", "relay"});
    double gain = cfg.number_or("gain", 1.0, 0.0, 100.0);
    const double rate_hz = cfg.number_or("rate_hz", 100.0, 1.0, 1000.0);
    cfg.finish();
    node.parameters().declare({"gain", "m per tick", 0.0, 100.0, true, "ankle_dz per tick"}, &gain);

    std::unique_ptr<runtime::Writer<msg::SensorState>> sensor_writer;
    std::unique_ptr<runtime::Writer<msg::Correction>> correction_writer;
    std::unique_ptr<runtime::Reader<msg::SensorState>> sensor_reader;
    runtime::Inbox<msg::SensorState> inbox;
    if (role == "source") {
      sensor_writer = std::make_unique<runtime::Writer<msg::SensorState>>(node.dds(), topics::kSensorState);
    } else {
      correction_writer = std::make_unique<runtime::Writer<msg::Correction>>(node.dds(), topics::kCorrection);
      sensor_reader = std::make_unique<runtime::Reader<msg::SensorState>>(node.dds(), topics::kSensorState,
                                                                          [&](const msg::SensorState& s) {
                                                                            inbox.push(s);
                                                                            node.loop().notify();
                                                                          });
    }
    node.configured();
    std::uint64_t tick = 0;
    auto next = std::chrono::steady_clock::now();
    const auto period =
        std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(1.0 / rate_hz));
    const int code = node.spin(
        [&] {
          if (sensor_writer) {
            while (std::chrono::steady_clock::now() >= next) {
              msg::SensorState s;
              s.stamp().tick(tick);
              s.stamp().time_s(static_cast<double>(tick) / rate_hz);
              sensor_writer->write(s);
              node.record_tick(tick++);
              next += period;
            }
            return;
          }
          inbox.drain([&](const msg::SensorState& s) {
            msg::Correction c;
            c.stamp(s.stamp());
            c.source(node.name());
            c.feet()[0].ankle_dz(node.active() ? gain * static_cast<double>(s.stamp().tick()) : 0.0);
            correction_writer->write(c);
            node.record_tick(s.stamp().tick());
          });
        },
        role == "source" ? 0.5 / rate_hz : 0.1);
    // As the real driver does (DriverProcess::Sink::flush): the readers acknowledge the last ticks before
    // the writer goes, so a recording holds every tick the final status counts.
    if (sensor_writer) sensor_writer->wait_for_acks(1.0);
    if (correction_writer) correction_writer->wait_for_acks(1.0);
    return code;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "walk_echo_node: %s\n", e.what());
    return 2;
  }
}
