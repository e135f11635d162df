#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "walk_record/byte_writer.hpp"
#include "walk_record/records.hpp"

namespace walk_record::mcap {

/// Accumulates Message records for one MCAP chunk (uncompressed) and the per-channel message
/// index that follows the chunk on disk. Adding a message appends to buffers that keep their
/// capacity across reset(), so after the first chunk the hot path does not allocate.
class ChunkBuilder {
 public:
  void add_message(const MessageView& message);
  /// Empties the chunk, keeping buffer capacity.
  void reset();

  bool empty() const { return message_count_ == 0; }
  std::size_t uncompressed_bytes() const { return records_.size(); }
  std::uint64_t message_count() const { return message_count_; }
  const std::uint8_t* records() const { return records_.data(); }
  std::uint64_t message_start_time_ns() const { return start_time_ns_; }
  std::uint64_t message_end_time_ns() const { return end_time_ns_; }

  /// Channels with at least one message in this chunk, in order of first appearance.
  const std::vector<std::uint16_t>& channels() const { return channels_in_chunk_; }
  /// The index of `channel_id`, sorted by log time (stable: equal times keep arrival order).
  const std::vector<MessageIndexEntry>& sorted_index(std::uint16_t channel_id);

 private:
  ByteWriter records_;
  std::vector<std::vector<MessageIndexEntry>> index_by_channel_;  // indexed by channel id
  std::vector<std::uint16_t> channels_in_chunk_;
  std::uint64_t message_count_ = 0;
  std::uint64_t start_time_ns_ = 0;
  std::uint64_t end_time_ns_ = 0;
};

}  // namespace walk_record::mcap
