#pragma once
// The nodes of a component container (walk_layer_container), each on its own thread, each started and
// stopped on its own (walkctl start/stop NODE, forwarded by the launcher), as a ROS 2 component container
// loads and unloads its components. No DDS here: what a member runs is the caller's `Runner`.
#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "walk_runtime/event_loop.hpp"

namespace walk_controllers {

class ContainerMembers {
 public:
  /// Runs member `index` until it ends or `stopper` asks it to; returns its exit code.
  using Runner = std::function<int(std::size_t index, walk::runtime::LoopStopper& stopper)>;

  ContainerMembers(std::vector<std::string> names, Runner run);
  ~ContainerMembers();  // stops every member and waits for it
  ContainerMembers(const ContainerMembers&) = delete;
  ContainerMembers& operator=(const ContainerMembers&) = delete;

  void start_all();
  /// "" when done, else why not (unknown name, already running).
  std::string start(const std::string& name);
  /// "" when the stop was asked, else why not (unknown name, not running).
  std::string stop(const std::string& name);
  bool running(const std::string& name) const;
  /// Every member has ended and none was stopped on request: the container's work is over (a signal, or
  /// every node failed), as when the four ran as processes of their own.
  bool finished() const;
  void stop_all_and_wait();
  /// The worst exit code of any run: 2 if a member refused its configuration, else 1 if one failed, else 0.
  int exit_code() const;

 private:
  struct Member;
  Member* find(const std::string& name) const;
  void launch(Member& member);

  std::vector<std::unique_ptr<Member>> members_;
  Runner run_;
};

}  // namespace walk_controllers
