// walk_record [--name recorder] [--config FILE.yaml] [--set key=value]... [--inactive]
// Records the system's topics into an MCAP file until SIGINT/SIGTERM. Config keys (all optional):
//   output: runs/recording-{stamp}.mcap   # relative to the working directory; {stamp} = local time
//   overwrite: false                      # false: NAME.mcap taken -> records to NAME-1.mcap, -2, ...
//   topics: {allow: ["walk/*"], block: ["walk/sim/*"]}   # '*' wildcards; no allow list = all
//   compression: zstd                     # zstd | lz4 | none
//   chunk_kib: 1024                       # chunk size: bigger compresses better, a crash loses one
//   queue_mib: 64                         # how far the file thread may fall behind before drops
//   robot_description: config/robot/surena_v.urdf   # URDF embedded for Foxglove's 3D panel; "" = none
// Active = recording; `walkctl disable recorder` pauses (samples discarded), enable resumes.
// Status: rejected_inputs = messages that did not reach the file; parameters n/<topic> = messages
// recorded per topic (read-only); message = file, total and drops.
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>

#include "walk_config/robot_description_key.hpp"
#include "walk_record/node/recorder.hpp"
#include "walk_record/node/recording_files.hpp"
#include "walk_runtime/node.hpp"
#include "walk_runtime/node_main.hpp"
#include "walk_runtime/roll_call.hpp"

using namespace walk;
using walk_record::node::Recorder;
using walk_record::node::RecorderOptions;

namespace {

walk_record::mcap::Compression compression_named(const std::string& name) {
  if (name == "lz4") return walk_record::mcap::Compression::kLz4;
  if (name == "none") return walk_record::mcap::Compression::kNone;
  return walk_record::mcap::Compression::kZstd;
}

RecorderOptions read_options(const config::ConfigReader& cfg, bool& overwrite) {
  RecorderOptions options;
  options.output_path =
      walk_record::node::expand_output_path(cfg.text_or("output", "runs/recording-{stamp}.mcap"), std::time(nullptr));
  walk_record::node::RecorderKeys keys;
  config::read_params(cfg, walk_record::node::RecorderKeys::describe(), keys);
  overwrite = keys.overwrite;
  std::vector<std::string> allow, block;
  if (cfg.has("topics")) {
    const auto topics = cfg.section("topics");
    allow = topics.texts_or("allow", {});
    block = topics.texts_or("block", {});
    topics.finish();
  }
  options.selection = walk_record::node::TopicSelection(allow, block);
  options.writer.compression = compression_named(cfg.choice_or("compression", "zstd", {"zstd", "lz4", "none"}));
  options.writer.chunk_target_bytes = static_cast<std::size_t>(keys.chunk_kib) << 10;
  options.queue_bytes = static_cast<std::size_t>(keys.queue_mib) << 20;
  options.robot_description_path = walk::config::robot_description_path(cfg, "robot_description");
  const auto& urdf = options.robot_description_path;
  std::error_code error;
  if (!urdf.empty() && !(std::filesystem::is_regular_file(urdf) && std::filesystem::file_size(urdf, error) > 0 &&
                         std::ifstream(urdf).good())) {
    cfg.fail("robot_description", "a readable URDF file (or \"\" for none)",
             YAML::Node(options.robot_description_path));
  }
  cfg.finish();
  return options;
}

// Before a new recording: what an earlier, killed recorder left next to the output.
void recover_leftovers_near(const std::string& output_path) {
  const auto directory = std::filesystem::path(output_path).parent_path();
  for (const auto& item : walk_record::node::recover_leftovers(directory.empty() ? "." : directory.string())) {
    if (item.recovered_path.empty()) {
      std::fprintf(stderr, "walk_record: cannot recover %s: %s\n", item.tmp_path.c_str(), item.summary.c_str());
    } else {
      std::fprintf(stderr, "walk_record: recovered %s -> %s (%s)\n", item.tmp_path.c_str(), item.recovered_path.c_str(),
                   item.summary.c_str());
    }
  }
}

std::string short_topic(const std::string& topic) { return topic.rfind("walk/", 0) == 0 ? topic.substr(5) : topic; }

// Configure (options, recovery of a killed recorder's files, the recording participant), then record
// until stopped and close the file. A configuration error throws before node.configured(): run_node
// reports it as the node's error state and exits 2.
class RecorderProcess {
 public:
  explicit RecorderProcess(runtime::NodeRuntime& node)
      : node_(node),
        options_(read_options(node.load_config(), overwrite_)),
        // walk/record/progress: how far the recording is complete; a lockstep simulator keeps close to it.
        progress_writer_(node.dds(), topics::kRecordProgress),
        // Its own participant: the node's participant already holds the typed NodeStatus/Request/Reply
        // types under the names the raw types must be registered with.
        recording_(node.name() + "_recording", runtime::domain_id_from_env()),
        recorder_(recording_, prepared(options_)) {
    declare_counts();
    node.on_activate([this] { recorder_.set_recording(true); });
    node.on_deactivate([this] { recorder_.set_recording(false); });
  }

