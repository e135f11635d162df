#include "walk_record/node/player.hpp"

#include <chrono>
#include <stdexcept>
#include <thread>

#include <fastdds/dds/domain/DomainParticipant.hpp>

namespace walk_record::node {
namespace dds = eprosima::fastdds::dds;
using walk::runtime::QosProfile;

namespace {

// The profile the recorder noted for the channel; else the system's table; else an event.
QosProfile profile_of(const mcap::ChannelRecord& channel) {
  const auto found = channel.metadata.find("qos_profile");
  if (found != channel.metadata.end()) {
    if (found->second == "control_loop") return QosProfile::kControlLoop;
    if (found->second == "state") return QosProfile::kState;
    if (found->second == "event") return QosProfile::kEvent;
  }
  const auto* info = walk::topics::find(channel.topic);
  return info != nullptr ? info->delivery : QosProfile::kEvent;
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

Player::Player(walk::runtime::Participant& participant, const mcap::McapReader& reader, PlayOptions options)
    : reader_(reader), options_(std::move(options)), participant_(participant) {
  publisher_ = participant.raw()->create_publisher(dds::PUBLISHER_QOS_DEFAULT);
  if (publisher_ == nullptr) throw std::runtime_error("cannot create the player's DDS publisher");
  for (const auto& [id, channel] : reader.channels()) {
    const mcap::SchemaRecord* schema = reader.schema_of(channel);
    if (writers_.size() <= id) writers_.resize(id + 1u);
    if (schema == nullptr || !make_generated_type(schema->name) || !options_.selection.selected(channel.topic)) {
      skipped_.push_back(channel.topic);
      continue;
    }
    writers_[id] =
        std::make_unique<RawTopicWriter>(participant, publisher_, channel.topic, schema->name, profile_of(channel));
  }
  bool any = false;
  for (const auto& writer : writers_) any = any || writer != nullptr;
  if (!any) throw std::runtime_error("no recorded topic is selected and of a type of walk_msgs.idl");
}

Player::~Player() {
  writers_.clear();
  participant_.raw()->delete_publisher(publisher_);
}

void Player::wait_for_readers(PlayReport& report, const std::function<bool(double)>& wait_s) {
  const auto start = std::chrono::steady_clock::now();
  const auto all_matched = [&] {
    for (const auto& writer : writers_) {
      if (writer && writer->matched() == 0) return false;
    }
    return true;
  };
  while (!all_matched() && seconds_since(start) < options_.wait_for_readers_s && wait_s(0.01)) {
  }
  for (const auto& writer : writers_) {
    if (writer && writer->matched() == 0) report.topics_without_reader.push_back(writer->topic());
  }
}

mcap::Result<PlayReport> Player::play(const std::function<bool(double)>& wait_s) {
  PlayReport report;
  report.skipped_topics = skipped_;
  wait_for_readers(report, wait_s);
  mcap::MessageCursor cursor = reader_.messages();
  const auto start = std::chrono::steady_clock::now();
  bool first = true;
  std::uint64_t first_log_ns = 0;
  for (mcap::MessageView m; cursor.next(m);) {
    RawTopicWriter* writer = m.channel_id < writers_.size() ? writers_[m.channel_id].get() : nullptr;
    if (writer == nullptr) continue;
    if (first) first_log_ns = m.log_time_ns;
    first = false;
    if (!options_.fast) {
      const double due_s = static_cast<double>(m.log_time_ns - first_log_ns) * 1e-9 / options_.rate;
      for (double ahead = due_s - seconds_since(start); ahead > 0.0; ahead = due_s - seconds_since(start)) {
        if (!wait_s(ahead)) {
          report.interrupted = true;
          return report;
        }
      }
    } else if (!wait_s(0.0)) {
      report.interrupted = true;
      return report;
    }
    if (!writer->write(m.data, m.size, m.publish_time_ns)) {
      ++report.failed;
      continue;
    }
    ++report.written;
    if (options_.fast && !writer->wait_for_acks(options_.ack_timeout_s)) ++report.unacknowledged;
  }
  if (!cursor.status()) return cursor.status();
  for (const auto& writer : writers_) {
    if (writer && !writer->wait_for_acks(options_.ack_timeout_s)) ++report.unacknowledged;
  }
  return report;
}

}  // namespace walk_record::node
