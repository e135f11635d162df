#include "walk_record/mcap_reader.hpp"

#include <algorithm>
#include <cstring>

#include "walk_record/chunk_decoder.hpp"
#include "walk_record/crc32.hpp"
#include "walk_record/record_codec.hpp"

namespace walk_record::mcap {
namespace {

constexpr std::size_t kFooterRecordBytes = kRecordPrefixBytes + kFooterContentBytes;
constexpr std::size_t kDataEndRecordBytes = kRecordPrefixBytes + kDataEndContentBytes;

bool is_magic(const std::vector<std::uint8_t>& bytes, std::size_t at) {
  return bytes.size() >= at + kMagic.size() && std::memcmp(bytes.data() + at, kMagic.data(), kMagic.size()) == 0;
}

}  // namespace

Status McapReader::open(const std::string& path) {
  header_ = HeaderRecord();
  footer_ = FooterRecord();
  data_section_crc_ = 0;
  schemas_.clear();
  channels_.clear();
  statistics_ = StatisticsRecord();
  has_statistics_ = false;
  chunk_indexes_.clear();
  summary_offsets_.clear();
  Status status = file_.open(path);
  if (status) status = read_header();
  if (status) status = read_footer();
  if (status) status = read_summary();
  if (!status) {
    return Status::error("McapReader::open('" + path + "'): " + status.message());
  }
  return Status::ok();
}

Status McapReader::read_header() {
  const std::size_t minimum = 2 * kMagic.size() + kRecordPrefixBytes + 8 + kFooterRecordBytes;
  if (file_.size() < minimum) {
    return Status::error("file of " + std::to_string(file_.size()) + " bytes is too small");
  }
  std::vector<std::uint8_t> bytes;
  Status status = file_.read(0, kMagic.size() + kRecordPrefixBytes, bytes);
  if (!status) return status;
  if (!is_magic(bytes, 0)) return Status::error("leading magic bytes missing (not an MCAP file)");
  ByteReader prefix(bytes.data() + kMagic.size(), kRecordPrefixBytes);
  const auto opcode = static_cast<Opcode>(prefix.u8());
  const std::uint64_t length = prefix.u64();
  if (opcode != Opcode::kHeader || length > file_.size()) {
    return Status::error("first record is not a Header");
  }
  status = file_.read(kMagic.size() + kRecordPrefixBytes, static_cast<std::size_t>(length), bytes);
  if (!status) return status;
  if (!decode_header(ByteReader(bytes.data(), bytes.size()), header_)) {
    return Status::error("Header record is malformed");
  }
  return Status::ok();
}

Status McapReader::read_footer() {
  std::vector<std::uint8_t> bytes;
  const std::uint64_t footer_offset = file_.size() - kFooterRecordBytes - kMagic.size();
  Status status = file_.read(footer_offset, kFooterRecordBytes + kMagic.size(), bytes);
  if (!status) return status;
  if (!is_magic(bytes, kFooterRecordBytes)) {
    return Status::error(
        "trailing magic bytes missing: the file is incomplete (a crashed "
        "recording?); recover() can rebuild it");
  }
  ByteReader in(bytes.data(), bytes.size());
  if (static_cast<Opcode>(in.u8()) != Opcode::kFooter || in.u64() != kFooterContentBytes ||
      !decode_footer(in.sub_reader(kFooterContentBytes), footer_)) {
    return Status::error("Footer record missing before the trailing magic");
  }
  if (footer_.summary_start == 0) {
    return Status::error("file has no summary section (not indexed); recover() can rebuild it");
  }
  if (footer_.summary_start < kDataEndRecordBytes || footer_.summary_start > footer_offset) {
    return Status::error("Footer summary_start " + std::to_string(footer_.summary_start) + " is outside the file");
  }
  status = file_.read(footer_.summary_start - kDataEndRecordBytes, kDataEndRecordBytes, bytes);
  if (!status) return status;
  ByteReader data_end(bytes.data(), bytes.size());
  if (static_cast<Opcode>(data_end.u8()) != Opcode::kDataEnd || data_end.u64() != kDataEndContentBytes ||
      !decode_data_end(data_end, data_section_crc_)) {
    return Status::error("no DataEnd record right before the summary section");
  }
  return Status::ok();
}

Status McapReader::read_summary() {
  const std::uint64_t footer_offset = file_.size() - kFooterRecordBytes - kMagic.size();
  std::vector<std::uint8_t> bytes;
  Status status =
      file_.read(footer_.summary_start, static_cast<std::size_t>(footer_offset - footer_.summary_start + 25), bytes);
  if (!status) return status;
  // The CRC covers the summary, the summary offsets and the footer up to its crc field (25 bytes).
  if (footer_.summary_crc != 0 && crc32(bytes.data(), bytes.size()) != footer_.summary_crc) {
    return Status::error("summary CRC mismatch: summary hashes to " +
                         std::to_string(crc32(bytes.data(), bytes.size())) + ", footer says " +
                         std::to_string(footer_.summary_crc));
  }
  const std::size_t summary_size = bytes.size() - 25;
  return for_each_record(
      bytes.data(), summary_size, [&](Opcode opcode, ByteReader content, std::size_t offset) -> Status {
        bool ok = true;
        switch (opcode) {
          case Opcode::kSchema: {
            SchemaRecord schema;
            ok = decode_schema(content, schema);
            schemas_[schema.id] = std::move(schema);
            break;
          }
          case Opcode::kChannel: {
            ChannelRecord channel;
            ok = decode_channel(content, channel);
            channels_[channel.id] = std::move(channel);
            break;
          }
          case Opcode::kStatistics:
            ok = decode_statistics(content, statistics_);
            has_statistics_ = true;
            break;
          case Opcode::kChunkIndex: {
            ChunkIndexRecord index;
            ok = decode_chunk_index(content, index);
            chunk_indexes_.push_back(std::move(index));
            break;
          }
          case Opcode::kSummaryOffset: {
            SummaryOffsetRecord summary_offset;
            ok = decode_summary_offset(content, summary_offset);
            summary_offsets_.push_back(summary_offset);
            break;
          }
          default: break;  // other summary records (attachment/metadata indexes) are not used here
        }
        return ok ? Status::ok()
                  : Status::error("malformed summary record (opcode " + std::to_string(static_cast<int>(opcode)) +
                                  ") at file offset " + std::to_string(footer_.summary_start + offset));
      });
}

const SchemaRecord* McapReader::schema_of(const ChannelRecord& channel) const {
  const auto found = schemas_.find(channel.schema_id);
  return found == schemas_.end() ? nullptr : &found->second;
}

Status McapReader::read_chunk(std::size_t chunk_number, std::vector<std::uint8_t>& records) const {
  if (chunk_number >= chunk_indexes_.size()) {
    return Status::error("no chunk number " + std::to_string(chunk_number));
  }
  const ChunkIndexRecord& index = chunk_indexes_[chunk_number];
  const std::string where =
      "chunk " + std::to_string(chunk_number) + " at offset " + std::to_string(index.chunk_start_offset) + ": ";
  std::vector<std::uint8_t> bytes;
  Status status = file_.read(index.chunk_start_offset, static_cast<std::size_t>(index.chunk_length), bytes);
  if (!status) return Status::error(where + status.message());
  ByteReader in(bytes.data(), bytes.size());
  ChunkView chunk;
  if (static_cast<Opcode>(in.u8()) != Opcode::kChunk || in.u64() != index.chunk_length - kRecordPrefixBytes ||
      !decode_chunk(in, chunk)) {
    return Status::error(where + "no well-formed Chunk record there");
  }
  status = decompress_and_check(chunk, records);
  return status ? Status::ok() : Status::error(where + status.message());
}

Status McapReader::for_each_message_in_chunk(std::size_t chunk_number,
                                             const std::function<void(const MessageView&)>& visit) const {
  std::vector<std::uint8_t> records;
  Status status = read_chunk(chunk_number, records);
  if (!status) return status;
  return for_each_record(records.data(), records.size(),
                         [&](Opcode opcode, ByteReader content, std::size_t offset) -> Status {
                           if (opcode != Opcode::kMessage) return Status::ok();
                           MessageView message;
                           if (!decode_message(content, message)) {
                             return Status::error("chunk " + std::to_string(chunk_number) +
                                                  ": malformed Message at records offset " + std::to_string(offset));
                           }
                           visit(message);
                           return Status::ok();
                         });
}

}  // namespace walk_record::mcap
