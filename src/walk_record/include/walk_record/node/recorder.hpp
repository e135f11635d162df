#pragma once
// Records the selected topics of the system into one MCAP file (zstd chunks): a RawTopicReader per
// topic pushes payloads into a RecordQueue from the DDS threads, and one file thread drains the
// queue into the McapWriter. Schema per type: name = the IDL's fully qualified type, encoding
// omgidl, data = the whole IDL file that defines it (walk_msgs.idl or foxglove_msgs.idl); channel
// message encoding cdr. The robot's URDF, when given, goes in as an attachment and as the one message
// of a `robot_description` channel (std_msgs::msg::String, ROS's convention), for Foxglove's 3D panel.
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "walk_config/param_table.hpp"
#include "walk_record/mcap_writer.hpp"
#include "walk_record/node/raw_topic_reader.hpp"
#include "walk_record/node/record_queue.hpp"
#include "walk_record/node/topic_selection.hpp"

namespace walk_record::node {

/// The recorder's number and flag keys (walk_record's main reads the text keys, `output`, `topics`,
/// `compression` and `robot_description`, beside them); rendered in docs/parameters.md.
struct RecorderKeys {
  bool overwrite = false;  ///< false: an existing NAME.mcap makes the recording NAME-1.mcap, -2, ...
  int chunk_kib = 1024;
  int queue_mib = 64;

  static const walk::config::ParamTable<RecorderKeys>& describe() {
    static const walk::config::ParamTable<RecorderKeys> table{
        {"overwrite", &RecorderKeys::overwrite, false,
         "replace an existing output file (off: record to NAME-1.mcap, -2, ... instead)"},
        {"chunk_kib", "KiB", &RecorderKeys::chunk_kib, 1, 262144, false,
         "MCAP chunk size: bigger compresses better, a crash loses one chunk"},
        {"queue_mib", "MiB", &RecorderKeys::queue_mib, 1, 4096, false,
         "how far the file thread may fall behind the DDS readers before samples are dropped"},
    };
    return table;
  }
};

struct RecorderOptions {
  std::string output_path;  // final name; written as output_path + ".tmp" until close()
  TopicSelection selection;
  mcap::WriterOptions writer;
  std::size_t queue_bytes = std::size_t{64} << 20;  // the file thread may fall this far behind
  std::string robot_description_path;               // URDF to embed; "" = none
  // Called (on a DDS thread) when the recorder has received the sensor state and, if anyone commands,
  // the joint command of every tick up to the argument: the source of walk/record/progress.
  std::function<void(std::uint64_t)> on_progress;
};

struct TopicCounts {
  std::string topic;
  std::uint64_t recorded = 0;  // queued for the file
  std::uint64_t dropped = 0;   // refused by a full queue
  std::uint64_t lost = 0;      // reported lost by DDS before it reached us (see lost_upstream)
  int matched_writers = 0;     // writers matched now (at close: then)
};

class Recorder {
 public:
  // Opens the file and subscribes. Throws std::runtime_error naming the file or topic at fault.
  Recorder(walk::runtime::Participant& participant, RecorderOptions options);
  ~Recorder();
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  // Paused: samples are taken from DDS and discarded (not counted as drops).
  void set_recording(bool on) { recording_ = on; }
  // Unsubscribes, writes what is queued, closes and renames the file. Safe to call twice.
  mcap::Status close();

  std::vector<TopicCounts> counts() const;
  // What the recorder itself failed to write: queue refusals and failed writes.
  std::uint64_t dropped_total() const;
  // Samples DDS reported lost on per-tick and event topics: a writer's KEEP_LAST 1 history replaced
  // one before it reached us (the same any subscriber sees). On latched state topics the earlier
  // history a late joiner never gets is also reported lost; that is by design and not counted here.
  std::uint64_t lost_upstream() const;
  // The first failed write to the file, or "" (the disk is full, the file was removed, ...).
  std::string write_error() const;
  const std::string& output_path() const { return options_.output_path; }

 private:
  void add_channels(walk::runtime::Participant& participant);
  void add_robot_description(const std::string& urdf_path);
  RawTopicReader::OnTick progress_observer(const std::string& topic);
  void report_progress();
  void write_loop();

  RecorderOptions options_;
  mcap::McapWriter writer_;
  RecordQueue queue_;
  std::atomic<bool> recording_{true};
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  walk::runtime::Participant* participant_ = nullptr;
  std::vector<std::unique_ptr<RawTopicReader>> readers_;
  std::thread file_thread_;
  std::atomic<std::uint64_t> write_failures_{0};
  mutable std::mutex error_mutex_;
  std::string write_error_;
  std::mutex progress_mutex_;
  std::int64_t newest_sensor_tick_ = -1;  // -1: none yet
  std::int64_t newest_command_tick_ = -1;
  std::int64_t reported_tick_ = -1;
  const RawTopicReader* command_reader_ = nullptr;
  std::vector<TopicCounts> final_counts_;  // taken when the readers go
  bool closed_ = false;
};

}  // namespace walk_record::node
