#include "walk_record/node/recorder.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <stdexcept>

#include <fastdds/dds/domain/DomainParticipant.hpp>

#include "walk_interfaces/idl_text.hpp"
#include "walk_runtime/wall_clock.hpp"

namespace walk_record::node {
namespace dds = eprosima::fastdds::dds;

namespace {

const char* profile_name(walk::runtime::QosProfile profile) {
  switch (profile) {
    case walk::runtime::QosProfile::kControlLoop: return "control_loop";
    case walk::runtime::QosProfile::kState: return "state";
    case walk::runtime::QosProfile::kEvent: return "event";
  }
  return "?";
}

constexpr double kFilePollPeriod_s = 0.02;
constexpr const char* kRobotDescriptionTopic = "robot_description";
constexpr const char* kStringType = "std_msgs::msg::String";
constexpr const char* kStringIdl = "module std_msgs { module msg { struct String { string data; }; }; };\n";

void check(const mcap::Status& status) {
  if (!status) throw std::runtime_error(status.message());
}

// One string field in XCDR1 little endian: encapsulation header, uint32 length with the NUL, bytes, NUL.
std::vector<std::uint8_t> cdr_string_message(const std::string& text) {
  std::vector<std::uint8_t> out = {0x00, 0x01, 0x00, 0x00};
  const auto length = static_cast<std::uint32_t>(text.size() + 1);
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<std::uint8_t>(length >> (8 * i)));
  out.insert(out.end(), text.begin(), text.end());
  out.push_back(0);
  return out;
}

}  // namespace

Recorder::Recorder(walk::runtime::Participant& participant, RecorderOptions options)
    : options_(std::move(options)), writer_(options_.writer), queue_(options_.queue_bytes), participant_(&participant) {
  const mcap::Status opened = writer_.open(options_.output_path);
  if (!opened) throw std::runtime_error(opened.message());
  subscriber_ = participant.raw()->create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT);
  if (subscriber_ == nullptr) throw std::runtime_error("cannot create the recorder's DDS subscriber");
  // The file thread owns the writer from here on; channels are added before it starts.
  // The robot description first: it may still fail, and no reader exists yet to deliver into a half-made
  // recorder.
  if (!options_.robot_description_path.empty()) add_robot_description(options_.robot_description_path);
  add_channels(participant);
  file_thread_ = std::thread([this] { write_loop(); });
}

Recorder::~Recorder() { close(); }

void Recorder::add_channels(walk::runtime::Participant& participant) {
  std::map<std::string, std::uint16_t> schema_of_type;
  for (const auto& topic : options_.selection.of_system()) {
    if (topic.topic == walk::topics::kRecordProgress.name) continue;  // our own report to the driver
    const std::string type(topic.type_name);
    if (schema_of_type.count(type) == 0) {
      const char* idl = walk::msg::idl_text_of(type);
      if (idl == nullptr) throw std::runtime_error("no IDL defines the type " + type);
      auto schema = writer_.add_schema(type, "omgidl", idl);
      if (!schema) throw std::runtime_error(schema.status().message());
      schema_of_type[type] = schema.value();
    }
    const std::map<std::string, std::string> metadata{{"dds_type", type},
                                                      {"qos_profile", profile_name(topic.delivery)}};
    auto channel = writer_.add_channel(schema_of_type[type], std::string(topic.topic), "cdr", metadata);
    if (!channel) throw std::runtime_error(channel.status().message());
    readers_.push_back(std::make_unique<RawTopicReader>(participant, subscriber_, topic, channel.value(), queue_,
                                                        recording_, progress_observer(std::string(topic.topic))));
    if (topic.topic == walk::topics::kJointCommand.name) {
      std::lock_guard<std::mutex> lock(progress_mutex_);
      command_reader_ = readers_.back().get();
    }
  }
  if (readers_.empty()) throw std::runtime_error("no topic of the system is selected by topics.allow / topics.block");
}

