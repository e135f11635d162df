#include "walk_tools/tool_client.hpp"

#include <unistd.h>

#include <chrono>
#include <sstream>
#include <thread>

namespace walk::tools {

using runtime::QosProfile;

ToolClient::ToolClient()
    : name_("walkctl_" + std::to_string(getpid())),
      participant_(std::make_unique<runtime::Participant>(name_, runtime::domain_id_from_env(),
                                                          runtime::ParticipantKind::kPlain, &directory_)) {
  status_reader_ = std::make_unique<runtime::Reader<msg::NodeStatus>>(
      *participant_, topics::kNodeStatus,
      [this](const msg::NodeStatus& s) {
        std::lock_guard<std::mutex> lock(mutex_);
        const std::string name = s.name().to_string();
        if (s.state() == msg::NodeState::STATE_FINALIZED) {
          nodes_.erase(name);
          finalized_.insert(name);
        } else {
          nodes_[name] = s;
          finalized_.erase(name);
        }
      },
      [this](const msg::NodeStatus& key) {
        std::lock_guard<std::mutex> lock(mutex_);
        nodes_.erase(key.name().to_string());
      });
  launcher_reader_ = std::make_unique<runtime::Reader<msg::LauncherStatus>>(*participant_, topics::kLauncherStatus,
                                                                            [this](const msg::LauncherStatus& s) {
                                                                              std::lock_guard<std::mutex> lock(mutex_);
                                                                              launcher_ = s;
                                                                            });
  reply_reader_ =
      std::make_unique<runtime::Reader<msg::Reply>>(*participant_, topics::kReply, [this](const msg::Reply& r) {
        if (r.client() != name_) return;
        std::lock_guard<std::mutex> lock(mutex_);
        replies_[r.id()] = r;
      });
  request_writer_ = std::make_unique<runtime::Writer<msg::Request>>(*participant_, topics::kRequest);
  walk_writer_ = std::make_unique<runtime::Writer<msg::WalkCommand>>(*participant_, topics::kWalkCommand);
}

ToolClient::~ToolClient() {
  walk_writer_.reset();
  request_writer_.reset();
  reply_reader_.reset();
  launcher_reader_.reset();
  status_reader_.reset();
  participant_.reset();
}

bool ToolClient::complete() const {
  for (const auto& name : directory_.names()) {
    if (!nodes_.count(name) && !finalized_.count(name)) return false;
    if (name == topics::kLauncherName && !launcher_) return false;
  }
  return true;
}

std::map<std::string, msg::NodeStatus> ToolClient::nodes(double settle_s) {
  const auto start = std::chrono::steady_clock::now();
  const auto elapsed_s = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  std::this_thread::sleep_for(std::chrono::duration<double>(settle_s));
  while (elapsed_s() < kMaxWait_s) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (complete()) break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  std::lock_guard<std::mutex> lock(mutex_);
  return nodes_;
}

TopicEndpoints ToolClient::topic_endpoints(const std::string& topic, double settle_s) {
  std::this_thread::sleep_for(std::chrono::duration<double>(settle_s));
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(kMaxWait_s - settle_s);
  const auto quiet = std::chrono::duration<double>(kQuiet_s);
  auto changes = directory_.changes();
  auto last_change = std::chrono::steady_clock::now();
  while (std::chrono::steady_clock::now() < until && std::chrono::steady_clock::now() - last_change < quiet) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    if (directory_.changes() != changes) {
      changes = directory_.changes();
      last_change = std::chrono::steady_clock::now();
    }
  }
  std::ostringstream own_prefix;
  own_prefix << participant_->raw()->guid().guidPrefix;
  return directory_.endpoints(topic, own_prefix.str());
}

bool ToolClient::wait_for_node(const std::string& name, double timeout_s) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (std::chrono::steady_clock::now() < until) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (nodes_.count(name)) return true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return false;
}

std::optional<msg::LauncherStatus> ToolClient::launcher(double settle_s) {
  std::this_thread::sleep_for(std::chrono::duration<double>(settle_s));
  std::lock_guard<std::mutex> lock(mutex_);
  return launcher_;
}

ToolClient::Answer ToolClient::request(const std::string& target, msg::RequestKind kind, const std::string& parameter,
                                       double value, double timeout_s) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  // Every node reads walk/node/request: wait for at least one match before sending.
  if (!request_writer_->wait_for_readers(1, timeout_s)) return {};
  msg::Request request;
  request.id(next_id_++);
  request.client(name_);
  request.target(target);
  request.kind(kind);
  request.parameter(parameter);
  request.value(value);
  // Resend until answered: the target may match the topic after the first one went out.
  auto next_send = std::chrono::steady_clock::now();
  while (std::chrono::steady_clock::now() < until) {
    if (std::chrono::steady_clock::now() >= next_send) {
      request_writer_->write(request);
      next_send += std::chrono::milliseconds(500);
    }
    {
      std::lock_guard<std::mutex> lock(mutex_);
      auto found = replies_.find(request.id());
      if (found != replies_.end()) return {true, found->second.ok(), found->second.message().to_string()};
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return {};
}

bool ToolClient::walk_command(msg::WalkCommandKind kind, double step_length_m, double timeout_s) {
  if (!walk_writer_->wait_for_readers(1, timeout_s)) return false;
  msg::WalkCommand command;
  command.id(static_cast<unsigned long long>(getpid()) << 20 | next_id_++);
  command.kind(kind);
  command.step_length_m(step_length_m);
  return walk_writer_->write(command) && walk_writer_->wait_for_acks(timeout_s);
}

}  // namespace walk::tools
