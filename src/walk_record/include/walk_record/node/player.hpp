#pragma once
// Replays a recording: every message's recorded payload is written on its topic with the raw type
// support, keeping its recorded publish time as the DDS source timestamp. Real time scaled by
// `rate` (message spacing from the log times), or --fast: each message is written once every
// reader acknowledged the one before, as fast as the subscribers take it.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "walk_record/mcap_reader.hpp"
#include "walk_record/node/raw_topic_writer.hpp"
#include "walk_record/node/topic_selection.hpp"

namespace walk_record::node {

struct PlayOptions {
  double rate = 1.0;  // 2 = twice as fast; ignored with `fast`
  bool fast = false;
  TopicSelection selection;         // of the recorded topics
  double wait_for_readers_s = 3.0;  // before the first message: until every topic has a reader
  double ack_timeout_s = 5.0;       // --fast, and the final wait before returning
};

struct PlayReport {
  std::uint64_t written = 0;
  std::uint64_t failed = 0;                 // refused by DDS
  std::uint64_t unacknowledged = 0;         // --fast: a reader did not acknowledge within the timeout
  std::vector<std::string> skipped_topics;  // not a type of the system, or not selected
  std::vector<std::string> topics_without_reader;
  bool interrupted = false;
};

class Player {
 public:
  // Creates a writer per selected channel of `reader` (which must stay open). Throws
  // std::runtime_error when no channel can be played.
  Player(walk::runtime::Participant& participant, const mcap::McapReader& reader, PlayOptions options);
  ~Player();

  // Plays the file once. `sleep_until_s(seconds)` waits on the caller's clock and returns false when
  // the user asked to stop (SIGINT); it is also polled between messages in --fast mode.
  mcap::Result<PlayReport> play(const std::function<bool(double)>& wait_s);

 private:
  void wait_for_readers(PlayReport& report, const std::function<bool(double)>& wait_s);

  const mcap::McapReader& reader_;
  PlayOptions options_;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  walk::runtime::Participant& participant_;
  std::vector<std::unique_ptr<RawTopicWriter>> writers_;  // by channel id (nullptr: not played)
  std::vector<std::string> skipped_;
};

}  // namespace walk_record::node