// The URDF as an attachment (what MCAP tools list) and as a latched-style channel with one message
// (what Foxglove's 3D panel reads a robot model from), stamped now.
void Recorder::add_robot_description(const std::string& urdf_path) {
  std::ifstream file(urdf_path, std::ios::binary);
  const std::string urdf((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  if (!file || urdf.empty()) throw std::runtime_error("cannot read the robot description '" + urdf_path + "'");
  const std::uint64_t now = walk::runtime::wall_time_ns();
  mcap::AttachmentRecord attachment;
  attachment.log_time_ns = attachment.create_time_ns = now;
  attachment.name = std::filesystem::path(urdf_path).filename().string();
  attachment.media_type = "application/xml";
  attachment.data.assign(urdf.begin(), urdf.end());
  check(writer_.add_attachment(attachment));
  const auto schema = writer_.add_schema(kStringType, "omgidl", kStringIdl);
  check(schema.status());
  const auto channel = writer_.add_channel(schema.value(), kRobotDescriptionTopic, "cdr", {{"dds_type", kStringType}});
  check(channel.status());
  const std::vector<std::uint8_t> cdr = cdr_string_message(urdf);
  check(writer_.write(channel.value(), 0, now, now, cdr.data(), cdr.size()));
}

RawTopicReader::OnTick Recorder::progress_observer(const std::string& topic) {
  if (!options_.on_progress) return {};
  const bool sensor = topic == walk::topics::kSensorState.name;
  if (!sensor && topic != walk::topics::kJointCommand.name) return {};
  return [this, sensor](std::uint64_t tick) {
    std::lock_guard<std::mutex> lock(progress_mutex_);
    std::int64_t& newest = sensor ? newest_sensor_tick_ : newest_command_tick_;
    newest = std::max(newest, static_cast<std::int64_t>(tick));
    report_progress();
  };
}

// Under progress_mutex_. With no commander (a sensor-only run) the sensor state alone counts.
void Recorder::report_progress() {
  const bool commanded = command_reader_ != nullptr && command_reader_->matched_writers() > 0;
  const std::int64_t progress = commanded ? std::min(newest_sensor_tick_, newest_command_tick_) : newest_sensor_tick_;
  if (progress <= reported_tick_) return;
  reported_tick_ = progress;
  options_.on_progress(static_cast<std::uint64_t>(progress));
}

void Recorder::write_loop() {
  RecordBatch batch;
  while (queue_.take(batch, kFilePollPeriod_s)) {
    for (const QueuedMessage& m : batch.messages) {
      const mcap::Status written =
          writer_.write(m.channel_id, m.sequence, m.log_time_ns, m.publish_time_ns, batch.data_of(m), m.size);
      if (!written) {
        write_failures_.fetch_add(1, std::memory_order_relaxed);
        std::lock_guard<std::mutex> lock(error_mutex_);
        if (write_error_.empty()) write_error_ = written.message();
      }
    }
  }
}

mcap::Status Recorder::close() {
  if (closed_) return mcap::Status::ok();
  final_counts_ = counts();
  closed_ = true;
  readers_.clear();  // no DDS thread pushes after this
  queue_.close();
  if (file_thread_.joinable()) file_thread_.join();
  if (subscriber_ != nullptr) participant_->raw()->delete_subscriber(subscriber_);
  subscriber_ = nullptr;
  return writer_.close();
}

std::vector<TopicCounts> Recorder::counts() const {
  if (closed_) return final_counts_;
  std::vector<TopicCounts> out;
  for (const auto& reader : readers_) {
    out.push_back({reader->topic(), reader->recorded(), reader->dropped(), reader->lost(), reader->matched_writers()});
  }
  return out;
}

std::uint64_t Recorder::dropped_total() const { return write_failures_.load() + queue_.refused(); }

std::uint64_t Recorder::lost_upstream() const {
  std::uint64_t total = 0;
  for (const auto& count : counts()) {
    const auto* info = walk::topics::find(count.topic);
    if (info != nullptr && info->delivery != walk::runtime::QosProfile::kState) total += count.lost;
  }
  return total;
}

std::string Recorder::write_error() const {
  std::lock_guard<std::mutex> lock(error_mutex_);
  return write_error_;
}

}  // namespace walk_record::node
