#include "walk_runtime/event_loop.hpp"

#include <pthread.h>
#include <signal.h>

#include <algorithm>
#include <chrono>
#include <vector>

namespace walk::runtime {
namespace {

sigset_t stop_signals() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  return set;
}

// One sigwait thread per process, whatever the number of loops in it (a component container runs several
// nodes): a stop signal stops every loop, including those made after it arrived.
class SignalHub {
 public:
  static SignalHub& instance() {
    static SignalHub* hub = new SignalHub();  // never destroyed: its thread waits until the process ends
    return *hub;
  }
  void add(EventLoop* loop) {
    std::lock_guard<std::mutex> lock(mutex_);
    loops_.push_back(loop);
    if (signal_ != 0) loop->stop_by_signal(signal_);
  }
  void remove(EventLoop* loop) {
    std::lock_guard<std::mutex> lock(mutex_);
    loops_.erase(std::remove(loops_.begin(), loops_.end(), loop), loops_.end());
  }

 private:
  SignalHub() {
    block_stop_signals();
    std::thread([this] {
      const sigset_t set = stop_signals();
      int received = 0;
      while (sigwait(&set, &received) != 0) {
      }
      std::lock_guard<std::mutex> lock(mutex_);
      signal_ = received;
      for (EventLoop* loop : loops_) loop->stop_by_signal(received);
    }).detach();
  }
  std::mutex mutex_;
  std::vector<EventLoop*> loops_;
  int signal_ = 0;
};

}  // namespace

void block_stop_signals() {
  const sigset_t set = stop_signals();
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
}

EventLoop::EventLoop() {
  block_stop_signals();
  SignalHub::instance().add(this);
}

EventLoop::~EventLoop() { SignalHub::instance().remove(this); }

void EventLoop::notify() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    pending_ = true;
  }
  wake_.notify_one();
}

bool EventLoop::wait(double timeout_s) {
  std::unique_lock<std::mutex> lock(mutex_);
  wake_.wait_for(lock, std::chrono::duration<double>(timeout_s), [this] { return pending_ || stop_.load(); });
  pending_ = false;
  return !stop_.load();
}

void EventLoop::request_stop() {
  stop_ = true;
  notify();
}

void EventLoop::stop_by_signal(int signal) {
  signal_ = signal;
  request_stop();
}

void LoopStopper::attach(EventLoop& loop) {
  std::lock_guard<std::mutex> lock(mutex_);
  loop_ = &loop;
  if (requested_) loop.request_stop();
}

void LoopStopper::detach() {
  std::lock_guard<std::mutex> lock(mutex_);
  loop_ = nullptr;
}

void LoopStopper::request_stop() {
  std::lock_guard<std::mutex> lock(mutex_);
  requested_ = true;
  if (loop_ != nullptr) loop_->request_stop();
}

void LoopStopper::reset() {
  std::lock_guard<std::mutex> lock(mutex_);
  requested_ = false;
}

bool LoopStopper::stop_requested() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return requested_;
}

}  // namespace walk::runtime
