// The recorder and the player over real DDS in one process (own domain): bytes recorded as typed
// writers sent them, schemas and channels as documented, pause, and a replay typed readers decode.
#include <gtest/gtest.h>

#include <atomic>
#include <map>
#include <mutex>

#include "../../bench/bench_samples.hpp"
#include "node_test_support.hpp"
#include "walk_interfaces/idl_text.hpp"
#include "walk_record/mcap_reader.hpp"
#include "walk_record/node/player.hpp"
#include "walk_record/node/recorder.hpp"
#include "walk_runtime/dds_io.hpp"

using namespace walk_record::node;
namespace bench = walk_record::bench;
namespace mcap = walk_record::mcap;
using walk::runtime::Participant;
using walk::runtime::QosProfile;
using walk::runtime::Reader;
using walk::runtime::Writer;

namespace {

constexpr int kDomain = 36;

struct Recorded {
  std::map<std::string, std::vector<std::vector<std::uint8_t>>> payloads;  // per topic, log-time order
  std::map<std::string, std::string> schema_of_topic;
  std::map<std::string, std::string> qos_of_topic;
};

Recorded read_back(const std::string& path) {
  mcap::McapReader reader;
  const auto opened = reader.open(path);
  EXPECT_TRUE(opened.is_ok()) << opened.message();
  EXPECT_TRUE(reader.verify().is_ok());
  Recorded out;
  for (const auto& [id, channel] : reader.channels()) {
    const auto* schema = reader.schema_of(channel);
    EXPECT_NE(schema, nullptr);
    if (schema == nullptr) continue;
    EXPECT_EQ(schema->encoding, "omgidl");
    EXPECT_EQ(std::string(schema->data.begin(), schema->data.end()), std::string(walk::msg::idl_text()));
    EXPECT_EQ(channel.message_encoding, "cdr");
    out.schema_of_topic[channel.topic] = schema->name;
    out.qos_of_topic[channel.topic] = channel.metadata.count("qos_profile") ? channel.metadata.at("qos_profile") : "";
  }
  auto cursor = reader.messages();
  for (mcap::MessageView m; cursor.next(m);) {
    out.payloads[reader.channels().at(m.channel_id).topic].emplace_back(m.data, m.data + m.size);
  }
  EXPECT_TRUE(cursor.status().is_ok());
  return out;
}

}  // namespace

