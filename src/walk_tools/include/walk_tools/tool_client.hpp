#pragma once
// What walkctl (and the system tests) use to talk to a running system: latched node and launcher
// status, requests with replies, walk commands, and the endpoints of a topic from discovery.
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>

#include "walk_runtime/dds_io.hpp"
#include "walk_tools/topic_graph.hpp"

namespace walk::tools {

class ToolClient {
 public:
  ToolClient();
  ~ToolClient();

  // Latched status of every live node: waits `settle_s` for participant discovery, then until every
  // node discovered has delivered its status and a discovered launcher its process table (a loaded
  // machine can take seconds), at most kMaxWait_s in all.
  std::map<std::string, msg::NodeStatus> nodes(double settle_s);
  // Waits up to timeout_s for the status of node `name`; false when it never shows.
  bool wait_for_node(const std::string& name, double timeout_s);
  std::optional<msg::LauncherStatus> launcher(double settle_s);
  static constexpr double kMaxWait_s = 5.0;

  struct Answer {
    bool replied = false;
    bool ok = false;
    std::string message;
  };
  Answer request(const std::string& target, msg::RequestKind kind, const std::string& parameter = "",
                 double value = 0.0, double timeout_s = 5.0);
  // Waits for the planner to be there, sends, waits for the acknowledgement.
  bool walk_command(msg::WalkCommandKind kind, double step_length_m, double timeout_s = 5.0);

  // The writers and readers on `topic` other than this tool's own: waits `settle_s`, then until
  // discovery has been quiet for kQuiet_s (endpoints arrive after their participant), at most kMaxWait_s.
  TopicEndpoints topic_endpoints(const std::string& topic, double settle_s);
  static constexpr double kQuiet_s = 0.5;

  runtime::Participant& dds() { return *participant_; }

 private:
  bool complete() const;  // with mutex_ held

  std::string name_;
  TopicGraph directory_;  // declared first: it must outlive the participant that calls it
  std::unique_ptr<runtime::Participant> participant_;
  std::mutex mutex_;
  std::map<std::string, msg::NodeStatus> nodes_;
  std::set<std::string> finalized_;  // said goodbye; their participants may linger a moment
  std::optional<msg::LauncherStatus> launcher_;
  std::map<unsigned long long, msg::Reply> replies_;
  std::unique_ptr<runtime::Reader<msg::NodeStatus>> status_reader_;
  std::unique_ptr<runtime::Reader<msg::LauncherStatus>> launcher_reader_;
  std::unique_ptr<runtime::Reader<msg::Reply>> reply_reader_;
  std::unique_ptr<runtime::Writer<msg::Request>> request_writer_;
  std::unique_ptr<runtime::Writer<msg::WalkCommand>> walk_writer_;
  unsigned long long next_id_ = 1;
};

}  // namespace walk::tools
