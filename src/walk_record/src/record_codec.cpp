#include "walk_record/record_codec.hpp"

#include "walk_record/crc32.hpp"

namespace walk_record::mcap {
namespace {

void encode_u16_u64_map(ByteWriter& out, const std::map<std::uint16_t, std::uint64_t>& map) {
  const std::size_t length = out.begin_u32_length();
  for (const auto& [key, value] : map) {
    out.u16(key);
    out.u64(value);
  }
  out.end_u32_length(length);
}

bool decode_u16_u64_map(ByteReader& in, std::map<std::uint16_t, std::uint64_t>& map) {
  ByteReader entries = in.sub_reader(in.u32());
  map.clear();
  while (entries.ok() && entries.remaining() > 0) {
    const std::uint16_t key = entries.u16();
    map[key] = entries.u64();
  }
  return in.ok() && entries.ok();
}

}  // namespace

void encode_header(ByteWriter& out, const HeaderRecord& header) {
  const std::size_t start = out.begin_record(Opcode::kHeader);
  out.string(header.profile);
  out.string(header.library);
  out.end_record(start);
}

void encode_schema(ByteWriter& out, const SchemaRecord& schema) {
  const std::size_t start = out.begin_record(Opcode::kSchema);
  out.u16(schema.id);
  out.string(schema.name);
  out.string(schema.encoding);
  out.u32(static_cast<std::uint32_t>(schema.data.size()));
  out.raw(schema.data.data(), schema.data.size());
  out.end_record(start);
}

void encode_channel(ByteWriter& out, const ChannelRecord& channel) {
  const std::size_t start = out.begin_record(Opcode::kChannel);
  out.u16(channel.id);
  out.u16(channel.schema_id);
  out.string(channel.topic);
  out.string(channel.message_encoding);
  const std::size_t map_length = out.begin_u32_length();
  for (const auto& [key, value] : channel.metadata) {
    out.string(key);
    out.string(value);
  }
  out.end_u32_length(map_length);
  out.end_record(start);
}

void encode_message(ByteWriter& out, const MessageView& message) {
  out.u8(static_cast<std::uint8_t>(Opcode::kMessage));
  out.u64(kMessageFieldsBytes + message.size);
  out.u16(message.channel_id);
  out.u32(message.sequence);
  out.u64(message.log_time_ns);
  out.u64(message.publish_time_ns);
  out.raw(message.data, message.size);
}

void encode_attachment(ByteWriter& out, const AttachmentRecord& attachment) {
  const std::size_t start = out.begin_record(Opcode::kAttachment);
  const std::size_t content_start = out.size();
  out.u64(attachment.log_time_ns);
  out.u64(attachment.create_time_ns);
  out.string(attachment.name);
  out.string(attachment.media_type);
  out.u64(attachment.data.size());
  out.raw(attachment.data.data(), attachment.data.size());
  out.u32(crc32(out.data() + content_start, out.size() - content_start));
  out.end_record(start);
}

void encode_attachment_index(ByteWriter& out, const AttachmentIndexRecord& index) {
  const std::size_t start = out.begin_record(Opcode::kAttachmentIndex);
  out.u64(index.offset);
  out.u64(index.length);
  out.u64(index.log_time_ns);
  out.u64(index.create_time_ns);
  out.u64(index.data_size);
  out.string(index.name);
  out.string(index.media_type);
  out.end_record(start);
}

void encode_chunk_header(ByteWriter& out, const ChunkView& chunk) {
  out.u8(static_cast<std::uint8_t>(Opcode::kChunk));
  out.u64(kChunkFixedFieldsBytes + chunk.compression.size() + chunk.records_size);
  out.u64(chunk.message_start_time_ns);
  out.u64(chunk.message_end_time_ns);
  out.u64(chunk.uncompressed_size);
  out.u32(chunk.uncompressed_crc);
  out.string(chunk.compression);
  out.u64(chunk.records_size);
}

void encode_chunk(ByteWriter& out, const ChunkView& chunk) {
  encode_chunk_header(out, chunk);
  out.raw(chunk.records, chunk.records_size);
}

void encode_message_index(ByteWriter& out, std::uint16_t channel_id, const std::vector<MessageIndexEntry>& entries) {
  const std::size_t start = out.begin_record(Opcode::kMessageIndex);
  out.u16(channel_id);
  out.u32(static_cast<std::uint32_t>(entries.size() * 16));
  for (const MessageIndexEntry& entry : entries) {
    out.u64(entry.log_time_ns);
    out.u64(entry.offset);
  }
  out.end_record(start);
}

void encode_chunk_index(ByteWriter& out, const ChunkIndexRecord& index) {
  const std::size_t start = out.begin_record(Opcode::kChunkIndex);
  out.u64(index.message_start_time_ns);
  out.u64(index.message_end_time_ns);
  out.u64(index.chunk_start_offset);
  out.u64(index.chunk_length);
  encode_u16_u64_map(out, index.message_index_offsets);
  out.u64(index.message_index_length);
  out.string(index.compression);
  out.u64(index.compressed_size);
  out.u64(index.uncompressed_size);
  out.end_record(start);
}

void encode_statistics(ByteWriter& out, const StatisticsRecord& statistics) {
  const std::size_t start = out.begin_record(Opcode::kStatistics);
  out.u64(statistics.message_count);
  out.u16(statistics.schema_count);
  out.u32(statistics.channel_count);
  out.u32(statistics.attachment_count);
  out.u32(statistics.metadata_count);
  out.u32(statistics.chunk_count);
  out.u64(statistics.message_start_time_ns);
  out.u64(statistics.message_end_time_ns);
  encode_u16_u64_map(out, statistics.channel_message_counts);
  out.end_record(start);
}

void encode_summary_offset(ByteWriter& out, const SummaryOffsetRecord& offset) {
  const std::size_t start = out.begin_record(Opcode::kSummaryOffset);
  out.u8(static_cast<std::uint8_t>(offset.group_opcode));
  out.u64(offset.group_start);
  out.u64(offset.group_length);
  out.end_record(start);
}

void encode_data_end(ByteWriter& out, std::uint32_t data_section_crc) {
  const std::size_t start = out.begin_record(Opcode::kDataEnd);
  out.u32(data_section_crc);
  out.end_record(start);
}

void encode_footer(ByteWriter& out, const FooterRecord& footer) {
  const std::size_t start = out.begin_record(Opcode::kFooter);
  out.u64(footer.summary_start);
  out.u64(footer.summary_offset_start);
  out.u32(footer.summary_crc);
  out.end_record(start);
}

bool decode_header(ByteReader in, HeaderRecord& header) {
  header.profile = in.string();
  header.library = in.string();
  return in.ok();
}

bool decode_schema(ByteReader in, SchemaRecord& schema) {
  schema.id = in.u16();
  schema.name = in.string();
  schema.encoding = in.string();
  schema.data = in.u32_bytes();
  return in.ok();
}

bool decode_channel(ByteReader in, ChannelRecord& channel) {
  channel.id = in.u16();
  channel.schema_id = in.u16();
  channel.topic = in.string();
  channel.message_encoding = in.string();
  ByteReader entries = in.sub_reader(in.u32());
  channel.metadata.clear();
  while (entries.ok() && entries.remaining() > 0) {
    std::string key = entries.string();
    channel.metadata[key] = entries.string();
  }
  return in.ok() && entries.ok();
}

bool decode_attachment(ByteReader in, AttachmentRecord& attachment) {
  const std::uint8_t* content = in.take(0);
  attachment.log_time_ns = in.u64();
  attachment.create_time_ns = in.u64();
  attachment.name = in.string();
  attachment.media_type = in.string();
  const std::uint64_t size = in.u64();
  const std::uint8_t* data = size <= in.remaining() ? in.take(static_cast<std::size_t>(size)) : nullptr;
  const std::size_t covered = in.position();
  const std::uint32_t crc = in.u32();
  if (!in.ok() || data == nullptr || content == nullptr) return false;
  attachment.data.assign(data, data + size);
  return crc == 0 || crc == crc32(content, covered);  // 0: the writer did not compute one (MCAP spec)
}

bool decode_message(ByteReader in, MessageView& message) {
  message.channel_id = in.u16();
  message.sequence = in.u32();
  message.log_time_ns = in.u64();
  message.publish_time_ns = in.u64();
  message.size = in.remaining();
  message.data = in.take(message.size);
  return in.ok();
}

bool decode_chunk(ByteReader in, ChunkView& chunk) {
  chunk.message_start_time_ns = in.u64();
  chunk.message_end_time_ns = in.u64();
  chunk.uncompressed_size = in.u64();
  chunk.uncompressed_crc = in.u32();
  chunk.compression = in.string();
  const std::uint64_t records_size = in.u64();
  if (!in.ok() || records_size > in.remaining()) {
    return false;
  }
  chunk.records_size = static_cast<std::size_t>(records_size);
  chunk.records = in.take(chunk.records_size);
  return in.ok();
}

bool decode_message_index(ByteReader in, std::uint16_t& channel_id, std::vector<MessageIndexEntry>& entries) {
  channel_id = in.u16();
  ByteReader array = in.sub_reader(in.u32());
  entries.clear();
  while (array.ok() && array.remaining() > 0) {
    MessageIndexEntry entry;
    entry.log_time_ns = array.u64();
    entry.offset = array.u64();
    entries.push_back(entry);
  }
  return in.ok() && array.ok();
}

bool decode_chunk_index(ByteReader in, ChunkIndexRecord& index) {
  index.message_start_time_ns = in.u64();
  index.message_end_time_ns = in.u64();
  index.chunk_start_offset = in.u64();
  index.chunk_length = in.u64();
  const bool map_ok = decode_u16_u64_map(in, index.message_index_offsets);
  index.message_index_length = in.u64();
  index.compression = in.string();
  index.compressed_size = in.u64();
  index.uncompressed_size = in.u64();
  return map_ok && in.ok();
}

bool decode_statistics(ByteReader in, StatisticsRecord& statistics) {
  statistics.message_count = in.u64();
  statistics.schema_count = in.u16();
  statistics.channel_count = in.u32();
  statistics.attachment_count = in.u32();
  statistics.metadata_count = in.u32();
  statistics.chunk_count = in.u32();
  statistics.message_start_time_ns = in.u64();
  statistics.message_end_time_ns = in.u64();
  return decode_u16_u64_map(in, statistics.channel_message_counts) && in.ok();
}

bool decode_summary_offset(ByteReader in, SummaryOffsetRecord& offset) {
  offset.group_opcode = static_cast<Opcode>(in.u8());
  offset.group_start = in.u64();
  offset.group_length = in.u64();
  return in.ok();
}

bool decode_data_end(ByteReader in, std::uint32_t& data_section_crc) {
  data_section_crc = in.u32();
  return in.ok();
}

bool decode_footer(ByteReader in, FooterRecord& footer) {
  footer.summary_start = in.u64();
  footer.summary_offset_start = in.u64();
  footer.summary_crc = in.u32();
  return in.ok();
}

}  // namespace walk_record::mcap