  int run() {
    recorder_.set_recording(node_.active());
    std::fprintf(stderr, "walk_record: recording %zu topics to %s\n", recorder_.counts().size(),
                 options_.output_path.c_str());
    const int code = node_.spin([this] { on_wake(); });
    return close() ? code : 1;
  }

 private:
  // Only now touch the disk: under --check-config the first node.dds() has already ended the check.
  RecorderOptions& prepared(RecorderOptions& options) {
    const auto directory = std::filesystem::path(options.output_path).parent_path();
    if (!directory.empty()) std::filesystem::create_directories(directory);
    recover_leftovers_near(options.output_path);
    // After recovery: a recovered file may now hold the configured name (a recorder restarted by the
    // launcher after a crash), and a .tmp still there belongs to a live recorder.
    if (!overwrite_) options.output_path = walk_record::node::free_output_path(options.output_path);
    options.on_progress = [this](std::uint64_t tick) {
      msg::RecordProgress progress;
      progress.stamp().tick(tick);
      progress_writer_.write(progress);
    };
    return options;
  }

  // The node publishes its status once more after the recorder is gone: the getters read a copy.
  // matched/<topic>: what the lockstep roll call waits for (walk_runtime/roll_call.hpp).
  void declare_counts() {
    for (const auto& count : recorder_.counts()) {
      const std::string topic = count.topic;
      (*recorded_)[topic] = 0.0;
      auto recorded = recorded_;
      node_.parameters().declare(
          {"n/" + short_topic(topic), "messages", 0.0, 1e18, false, "recorded on " + topic + " (read-only)"},
          [recorded, topic] { return recorded->at(topic); }, read_only);
      if (!runtime::recorder_must_match(topic)) continue;
      (*matched_)[topic] = static_cast<double>(count.matched_writers);
      auto matched = matched_;
      node_.parameters().declare(
          {runtime::matched_writers_parameter(topic), "writers", 0.0, 1e6, false,
           "writers matched on " + topic + " (read-only)"},
          [matched, topic] { return matched->at(topic); }, read_only);
    }
  }

  static std::string read_only(double) { return "read-only: a count kept by the recorder"; }

  void on_wake() {
    std::uint64_t total = 0;
    for (const auto& c : recorder_.counts()) {
      total += c.recorded;
      (*recorded_)[c.topic] = static_cast<double>(c.recorded);
      if (matched_->count(c.topic) != 0) (*matched_)[c.topic] = static_cast<double>(c.matched_writers);
    }
    const std::uint64_t dropped = recorder_.dropped_total();
    for (; dropped_reported_ < dropped; ++dropped_reported_) node_.count_rejected_input();
    std::ostringstream message;
    message << total << " msgs, " << dropped << " dropped, " << recorder_.lost_upstream() << " lost upstream -> "
            << options_.output_path;
    node_.set_message(message.str());
    if (!recorder_.write_error().empty() && node_.state() != runtime::NodeState::STATE_ERROR) {
      node_.fail("writing " + options_.output_path + ": " + recorder_.write_error());
    }
  }

  bool close() {
    const auto closed = recorder_.close();
    for (const auto& c : recorder_.counts()) {
      std::fprintf(stderr, "walk_record: %-30s %10llu recorded %6llu dropped %6llu lost\n", c.topic.c_str(),
                   static_cast<unsigned long long>(c.recorded), static_cast<unsigned long long>(c.dropped),
                   static_cast<unsigned long long>(c.lost));
    }
    if (!closed) {
      std::fprintf(stderr, "walk_record: closing %s failed: %s\n", options_.output_path.c_str(),
                   closed.message().c_str());
      return false;
    }
    std::fprintf(stderr, "walk_record: closed %s (%llu dropped, %llu lost upstream)\n", options_.output_path.c_str(),
                 static_cast<unsigned long long>(recorder_.dropped_total()),
                 static_cast<unsigned long long>(recorder_.lost_upstream()));
    return true;
  }

  runtime::NodeRuntime& node_;
  bool overwrite_ = false;
  RecorderOptions options_;
  runtime::Writer<msg::RecordProgress> progress_writer_;
  runtime::Participant recording_;
  Recorder recorder_;
  std::shared_ptr<std::map<std::string, double>> recorded_ = std::make_shared<std::map<std::string, double>>();
  std::shared_ptr<std::map<std::string, double>> matched_ = std::make_shared<std::map<std::string, double>>();
  std::uint64_t dropped_reported_ = 0;
};

}  // namespace

int main(int argc, char** argv) {
  return runtime::run_node(argc, argv, "recorder", msg::NodeRole::ROLE_RECORDER, [](runtime::NodeRuntime& node) {
    RecorderProcess recorder(node);
    node.configured();
    return recorder.run();
  });
}
