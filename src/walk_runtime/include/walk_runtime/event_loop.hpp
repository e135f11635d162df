#pragma once
// The one thread a node's logic runs on. Readers wake it; SIGINT/SIGTERM stop it (every loop of the
// process: a component container runs several). Signals are blocked in every thread and received by one
// sigwait thread per process, so they never interrupt DDS or a loop mid-tick. Construct the EventLoop
// before any DDS entity, so DDS threads inherit the mask; a process that starts threads before its loops
// calls block_stop_signals() first.
#include <atomic>
#include <condition_variable>
#include <mutex>
#include <thread>

namespace walk::runtime {

/// Blocks SIGINT and SIGTERM in the calling thread (and the threads it starts from then on).
void block_stop_signals();

class EventLoop {
 public:
  EventLoop();
  ~EventLoop();
  EventLoop(const EventLoop&) = delete;
  EventLoop& operator=(const EventLoop&) = delete;

  void notify();
  // Sleeps until notified or `timeout_s` passed. Returns false once a stop was requested.
  bool wait(double timeout_s);
  void request_stop();
  bool stopping() const { return stop_.load(); }
  int stop_signal() const { return signal_.load(); }
  /// A stop signal arrived (called by the process's signal thread).
  void stop_by_signal(int signal);

 private:
  std::mutex mutex_;
  std::condition_variable wake_;
  bool pending_ = false;
  std::atomic<bool> stop_{false};
  std::atomic<int> signal_{0};
};

/// Stops one node's loop from another thread (a component container stopping one of its nodes): the
/// node attaches its loop while it runs; a stop asked before the attach stops the loop as it attaches.
class LoopStopper {
 public:
  void attach(EventLoop& loop);
  void detach();
  void request_stop();
  /// Forgets an earlier request, for a new run of the node.
  void reset();
  bool stop_requested() const;

 private:
  mutable std::mutex mutex_;
  EventLoop* loop_ = nullptr;
  bool requested_ = false;
};

}  // namespace walk::runtime
