#include "walk_record/record_codec.hpp"

#include <type_traits>

#include "walk_record/crc32.hpp"

namespace walk_record::mcap {
namespace {

// Each record's fields are listed once, in wire order, by a `fields(io, record)` overload; FieldWriter
// encodes them and FieldReader decodes them, so a record's encoder and decoder cannot disagree.

/// Writes each field given to it: integers little-endian, strings and byte arrays with a uint32 length
/// prefix, maps as a uint32 byte length and then key, value, key, value...
class FieldWriter {
 public:
  explicit FieldWriter(ByteWriter& out) : out_(out) {}

  template <typename... Fields>
  void operator()(const Fields&... fields) {
    (field(fields), ...);
  }

 private:
  void field(std::uint8_t value) { out_.u8(value); }
  void field(std::uint16_t value) { out_.u16(value); }
  void field(std::uint32_t value) { out_.u32(value); }
  void field(std::uint64_t value) { out_.u64(value); }
  void field(Opcode value) { out_.u8(static_cast<std::uint8_t>(value)); }
  void field(const std::string& value) { out_.string(value); }
  void field(const std::vector<std::uint8_t>& bytes) {
    out_.u32(static_cast<std::uint32_t>(bytes.size()));
    out_.raw(bytes.data(), bytes.size());
  }
  template <typename Key, typename Value>
  void field(const std::map<Key, Value>& map) {
    const std::size_t length = out_.begin_u32_length();
    for (const auto& [key, value] : map) {
      field(key);
      field(value);
    }
    out_.end_u32_length(length);
  }

  ByteWriter& out_;
};

/// Reads each field given to it, as FieldWriter writes it; ok() is false once any read ran short.
class FieldReader {
 public:
  explicit FieldReader(ByteReader& in) : in_(in) {}

  template <typename... Fields>
  void operator()(Fields&... fields) {
    (field(fields), ...);
  }
  bool ok() const { return maps_ok_ && in_.ok(); }

 private:
  void field(std::uint8_t& value) { value = in_.u8(); }
  void field(std::uint16_t& value) { value = in_.u16(); }
  void field(std::uint32_t& value) { value = in_.u32(); }
  void field(std::uint64_t& value) { value = in_.u64(); }
  void field(Opcode& value) { value = static_cast<Opcode>(in_.u8()); }
  void field(std::string& value) { value = in_.string(); }
  void field(std::vector<std::uint8_t>& bytes) { bytes = in_.u32_bytes(); }
  template <typename Key, typename Value>
  void field(std::map<Key, Value>& map) {
    ByteReader entries = in_.sub_reader(in_.u32());
    FieldReader entry(entries);
    map.clear();
    while (entries.ok() && entries.remaining() > 0) {
      Key key{};
      entry(key);
      entry(map[key]);
    }
    maps_ok_ = maps_ok_ && entries.ok();
  }

