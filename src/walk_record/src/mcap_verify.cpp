#include <map>

#include "walk_record/chunk_decoder.hpp"
#include "walk_record/crc32.hpp"
#include "walk_record/mcap_reader.hpp"
#include "walk_record/record_codec.hpp"

// McapReader::verify(): the integrity checks beyond what open() and reading need.

namespace walk_record::mcap {
namespace {

constexpr std::size_t kDataEndRecordBytes = kRecordPrefixBytes + kDataEndContentBytes;
constexpr std::size_t kCrcBlockBytes = std::size_t{1} << 20;

// Message log times by records offset, for checking Message Index entries against the chunk.
using MessagesByOffset = std::map<std::uint64_t, MessageView>;

Status collect_messages(const std::vector<std::uint8_t>& records, MessagesByOffset& messages) {
  return for_each_record(records.data(), records.size(),
                         [&](Opcode opcode, ByteReader content, std::size_t offset) -> Status {
                           if (opcode != Opcode::kMessage) return Status::ok();
                           MessageView message;
                           if (!decode_message(content, message)) {
                             return Status::error("malformed Message at records offset " + std::to_string(offset));
                           }
                           messages[offset] = message;
                           return Status::ok();
                         });
}

}  // namespace

Status McapReader::verify_data_section_crc() const {
  if (data_section_crc_ == 0) {
    return Status::ok();  // the writer did not compute one
  }
  const std::uint64_t end = footer_.summary_start - kDataEndRecordBytes;
  Crc32 crc;
  std::vector<std::uint8_t> block;
  for (std::uint64_t offset = 0; offset < end; offset += kCrcBlockBytes) {
    const std::size_t size = static_cast<std::size_t>(std::min<std::uint64_t>(kCrcBlockBytes, end - offset));
    Status status = file_.read(offset, size, block);
    if (!status) return status;
    crc.update(block.data(), block.size());
  }
  if (crc.value() != data_section_crc_) {
    return Status::error("data section CRC mismatch: data hashes to " + std::to_string(crc.value()) +
                         ", DataEnd says " + std::to_string(data_section_crc_));
  }
  return Status::ok();
}

Status McapReader::verify_message_indexes(std::size_t chunk_number, const std::vector<std::uint8_t>& records,
                                          std::uint64_t& message_count) const {
  const ChunkIndexRecord& index = chunk_indexes_[chunk_number];
  const std::string where = "chunk " + std::to_string(chunk_number) + ": ";
  MessagesByOffset messages;
  Status status = collect_messages(records, messages);
  if (!status) return Status::error(where + status.message());

  std::vector<std::uint8_t> bytes;
  status = file_.read(index.chunk_start_offset + index.chunk_length,
                      static_cast<std::size_t>(index.message_index_length), bytes);
  if (!status) return Status::error(where + status.message());
  std::size_t indexed = 0;
  status = for_each_record(bytes.data(), bytes.size(), [&](Opcode opcode, ByteReader content, std::size_t) -> Status {
    if (opcode != Opcode::kMessageIndex) return Status::ok();
    std::uint16_t channel_id = 0;
    std::vector<MessageIndexEntry> entries;
    if (!decode_message_index(content, channel_id, entries)) {
      return Status::error("malformed Message Index record");
    }
    for (const MessageIndexEntry& entry : entries) {
      const auto found = messages.find(entry.offset);
      if (found == messages.end() || found->second.channel_id != channel_id ||
          found->second.log_time_ns != entry.log_time_ns) {
        return Status::error("Message Index entry (channel " + std::to_string(channel_id) + ", offset " +
                             std::to_string(entry.offset) + ") does not point at a matching Message");
      }
    }
    indexed += entries.size();
    return Status::ok();
  });
  if (!status) return Status::error(where + status.message());
  if (indexed != messages.size()) {
    return Status::error(where + "Message Index records list " + std::to_string(indexed) +
                         " messages, the chunk holds " + std::to_string(messages.size()));
  }
  message_count += messages.size();
  return Status::ok();
}

Status McapReader::verify() const {
  Status status = verify_data_section_crc();
  if (!status) return status;
  std::uint64_t message_count = 0;
  std::vector<std::uint8_t> records;
  for (std::size_t chunk_number = 0; chunk_number < chunk_indexes_.size(); ++chunk_number) {
    status = read_chunk(chunk_number, records);
    if (!status) return status;
    status = verify_message_indexes(chunk_number, records, message_count);
    if (!status) return status;
  }
  if (has_statistics_ &&
      (statistics_.message_count != message_count || statistics_.chunk_count != chunk_indexes_.size())) {
    return Status::error("Statistics say " + std::to_string(statistics_.message_count) + " messages in " +
                         std::to_string(statistics_.chunk_count) + " chunks; the chunks hold " +
                         std::to_string(message_count) + " in " + std::to_string(chunk_indexes_.size()));
  }
  return Status::ok();
}

}  // namespace walk_record::mcap
