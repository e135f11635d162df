#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "walk_record/byte_reader.hpp"
#include "walk_record/byte_writer.hpp"
#include "walk_record/records.hpp"

namespace walk_record::mcap {

// Serialization of each MCAP record (mcap.dev/spec, "Records" and "Serialization").
// encode_* append a whole record (opcode, length, content) to `out`.
// decode_* parse a record's content (the bytes after the 9-byte prefix) and return false when it
// is too short; trailing bytes are ignored, as the spec allows records to grow new fields.

void encode_header(ByteWriter& out, const HeaderRecord& header);
void encode_schema(ByteWriter& out, const SchemaRecord& schema);
void encode_channel(ByteWriter& out, const ChannelRecord& channel);
void encode_message(ByteWriter& out, const MessageView& message);
void encode_chunk(ByteWriter& out, const ChunkView& chunk);
/// A Chunk record without its records bytes (which the caller writes right after it), so that a
/// chunk's data need not be copied into the output buffer.
void encode_chunk_header(ByteWriter& out, const ChunkView& chunk);
void encode_message_index(ByteWriter& out, std::uint16_t channel_id, const std::vector<MessageIndexEntry>& entries);
void encode_chunk_index(ByteWriter& out, const ChunkIndexRecord& index);
/// The record's crc field covers every byte of its content before it.
void encode_attachment(ByteWriter& out, const AttachmentRecord& attachment);
void encode_attachment_index(ByteWriter& out, const AttachmentIndexRecord& index);
void encode_statistics(ByteWriter& out, const StatisticsRecord& statistics);
void encode_summary_offset(ByteWriter& out, const SummaryOffsetRecord& offset);
void encode_data_end(ByteWriter& out, std::uint32_t data_section_crc);
void encode_footer(ByteWriter& out, const FooterRecord& footer);

/// Fixed-size part of a Message record before its payload.
constexpr std::size_t kMessageFieldsBytes = 2 + 4 + 8 + 8;
/// Chunk content besides the compression name and the records: times, size, crc, two lengths.
constexpr std::size_t kChunkFixedFieldsBytes = 8 + 8 + 8 + 4 + 4 + 8;

bool decode_header(ByteReader content, HeaderRecord& header);
bool decode_schema(ByteReader content, SchemaRecord& schema);
bool decode_channel(ByteReader content, ChannelRecord& channel);
bool decode_message(ByteReader content, MessageView& message);
/// False also when the record's crc (non-zero) does not match its content.
bool decode_attachment(ByteReader content, AttachmentRecord& attachment);
bool decode_chunk(ByteReader content, ChunkView& chunk);
bool decode_message_index(ByteReader content, std::uint16_t& channel_id, std::vector<MessageIndexEntry>& entries);
bool decode_chunk_index(ByteReader content, ChunkIndexRecord& index);
bool decode_statistics(ByteReader content, StatisticsRecord& statistics);
bool decode_summary_offset(ByteReader content, SummaryOffsetRecord& offset);
bool decode_data_end(ByteReader content, std::uint32_t& data_section_crc);
bool decode_footer(ByteReader content, FooterRecord& footer);

}  // namespace walk_record::mcap