TEST(RecorderDds, RecordsTheBytesTypedWritersSent) {
  const std::string dir = test::temp_dir("recorder_dds");
  RecorderOptions options;
  options.output_path = dir + "/run.mcap";
  options.selection = TopicSelection({"walk/sensor/state", "walk/control/correction", "walk/node/status"}, {});
  Participant recording("test_recorder", kDomain);
  Participant system("test_system", kDomain);
  Recorder recorder(recording, options);
  Writer<walk::msg::SensorState> sensor(system, walk::topics::kSensorState);
  Writer<walk::msg::Correction> correction(system, walk::topics::kCorrection);
  Writer<walk::msg::NodeStatus> status(system, walk::topics::kNodeStatus);
  ASSERT_TRUE(sensor.wait_for_readers(1, 10) && correction.wait_for_readers(1, 10) && status.wait_for_readers(1, 10));

  constexpr std::uint64_t kTicks = 200;
  for (std::uint64_t tick = 0; tick < kTicks; ++tick) {
    ASSERT_TRUE(sensor.write(bench::sensor_state(tick)));
    ASSERT_TRUE(correction.write(bench::correction(tick, static_cast<int>(tick % 2))));
    ASSERT_TRUE(sensor.wait_for_acks(5) && correction.wait_for_acks(5));  // KEEP_LAST 1 writers: pace them
  }
  ASSERT_TRUE(status.write(bench::node_status(5, 0)));
  ASSERT_TRUE(status.wait_for_acks(5));
  recorder.set_recording(false);
  ASSERT_TRUE(sensor.write(bench::sensor_state(kTicks)));  // paused: not recorded, not a drop
  ASSERT_TRUE(sensor.wait_for_acks(5));
  ASSERT_TRUE(test::eventually([&] {
    for (const auto& c : recorder.counts()) {
      if (c.topic == "walk/node/status" && c.recorded >= 1) return true;
    }
    return false;
  }));
  ASSERT_TRUE(recorder.close().is_ok());
  EXPECT_EQ(recorder.dropped_total(), 0u);
  EXPECT_EQ(recorder.lost_upstream(), 0u);

  const Recorded file = read_back(options.output_path);
  EXPECT_EQ(file.schema_of_topic.at("walk/sensor/state"), "walk::msg::SensorState");
  EXPECT_EQ(file.schema_of_topic.at("walk/node/status"), "walk::msg::NodeStatus");
  EXPECT_EQ(file.qos_of_topic.at("walk/sensor/state"), "control_loop");
  EXPECT_EQ(file.qos_of_topic.at("walk/node/status"), "state");
  EXPECT_EQ(file.schema_of_topic.count("walk/node/reply"), 0u) << "not selected";
  const auto& sensors = file.payloads.at("walk/sensor/state");
  ASSERT_EQ(sensors.size(), kTicks);
  for (std::uint64_t tick = 0; tick < kTicks; ++tick) {
    ASSERT_EQ(sensors[tick], test::serialized(bench::sensor_state(tick))) << "tick " << tick;
  }
  const auto& corrections = file.payloads.at("walk/control/correction");
  ASSERT_EQ(corrections.size(), kTicks);
  EXPECT_EQ(corrections[7], test::serialized(bench::correction(7, 1)));
  ASSERT_EQ(file.payloads.at("walk/node/status").size(), 1u);
  EXPECT_EQ(file.payloads.at("walk/node/status")[0], test::serialized(bench::node_status(5, 0)));
}

TEST(RecorderDds, PlayerRepublishesWhatTypedReadersDecode) {
  const std::string dir = test::temp_dir("player_dds");
  const std::string path = dir + "/play.mcap";
  {
    mcap::McapWriter writer;
    ASSERT_TRUE(writer.open(path).is_ok());
    const auto sensor_schema = writer.add_schema("walk::msg::SensorState", "omgidl", walk::msg::idl_text());
    const auto correction_schema = writer.add_schema("walk::msg::Correction", "omgidl", walk::msg::idl_text());
    const auto sensor =
        writer.add_channel(sensor_schema.value(), "walk/sensor/state", "cdr", {{"qos_profile", "control_loop"}});
    const auto correction = writer.add_channel(correction_schema.value(), "walk/control/correction", "cdr");
    for (std::uint64_t tick = 0; tick < 100; ++tick) {
      const auto s = test::serialized(bench::sensor_state(tick));
      const auto c = test::serialized(bench::correction(tick, static_cast<int>(tick % 2)));
      ASSERT_TRUE(writer.write(sensor.value(), 0, 1000000 * tick, 5, s.data(), s.size()).is_ok());
      ASSERT_TRUE(writer.write(correction.value(), 0, 1000000 * tick + 1, 5, c.data(), c.size()).is_ok());
    }
    ASSERT_TRUE(writer.close().is_ok());
  }
  Participant system("test_system", kDomain + 1);
  std::mutex mutex;
  std::vector<walk::msg::SensorState> sensors;
  std::map<std::string, int> corrections_by_source;
  bool corrections_match = true;
  Reader<walk::msg::SensorState> sensor_reader(system, walk::topics::kSensorState,
                                               [&](const walk::msg::SensorState& s) {
                                                 std::lock_guard<std::mutex> lock(mutex);
                                                 sensors.push_back(s);
                                               });
  Reader<walk::msg::Correction> correction_reader(
      system, walk::topics::kCorrection, [&](const walk::msg::Correction& c) {
        std::lock_guard<std::mutex> lock(mutex);
        const int source = static_cast<int>(c.stamp().tick() % 2);
        corrections_match = corrections_match && c == bench::correction(c.stamp().tick(), source);
        ++corrections_by_source[c.source().to_string()];
      });
  Participant playing("test_player", kDomain + 1);
  mcap::McapReader reader;
  ASSERT_TRUE(reader.open(path).is_ok());
  PlayOptions options;
  options.fast = true;
  Player player(playing, reader, options);
  const auto report = player.play([](double s) {
    std::this_thread::sleep_for(std::chrono::duration<double>(s));
    return true;
  });
  ASSERT_TRUE(report.is_ok()) << report.status().message();
  EXPECT_EQ(report.value().written, 200u);
  EXPECT_EQ(report.value().failed, 0u);
  EXPECT_EQ(report.value().unacknowledged, 0u);
  EXPECT_TRUE(report.value().topics_without_reader.empty());
  ASSERT_TRUE(test::eventually([&] {
    std::lock_guard<std::mutex> lock(mutex);
    return sensors.size() == 100u && corrections_by_source.size() == 2u;
  }));
  std::lock_guard<std::mutex> lock(mutex);
  for (std::uint64_t tick = 0; tick < 100; ++tick) ASSERT_EQ(sensors[tick], bench::sensor_state(tick)) << tick;
  EXPECT_TRUE(corrections_match);
  EXPECT_EQ(corrections_by_source["bench_ctrl0"], 50) << "keyed instances replayed apart";
  EXPECT_EQ(corrections_by_source["bench_ctrl1"], 50);
}

