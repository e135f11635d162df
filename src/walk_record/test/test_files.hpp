#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "walk_record/mcap_reader.hpp"
#include "walk_record/mcap_writer.hpp"

// Helpers shared by the walk_mcap tests: a deterministic multi-channel recording and file access.
namespace walk_record::mcap::test {

struct TestMessage {
  std::uint16_t channel_id = 0;
  std::uint32_t sequence = 0;
  std::uint64_t log_time_ns = 0;
  std::uint64_t publish_time_ns = 0;
  std::vector<std::uint8_t> data;
};

bool operator==(const TestMessage& a, const TestMessage& b);
std::ostream& operator<<(std::ostream& out, const TestMessage& message);

/// A fresh path under the test temp directory (nothing is created).
std::string temp_path(const std::string& name);

/// Writes `message_count` messages round-robin on three channels (two schemas) with payload
/// sizes between 20 and 420 bytes. Log times are unique; channel 3 is stamped 2.5 us early, so
/// arrival order is not log-time order. Returns the messages in arrival (file) order.
std::vector<TestMessage> write_recording(McapWriter& writer, const std::string& path, int message_count);

/// The schema/channel layout write_recording() uses.
constexpr int kRecordingChannels = 3;
constexpr int kRecordingSchemas = 2;
extern const char* const kRecordingTopics[kRecordingChannels];

/// Every message of a file in the reader's log-time order; an error fails the calling test.
std::vector<TestMessage> read_all(const McapReader& reader);
/// `messages` sorted by log time (stable), the order McapReader must produce.
std::vector<TestMessage> in_log_time_order(std::vector<TestMessage> messages);

std::vector<std::uint8_t> read_file(const std::string& path);
void write_file(const std::string& path, const std::uint8_t* data, std::size_t size);
bool file_exists(const std::string& path);

}  // namespace walk_record::mcap::test
