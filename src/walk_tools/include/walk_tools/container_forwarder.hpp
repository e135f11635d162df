#pragma once
// walkctl start/stop of a node that runs in a component container (walk_layer_container): the launcher
// forwards it to the container's own node, which starts or ends that node's thread, and lists the node as
// not running until it is started again or the container itself restarts (its pid changes).
#include <sys/types.h>

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "walk_runtime/dds_io.hpp"
#include "walk_tools/launch_file.hpp"
#include "walk_tools/process_supervisor.hpp"

namespace walk::tools {

class ContainerForwarder {
 public:
  ContainerForwarder(runtime::Participant& dds, const LaunchSpec& spec);

  /// Sends the start (or stop) of `name` to its container: "" when sent, else why not (the container is not
  /// running; the node already runs, or is already stopped).
  std::string forward(const std::vector<ProcessSupervisor::Status>& status, const std::string& name, bool start);
  /// `name` was stopped on request in the container that runs as `container_pid` now.
  bool stopped(const std::string& name, pid_t container_pid) const;

 private:
  // Only when the launch has a container (made at the start, so that it is matched before a request): a
  // launch without one writes no node requests (config/security/permissions.yaml).
  std::unique_ptr<runtime::Writer<walk::msg::Request>> writer_;
  const LaunchSpec& spec_;
  std::map<std::string, pid_t> stopped_;  // node -> the container's pid when it was stopped
  std::uint64_t sent_ = 0;
};

}  // namespace walk::tools
