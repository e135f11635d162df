#include "walk_record/node/record_queue.hpp"

#include <chrono>
#include <cstring>
#include <utility>

namespace walk_record::node {

RecordQueue::RecordQueue(std::size_t max_pending_bytes) : max_pending_bytes_(max_pending_bytes) {
  pending_.bytes.reserve(max_pending_bytes_ / 4);
  pending_.messages.reserve(4096);
}

bool RecordQueue::push(const QueuedMessage& header, const std::uint8_t* data, std::size_t size) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (closed_ || pending_.bytes.size() + size > max_pending_bytes_) {
    ++refused_;
    return false;
  }
  QueuedMessage entry = header;
  entry.offset = pending_.bytes.size();
  entry.size = size;
  pending_.bytes.resize(entry.offset + size);
  if (size > 0) std::memcpy(pending_.bytes.data() + entry.offset, data, size);
  pending_.messages.push_back(entry);
  // The consumer polls (take's timeout), which costs far less than a wake-up per message; it is woken
  // early only when the batch is half full.
  if (pending_.bytes.size() > max_pending_bytes_ / 2) ready_.notify_one();
  return true;
}

bool RecordQueue::take(RecordBatch& out, double timeout_s) {
  out.clear();
  std::unique_lock<std::mutex> lock(mutex_);
  ready_.wait_for(lock, std::chrono::duration<double>(timeout_s),
                  [this] { return closed_ || pending_.bytes.size() > max_pending_bytes_ / 2; });
  if (closed_ && pending_.messages.empty()) return false;
  std::swap(out, pending_);
  return true;
}

void RecordQueue::close() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    closed_ = true;
  }
  ready_.notify_all();
}

std::uint64_t RecordQueue::refused() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return refused_;
}

}  // namespace walk_record::node