  ByteReader& in_;
  bool maps_ok_ = true;
};

/// A fields() overload for `Record` takes it const (to encode) or not (to decode).
template <typename T, typename Record>
using IfRecord = std::enable_if_t<std::is_same_v<std::remove_const_t<T>, Record>>;

template <typename Io, typename T>
IfRecord<T, HeaderRecord> fields(Io& io, T& header) {
  io(header.profile, header.library);
}

template <typename Io, typename T>
IfRecord<T, SchemaRecord> fields(Io& io, T& schema) {
  io(schema.id, schema.name, schema.encoding, schema.data);
}

template <typename Io, typename T>
IfRecord<T, ChannelRecord> fields(Io& io, T& channel) {
  io(channel.id, channel.schema_id, channel.topic, channel.message_encoding, channel.metadata);
}

/// The fixed fields before the payload.
template <typename Io, typename T>
IfRecord<T, MessageView> fields(Io& io, T& message) {
  io(message.channel_id, message.sequence, message.log_time_ns, message.publish_time_ns);
}

/// The fields before the records' size and bytes.
template <typename Io, typename T>
IfRecord<T, ChunkView> fields(Io& io, T& chunk) {
  io(chunk.message_start_time_ns, chunk.message_end_time_ns, chunk.uncompressed_size, chunk.uncompressed_crc,
     chunk.compression);
}

/// The fields before the data's size and bytes.
template <typename Io, typename T>
IfRecord<T, AttachmentRecord> fields(Io& io, T& attachment) {
  io(attachment.log_time_ns, attachment.create_time_ns, attachment.name, attachment.media_type);
}

template <typename Io, typename T>
IfRecord<T, AttachmentIndexRecord> fields(Io& io, T& index) {
  io(index.offset, index.length, index.log_time_ns, index.create_time_ns, index.data_size, index.name,
     index.media_type);
}

template <typename Io, typename T>
IfRecord<T, MessageIndexEntry> fields(Io& io, T& entry) {
  io(entry.log_time_ns, entry.offset);
}

template <typename Io, typename T>
IfRecord<T, ChunkIndexRecord> fields(Io& io, T& index) {
  io(index.message_start_time_ns, index.message_end_time_ns, index.chunk_start_offset, index.chunk_length,
     index.message_index_offsets, index.message_index_length, index.compression, index.compressed_size,
     index.uncompressed_size);
}

template <typename Io, typename T>
IfRecord<T, StatisticsRecord> fields(Io& io, T& statistics) {
  io(statistics.message_count, statistics.schema_count, statistics.channel_count, statistics.attachment_count,
     statistics.metadata_count, statistics.chunk_count, statistics.message_start_time_ns,
     statistics.message_end_time_ns, statistics.channel_message_counts);
}

template <typename Io, typename T>
IfRecord<T, SummaryOffsetRecord> fields(Io& io, T& offset) {
  io(offset.group_opcode, offset.group_start, offset.group_length);
}

template <typename Io, typename T>
IfRecord<T, FooterRecord> fields(Io& io, T& footer) {
  io(footer.summary_start, footer.summary_offset_start, footer.summary_crc);
}

/// A whole record whose content is its fields().
template <typename Record>
void encode_fields(ByteWriter& out, Opcode opcode, const Record& record) {
  const std::size_t start = out.begin_record(opcode);
  FieldWriter io(out);
  fields(io, record);
  out.end_record(start);
}

/// A record's content that is its fields().
template <typename Record>
bool decode_fields(ByteReader& in, Record& record) {
  FieldReader io(in);
  fields(io, record);
  return io.ok();
}

}  // namespace

void encode_header(ByteWriter& out, const HeaderRecord& header) { encode_fields(out, Opcode::kHeader, header); }

void encode_schema(ByteWriter& out, const SchemaRecord& schema) { encode_fields(out, Opcode::kSchema, schema); }

void encode_channel(ByteWriter& out, const ChannelRecord& channel) { encode_fields(out, Opcode::kChannel, channel); }

void encode_message(ByteWriter& out, const MessageView& message) {
  out.u8(static_cast<std::uint8_t>(Opcode::kMessage));
  out.u64(kMessageFieldsBytes + message.size);
  FieldWriter io(out);
  fields(io, message);
  out.raw(message.data, message.size);
}

void encode_attachment(ByteWriter& out, const AttachmentRecord& attachment) {
  const std::size_t start = out.begin_record(Opcode::kAttachment);
  const std::size_t content_start = out.size();
  FieldWriter io(out);
  fields(io, attachment);
  out.u64(attachment.data.size());
  out.raw(attachment.data.data(), attachment.data.size());
  out.u32(crc32(out.data() + content_start, out.size() - content_start));
  out.end_record(start);
}

void encode_attachment_index(ByteWriter& out, const AttachmentIndexRecord& index) {
  encode_fields(out, Opcode::kAttachmentIndex, index);
}

void encode_chunk_header(ByteWriter& out, const ChunkView& chunk) {
  out.u8(static_cast<std::uint8_t>(Opcode::kChunk));
  out.u64(kChunkFixedFieldsBytes + chunk.compression.size() + chunk.records_size);
  FieldWriter io(out);
  fields(io, chunk);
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
  FieldWriter io(out);
  for (const MessageIndexEntry& entry : entries) fields(io, entry);
  out.end_record(start);
}

void encode_chunk_index(ByteWriter& out, const ChunkIndexRecord& index) {
  encode_fields(out, Opcode::kChunkIndex, index);
}

void encode_statistics(ByteWriter& out, const StatisticsRecord& statistics) {
  encode_fields(out, Opcode::kStatistics, statistics);
}

void encode_summary_offset(ByteWriter& out, const SummaryOffsetRecord& offset) {
  encode_fields(out, Opcode::kSummaryOffset, offset);
}

void encode_data_end(ByteWriter& out, std::uint32_t data_section_crc) {
  const std::size_t start = out.begin_record(Opcode::kDataEnd);
  out.u32(data_section_crc);
  out.end_record(start);
}

void encode_footer(ByteWriter& out, const FooterRecord& footer) { encode_fields(out, Opcode::kFooter, footer); }

bool decode_header(ByteReader in, HeaderRecord& header) { return decode_fields(in, header); }

bool decode_schema(ByteReader in, SchemaRecord& schema) { return decode_fields(in, schema); }

bool decode_channel(ByteReader in, ChannelRecord& channel) { return decode_fields(in, channel); }

bool decode_attachment(ByteReader in, AttachmentRecord& attachment) {
  const std::uint8_t* content = in.take(0);
  FieldReader io(in);
  fields(io, attachment);
  const std::uint64_t size = in.u64();
  const std::uint8_t* data = size <= in.remaining() ? in.take(static_cast<std::size_t>(size)) : nullptr;
  const std::size_t covered = in.position();
  const std::uint32_t crc = in.u32();
  if (!in.ok() || data == nullptr || content == nullptr) return false;
  attachment.data.assign(data, data + size);
  return crc == 0 || crc == crc32(content, covered);  // 0: the writer did not compute one (MCAP spec)
}

bool decode_message(ByteReader in, MessageView& message) {
  FieldReader io(in);
  fields(io, message);
  message.size = in.remaining();
  message.data = in.take(message.size);
  return in.ok();
}

bool decode_chunk(ByteReader in, ChunkView& chunk) {
  FieldReader io(in);
  fields(io, chunk);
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
  FieldReader io(array);
  entries.clear();
  while (array.ok() && array.remaining() > 0) {
    MessageIndexEntry entry;
    fields(io, entry);
    entries.push_back(entry);
  }
  return in.ok() && array.ok();
}

bool decode_chunk_index(ByteReader in, ChunkIndexRecord& index) { return decode_fields(in, index); }

bool decode_statistics(ByteReader in, StatisticsRecord& statistics) { return decode_fields(in, statistics); }

bool decode_summary_offset(ByteReader in, SummaryOffsetRecord& offset) { return decode_fields(in, offset); }

bool decode_data_end(ByteReader in, std::uint32_t& data_section_crc) {
  data_section_crc = in.u32();
  return in.ok();
}

bool decode_footer(ByteReader in, FooterRecord& footer) { return decode_fields(in, footer); }

}  // namespace walk_record::mcap
