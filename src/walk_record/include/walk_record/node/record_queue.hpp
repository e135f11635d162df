#pragma once
// Hand-off from the DDS listener threads (many producers) to the recorder's file-writing thread (one
// consumer). Messages are appended to one batch (payload bytes in one buffer plus an index); the
// consumer swaps the whole batch out, so a push is a memcpy under a short lock and, once the two
// batches have grown, allocates nothing. Bounded by bytes: when the pending batch is full the
// message is refused and counted, never blocking a DDS thread.
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <mutex>
#include <vector>

namespace walk_record::node {

struct QueuedMessage {
  std::uint16_t channel_id = 0;
  std::uint32_t sequence = 0;
  std::uint64_t log_time_ns = 0;
  std::uint64_t publish_time_ns = 0;
  std::size_t offset = 0;  // into RecordBatch::bytes
  std::size_t size = 0;
};

struct RecordBatch {
  std::vector<std::uint8_t> bytes;
  std::vector<QueuedMessage> messages;
  void clear() {
    bytes.clear();
    messages.clear();
  }
  const std::uint8_t* data_of(const QueuedMessage& m) const { return bytes.data() + m.offset; }
};

class RecordQueue {
 public:
  // `max_pending_bytes`: payload bytes the consumer may fall behind by before messages are refused.
  explicit RecordQueue(std::size_t max_pending_bytes);

  // Copies one message in. Returns false (and counts it) when the pending batch is full or closed.
  bool push(const QueuedMessage& header, const std::uint8_t* data, std::size_t size);
  // Waits up to `timeout_s` for messages, then swaps the pending batch with `out` (cleared first).
  // Returns false once closed and empty.
  bool take(RecordBatch& out, double timeout_s);
  // No more pushes are accepted; take() returns what is left, then false.
  void close();
  std::uint64_t refused() const;

 private:
  const std::size_t max_pending_bytes_;
  mutable std::mutex mutex_;
  std::condition_variable ready_;
  RecordBatch pending_;
  bool closed_ = false;
  std::uint64_t refused_ = 0;
};

}  // namespace walk_record::node