TEST(RecorderDds, PlayerKeepsRecordedSpacingScaledByRate) {
  const std::string dir = test::temp_dir("player_rate");
  const std::string path = dir + "/rate.mcap";
  constexpr std::uint64_t kSpacing_ns = 10000000;  // 10 ms between messages, 0.49 s in all
  {
    mcap::McapWriter writer;
    ASSERT_TRUE(writer.open(path).is_ok());
    const auto schema = writer.add_schema("walk::msg::JointCommand", "omgidl", walk::msg::idl_text());
    const auto channel = writer.add_channel(schema.value(), "walk/commander/joint_command", "cdr");
    for (std::uint64_t tick = 0; tick < 50; ++tick) {
      const auto bytes = test::serialized(bench::joint_command(tick));
      ASSERT_TRUE(
          writer.write(channel.value(), 0, 5000000000 + kSpacing_ns * tick, 1, bytes.data(), bytes.size()).is_ok());
    }
    ASSERT_TRUE(writer.close().is_ok());
  }
  Participant system("test_system", kDomain);
  std::atomic<int> received{0};
  Reader<walk::msg::JointCommand> reader(system, walk::topics::kJointCommand,
                                         [&](const walk::msg::JointCommand&) { ++received; });
  Participant playing("test_player", kDomain);
  mcap::McapReader file;
  ASSERT_TRUE(file.open(path).is_ok());
  const auto play_once = [&](double rate) {
    PlayOptions options;
    options.rate = rate;
    Player player(playing, file, options);
    received = 0;
    const auto start = std::chrono::steady_clock::now();
    const auto report = player.play([](double s) {
      std::this_thread::sleep_for(std::chrono::duration<double>(s));
      return true;
    });
    const double elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_TRUE(report.is_ok() && report.value().written == 50u);
    EXPECT_TRUE(test::eventually([&] { return received.load() == 50; }));
    return elapsed_s;
  };
  const double at_rate_1 = play_once(1.0);
  const double at_rate_4 = play_once(4.0);
  // 49 gaps of 10 ms: 0.49 s at rate 1, 0.1225 s at rate 4; never faster than that, slower only by
  // discovery and scheduling, which both runs share.
  EXPECT_GE(at_rate_1, 0.49);
  EXPECT_GE(at_rate_4, 0.1225);
  EXPECT_LT(at_rate_4, at_rate_1 - 0.2) << "rate 1: " << at_rate_1 << " s, rate 4: " << at_rate_4 << " s";
}
