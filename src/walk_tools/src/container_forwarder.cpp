#include "walk_tools/container_forwarder.hpp"

#include <algorithm>

namespace walk::tools {

ContainerForwarder::ContainerForwarder(runtime::Participant& dds, const LaunchSpec& spec) : spec_(spec) {
  const bool has_container = std::any_of(spec.processes.begin(), spec.processes.end(),
                                         [](const ProcessSpec& p) { return !p.members.empty(); });
  if (has_container) writer_ = std::make_unique<runtime::Writer<walk::msg::Request>>(dds, walk::topics::kRequest);
}

std::string ContainerForwarder::forward(const std::vector<ProcessSupervisor::Status>& status, const std::string& name,
                                        bool start) {
  const std::string host = container_of(spec_, name);
  if (host.empty() || !writer_) return name + " runs in no container";
  const auto found = std::find_if(status.begin(), status.end(), [&host](const auto& s) { return s.name == host; });
  if (found == status.end() || !found->running) return "the container " + host + " of " + name + " is not running";
  if (start != stopped(name, found->pid)) return name + (start ? " is running" : " is not running");
  walk::msg::Request request;
  request.id(++sent_);
  request.client(walk::topics::kLauncherName);
  request.target(host);
  request.kind(start ? walk::msg::RequestKind::REQUEST_START_PROCESS : walk::msg::RequestKind::REQUEST_STOP_PROCESS);
  request.parameter(name);
  writer_->write(request);
  if (start) {
    stopped_.erase(name);
  } else {
    stopped_[name] = found->pid;
  }
  return "";
}

bool ContainerForwarder::stopped(const std::string& name, pid_t container_pid) const {
  const auto found = stopped_.find(name);
  return found != stopped_.end() && found->second == container_pid;
}

}  // namespace walk::tools
