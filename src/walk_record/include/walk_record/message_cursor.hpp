#pragma once

#include <cstddef>
#include <cstdint>
#include <queue>
#include <vector>

#include "walk_record/records.hpp"
#include "walk_record/status.hpp"

namespace walk_record::mcap {

class McapReader;

/// Iterates every message of an indexed file in log-time order (ties keep file order), as a
/// k-way merge over chunks: chunks are opened in order of their start time, and a message is
/// handed out only once no unopened chunk can hold an earlier one. Memory is bounded by the
/// chunks whose time ranges overlap, not by the file size.
class MessageCursor {
 public:
  explicit MessageCursor(const McapReader& reader);

  /// Fills `message` with the next message; its data stays valid until the next call.
  /// Returns false at the end or on an error (then status() says which chunk and why).
  bool next(MessageView& message);
  const Status& status() const { return status_; }

 private:
  struct Pending {
    std::uint64_t log_time_ns;
    std::uint32_t chunk_rank;  // position in start-time order: breaks ties in file order
    std::uint64_t offset;      // of the Message record in its chunk's records
    std::uint32_t slot;
  };
  struct Later {
    bool operator()(const Pending& a, const Pending& b) const;
  };
  struct Slot {
    std::vector<std::uint8_t> records;
    std::size_t pending = 0;
  };

  bool load_next_chunk();
  std::uint32_t take_slot();

  const McapReader* reader_;
  std::vector<std::size_t> chunk_order_;  // chunk numbers sorted by start time
  std::size_t next_rank_ = 0;
  std::priority_queue<Pending, std::vector<Pending>, Later> heap_;
  std::vector<Slot> slots_;
  std::vector<std::uint32_t> free_slots_;
  std::int64_t slot_to_release_ = -1;
  Status status_ = Status::ok();
};

}  // namespace walk_record::mcap
