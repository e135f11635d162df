#pragma once
// The one thread a process's logic runs on. Readers wake it; SIGINT/SIGTERM stop it. Signals are
// blocked in every thread and received by a dedicated sigwait thread, so they never interrupt DDS or
// the loop mid-tick. Construct the EventLoop before any DDS entity, so DDS threads inherit the mask.
#include <atomic>
#include <condition_variable>
#include <mutex>
#include <thread>

namespace walk::runtime {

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

 private:
  std::mutex mutex_;
  std::condition_variable wake_;
  bool pending_ = false;
  std::atomic<bool> stop_{false};
  std::atomic<int> signal_{0};
  std::thread signal_thread_;
};

}  // namespace walk::runtime
