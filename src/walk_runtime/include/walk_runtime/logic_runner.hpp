#pragma once
// Where a node's logic runs when an input arrives. By default a DDS listener only queues the sample
// (Inbox) and wakes the loop thread, which runs the logic: two thread wake-ups per sample. With
// WALK_TICK_ON_ARRIVAL=1 the listener thread that delivered the sample runs the logic at once, under the
// lock the loop thread holds for each of its passes, so one thread at a time still runs it, and the loop
// thread is left the requests, the heartbeat and the idle wake-ups (docs/timing.md, lever 4).
//
// A thread that already holds the lock (a write inside the logic delivered in-process to the node's own
// reader) or finds it taken (another listener, the loop) only wakes the loop, which runs the logic next.
// An exception thrown by the logic on a DDS thread is kept and rethrown by the loop thread.
#include <atomic>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>

#include "walk_runtime/event_loop.hpp"

namespace walk::runtime {

enum class LogicThread { kLoop, kArrival };

// WALK_TICK_ON_ARRIVAL: unset, "" or "0" -> kLoop, "1" -> kArrival; anything else throws, naming it.
LogicThread logic_thread_from_env();

class LogicRunner {
 public:
  LogicRunner(EventLoop& loop, LogicThread thread) : loop_(loop), thread_(thread) {}

  LogicThread thread() const { return thread_; }
  // The logic an arrival runs (NodeRuntime::spin's on_wake); none before spin() starts.
  void set_logic(std::function<void()> logic);
  // From a listener, after the sample is queued.
  void input_arrived();
  // One pass of the loop thread: `pass` under the lock; rethrows what an arrival threw.
  void run_pass(const std::function<void()>& pass);

 private:
  class Hold;
  EventLoop& loop_;
  const LogicThread thread_;
  std::mutex lock_;
  std::atomic<std::thread::id> owner_{};
  std::function<void()> logic_;
  std::atomic<bool> has_logic_{false};
  std::exception_ptr error_;  // under lock_
};

}  // namespace walk::runtime
