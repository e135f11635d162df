#include "walk_record/message_cursor.hpp"

#include <algorithm>
#include <numeric>

#include "walk_record/chunk_decoder.hpp"
#include "walk_record/mcap_reader.hpp"
#include "walk_record/record_codec.hpp"

namespace walk_record::mcap {

bool MessageCursor::Later::operator()(const Pending& a, const Pending& b) const {
  if (a.log_time_ns != b.log_time_ns) return a.log_time_ns > b.log_time_ns;
  if (a.chunk_rank != b.chunk_rank) return a.chunk_rank > b.chunk_rank;
  return a.offset > b.offset;
}

MessageCursor::MessageCursor(const McapReader& reader) : reader_(&reader) {
  const std::vector<ChunkIndexRecord>& indexes = reader.chunk_indexes();
  chunk_order_.resize(indexes.size());
  std::iota(chunk_order_.begin(), chunk_order_.end(), std::size_t{0});
  std::stable_sort(chunk_order_.begin(), chunk_order_.end(), [&](std::size_t a, std::size_t b) {
    if (indexes[a].message_start_time_ns != indexes[b].message_start_time_ns) {
      return indexes[a].message_start_time_ns < indexes[b].message_start_time_ns;
    }
    return indexes[a].chunk_start_offset < indexes[b].chunk_start_offset;
  });
}

std::uint32_t MessageCursor::take_slot() {
  if (!free_slots_.empty()) {
    const std::uint32_t slot = free_slots_.back();
    free_slots_.pop_back();
    return slot;
  }
  slots_.emplace_back();
  return static_cast<std::uint32_t>(slots_.size() - 1);
}

bool MessageCursor::load_next_chunk() {
  const std::size_t chunk_number = chunk_order_[next_rank_];
  const auto rank = static_cast<std::uint32_t>(next_rank_++);
  const std::uint32_t slot = take_slot();
  Slot& loaded = slots_[slot];
  Status status = reader_->read_chunk(chunk_number, loaded.records);
  if (status) {
    status = for_each_record(loaded.records.data(), loaded.records.size(),
                             [&](Opcode opcode, ByteReader content, std::size_t offset) -> Status {
                               if (opcode != Opcode::kMessage) return Status::ok();
                               MessageView message;
                               if (!decode_message(content, message)) {
                                 return Status::error("malformed Message at records offset " + std::to_string(offset));
                               }
                               heap_.push(Pending{message.log_time_ns, rank, offset, slot});
                               ++loaded.pending;
                               return Status::ok();
                             });
  }
  if (!status) {
    status_ = Status::error("chunk " + std::to_string(chunk_number) + ": " + status.message());
    return false;
  }
  if (loaded.pending == 0) {
    free_slots_.push_back(slot);
  }
  return true;
}

bool MessageCursor::next(MessageView& message) {
  if (!status_) return false;
  if (slot_to_release_ >= 0) {
    // The previous message's bytes may now be dropped.
    slots_[static_cast<std::size_t>(slot_to_release_)].records.clear();
    free_slots_.push_back(static_cast<std::uint32_t>(slot_to_release_));
    slot_to_release_ = -1;
  }
  const std::vector<ChunkIndexRecord>& indexes = reader_->chunk_indexes();
  // Open chunks until no unopened chunk can start before the earliest pending message.
  while (next_rank_ < chunk_order_.size() &&
         (heap_.empty() || indexes[chunk_order_[next_rank_]].message_start_time_ns <= heap_.top().log_time_ns)) {
    if (!load_next_chunk()) return false;
  }
  if (heap_.empty()) return false;

  const Pending pending = heap_.top();
  heap_.pop();
  Slot& slot = slots_[pending.slot];
  const std::uint8_t* record = slot.records.data() + pending.offset;
  ByteReader prefix(record, kRecordPrefixBytes);
  prefix.u8();
  const std::uint64_t length = prefix.u64();
  decode_message(ByteReader(record + kRecordPrefixBytes, static_cast<std::size_t>(length)), message);
  if (--slot.pending == 0) {
    slot_to_release_ = pending.slot;
  }
  return true;
}

}  // namespace walk_record::mcap
