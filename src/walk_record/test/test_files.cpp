#include "test_files.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <iterator>
#include <ostream>

namespace walk_record::mcap::test {

const char* const kRecordingTopics[kRecordingChannels] = {"/walk/sensors", "/walk/command", "/walk/status"};

bool operator==(const TestMessage& a, const TestMessage& b) {
  return a.channel_id == b.channel_id && a.sequence == b.sequence && a.log_time_ns == b.log_time_ns &&
         a.publish_time_ns == b.publish_time_ns && a.data == b.data;
}

std::ostream& operator<<(std::ostream& out, const TestMessage& message) {
  return out << "{channel " << message.channel_id << ", seq " << message.sequence << ", log " << message.log_time_ns
             << " ns, " << message.data.size() << " bytes}";
}

std::string temp_path(const std::string& name) {
  static int counter = 0;
  return ::testing::TempDir() + "walk_mcap_" + std::to_string(::getpid()) + "_" + std::to_string(counter++) + "_" +
         name;
}

std::vector<TestMessage> write_recording(McapWriter& writer, const std::string& path, int message_count) {
  std::vector<TestMessage> written;
  EXPECT_TRUE(writer.open(path).is_ok());
  const auto sensors =
      writer.add_schema("walk::Sensors", "omgidl", "module walk { struct Sensors { double q[12]; }; };");
  const auto status = writer.add_schema("walk::Status", "omgidl", "module walk { struct Status { string text; }; };");
  EXPECT_TRUE(sensors.is_ok() && status.is_ok());
  std::uint16_t channels[kRecordingChannels] = {};
  for (int c = 0; c < kRecordingChannels; ++c) {
    const std::uint16_t schema = c < 2 ? sensors.value() : status.value();
    const auto channel = writer.add_channel(schema, kRecordingTopics[c], "cdr",
                                            {{"offered_qos_profiles", "reliable"}, {"index", std::to_string(c)}});
    EXPECT_TRUE(channel.is_ok()) << channel.status().message();
    channels[c] = channel.value();
  }
  for (int i = 0; i < message_count; ++i) {
    const int c = i % kRecordingChannels;
    TestMessage message;
    message.channel_id = channels[c];
    message.sequence = static_cast<std::uint32_t>(i / kRecordingChannels);
    message.log_time_ns = 1'000'000'000ull + 1000ull * static_cast<std::uint64_t>(i) - (c == 2 ? 2500 : 0);
    message.publish_time_ns = message.log_time_ns - 40'000;
    message.data.resize(20 + static_cast<std::size_t>((i * 37) % 400));
    for (std::size_t b = 0; b < message.data.size(); ++b) {
      message.data[b] = static_cast<std::uint8_t>((i * 7 + b / 8) & 0xFF);  // compressible
    }
    const Status wrote = writer.write(message.channel_id, message.sequence, message.log_time_ns,
                                      message.publish_time_ns, message.data.data(), message.data.size());
    EXPECT_TRUE(wrote.is_ok()) << wrote.message();
    written.push_back(std::move(message));
  }
  return written;
}

std::vector<TestMessage> read_all(const McapReader& reader) {
  std::vector<TestMessage> messages;
  MessageCursor cursor = reader.messages();
  MessageView view;
  while (cursor.next(view)) {
    messages.push_back({view.channel_id, view.sequence, view.log_time_ns, view.publish_time_ns,
                        std::vector<std::uint8_t>(view.data, view.data + view.size)});
  }
  EXPECT_TRUE(cursor.status().is_ok()) << cursor.status().message();
  return messages;
}

std::vector<TestMessage> in_log_time_order(std::vector<TestMessage> messages) {
  std::stable_sort(messages.begin(), messages.end(),
                   [](const TestMessage& a, const TestMessage& b) { return a.log_time_ns < b.log_time_ns; });
  return messages;
}

std::vector<std::uint8_t> read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::vector<std::uint8_t>(std::istreambuf_iterator<char>(in), {});
}

void write_file(const std::string& path, const std::uint8_t* data, std::size_t size) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
}

bool file_exists(const std::string& path) { return ::access(path.c_str(), F_OK) == 0; }

}  // namespace walk_record::mcap::test
