#include "walk_runtime/event_loop.hpp"

#include <pthread.h>
#include <signal.h>

#include <chrono>

namespace walk::runtime {
namespace {

sigset_t stop_signals() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  sigaddset(&set, SIGUSR2);  // internal: wakes the signal thread at destruction
  return set;
}

}  // namespace

EventLoop::EventLoop() {
  const sigset_t set = stop_signals();
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
  signal_thread_ = std::thread([this, set] {
    int received = 0;
    sigwait(&set, &received);
    if (received != SIGUSR2) signal_ = received;
    request_stop();
  });
}

EventLoop::~EventLoop() {
  pthread_kill(signal_thread_.native_handle(), SIGUSR2);
  signal_thread_.join();
}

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

}  // namespace walk::runtime
