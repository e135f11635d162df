#pragma once
// What walkctl (and the system tests) use to talk to a running system: latched node and launcher
// status, requests with replies, walk commands.
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "walk_runtime/dds_io.hpp"

namespace walk::tools {

class ToolClient {
 public:
  ToolClient();
  ~ToolClient();

  // Latched status of every live node, after waiting `settle_s` for discovery (longer, up to 3 x
  // settle_s, while statuses are still arriving: a loaded machine discovers slowly).
  std::map<std::string, msg::NodeStatus> nodes(double settle_s);
  // Waits up to timeout_s for the status of node `name`; false when it never shows.
  bool wait_for_node(const std::string& name, double timeout_s);
  std::optional<msg::LauncherStatus> launcher(double settle_s);

  struct Answer {
    bool replied = false;
    bool ok = false;
    std::string message;
  };
  Answer request(const std::string& target, msg::RequestKind kind, const std::string& parameter = "",
                 double value = 0.0, double timeout_s = 5.0);
  // Waits for the planner to be there, sends, waits for the acknowledgement.
  bool walk_command(msg::WalkCommandKind kind, double step_length_m, double timeout_s = 5.0);

  runtime::Participant& dds() { return *participant_; }

 private:
  std::string name_;
  std::unique_ptr<runtime::Participant> participant_;
  std::mutex mutex_;
  std::map<std::string, msg::NodeStatus> nodes_;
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
