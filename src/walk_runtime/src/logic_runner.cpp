#include "walk_runtime/logic_runner.hpp"

#include <cstdlib>
#include <stdexcept>
#include <string>

namespace walk::runtime {

LogicThread logic_thread_from_env() {
  const char* text = std::getenv("WALK_TICK_ON_ARRIVAL");
  const std::string value = text == nullptr ? "" : text;
  if (value.empty() || value == "0") return LogicThread::kLoop;
  if (value == "1") return LogicThread::kArrival;
  throw std::runtime_error("WALK_TICK_ON_ARRIVAL: expected 1 (run the logic on the listener thread) or 0, got '" +
                           value + "'");
}

// The lock held by this thread, with its owner recorded so that a re-entry from the same thread is seen.
class LogicRunner::Hold {
 public:
  explicit Hold(LogicRunner& runner) : runner_(runner) { runner_.owner_ = std::this_thread::get_id(); }
  ~Hold() {
    runner_.owner_ = std::thread::id{};
    runner_.lock_.unlock();
  }
  Hold(const Hold&) = delete;
  Hold& operator=(const Hold&) = delete;

 private:
  LogicRunner& runner_;
};

void LogicRunner::set_logic(std::function<void()> logic) {
  std::lock_guard<std::mutex> lock(lock_);
  logic_ = std::move(logic);
  has_logic_ = static_cast<bool>(logic_);
}

void LogicRunner::input_arrived() {
  const bool here = thread_ == LogicThread::kArrival && has_logic_ && owner_ != std::this_thread::get_id();
  if (!here || !lock_.try_lock()) {
    loop_.notify();
    return;
  }
  Hold hold(*this);
  if (error_ || !logic_) return;  // the loop rethrows the error; no logic once spin() ended
  try {
    logic_();
  } catch (...) {
    error_ = std::current_exception();
    loop_.notify();
  }
}

void LogicRunner::run_pass(const std::function<void()>& pass) {
  lock_.lock();
  Hold hold(*this);
  if (error_) std::rethrow_exception(error_);
  pass();
}

}  // namespace walk::runtime
