#include "walk_record/chunk_builder.hpp"

#include <algorithm>

#include "walk_record/record_codec.hpp"

namespace walk_record::mcap {

void ChunkBuilder::add_message(const MessageView& message) {
  if (message.channel_id >= index_by_channel_.size()) {
    index_by_channel_.resize(static_cast<std::size_t>(message.channel_id) + 1);
  }
  std::vector<MessageIndexEntry>& index = index_by_channel_[message.channel_id];
  if (index.empty()) {
    channels_in_chunk_.push_back(message.channel_id);
  }
  index.push_back({message.log_time_ns, records_.size()});
  encode_message(records_, message);

  if (message_count_ == 0 || message.log_time_ns < start_time_ns_) {
    start_time_ns_ = message.log_time_ns;
  }
  if (message_count_ == 0 || message.log_time_ns > end_time_ns_) {
    end_time_ns_ = message.log_time_ns;
  }
  ++message_count_;
}

void ChunkBuilder::reset() {
  records_.clear();
  for (std::uint16_t channel_id : channels_in_chunk_) {
    index_by_channel_[channel_id].clear();
  }
  channels_in_chunk_.clear();
  message_count_ = 0;
  start_time_ns_ = 0;
  end_time_ns_ = 0;
}

const std::vector<MessageIndexEntry>& ChunkBuilder::sorted_index(std::uint16_t channel_id) {
  std::vector<MessageIndexEntry>& index = index_by_channel_[channel_id];
  const auto by_time = [](const MessageIndexEntry& a, const MessageIndexEntry& b) {
    return a.log_time_ns < b.log_time_ns;
  };
  // Messages usually arrive in time order per topic; only sort when they did not.
  if (!std::is_sorted(index.begin(), index.end(), by_time)) {
    std::stable_sort(index.begin(), index.end(), by_time);
  }
  return index;
}

}  // namespace walk_record::mcap
