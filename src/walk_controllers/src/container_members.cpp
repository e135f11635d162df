#include "walk_controllers/container_members.hpp"

#include <algorithm>
#include <atomic>
#include <thread>
#include <utility>

namespace walk_controllers {

struct ContainerMembers::Member {
  std::string name;
  std::size_t index = 0;
  std::thread thread;
  walk::runtime::LoopStopper stopper;
  std::atomic<bool> running{false};
  std::atomic<int> worst_exit_code{0};
};

namespace {

int worse(int a, int b) { return a == 2 || b == 2 ? 2 : std::max(a, b); }

}  // namespace

ContainerMembers::ContainerMembers(std::vector<std::string> names, Runner run) : run_(std::move(run)) {
  for (std::size_t i = 0; i < names.size(); ++i) {
    members_.push_back(std::make_unique<Member>());
    members_.back()->name = std::move(names[i]);
    members_.back()->index = i;
  }
}

ContainerMembers::~ContainerMembers() { stop_all_and_wait(); }

void ContainerMembers::launch(Member& member) {
  if (member.thread.joinable()) member.thread.join();  // its last run has ended
  member.stopper.reset();
  member.running = true;
  member.thread = std::thread([this, &member] {
    int code = 1;
    try {
      code = run_(member.index, member.stopper);
    } catch (...) {  // a node's failure ends that node, never the container (exit code 1)
    }
    member.worst_exit_code = worse(member.worst_exit_code, code);
    member.running = false;
  });
}

void ContainerMembers::start_all() {
  for (auto& m : members_) launch(*m);
}

ContainerMembers::Member* ContainerMembers::find(const std::string& name) const {
  for (const auto& m : members_) {
    if (m->name == name) return m.get();
  }
  return nullptr;
}

std::string ContainerMembers::start(const std::string& name) {
  Member* m = find(name);
  if (m == nullptr) return "no node " + name + " in this container";
  if (m->running) return name + " is running";
  launch(*m);
  return "";
}

std::string ContainerMembers::stop(const std::string& name) {
  Member* m = find(name);
  if (m == nullptr) return "no node " + name + " in this container";
  if (!m->running || m->stopper.stop_requested()) return name + " is not running";
  m->stopper.request_stop();
  return "";
}

bool ContainerMembers::running(const std::string& name) const {
  const Member* m = find(name);
  return m != nullptr && m->running;
}

bool ContainerMembers::finished() const {
  return std::none_of(members_.begin(), members_.end(),
                      [](const auto& m) { return m->running || m->stopper.stop_requested(); });
}

void ContainerMembers::stop_all_and_wait() {
  for (auto& m : members_) m->stopper.request_stop();
  for (auto& m : members_) {
    if (m->thread.joinable()) m->thread.join();
  }
}

int ContainerMembers::exit_code() const {
  int code = 0;
  for (const auto& m : members_) code = worse(code, m->worst_exit_code);
  return code;
}

}  // namespace walk_controllers
