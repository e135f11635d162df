#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace walk_record::mcap {

/// The MCAP records this library reads and writes (mcap.dev/spec, major version 0). Every record
/// on disk is <opcode uint8><content length uint64><content>; integers are little-endian.
enum class Opcode : std::uint8_t {
  kHeader = 0x01,
  kFooter = 0x02,
  kSchema = 0x03,
  kChannel = 0x04,
  kMessage = 0x05,
  kChunk = 0x06,
  kMessageIndex = 0x07,
  kChunkIndex = 0x08,
  kAttachment = 0x09,
  kAttachmentIndex = 0x0A,
  kStatistics = 0x0B,
  kMetadata = 0x0C,
  kMetadataIndex = 0x0D,
  kSummaryOffset = 0x0E,
  kDataEnd = 0x0F,
};

/// 0x89 "MCAP" '0' "\r\n": starts and ends every file.
constexpr std::array<std::uint8_t, 8> kMagic = {0x89, 'M', 'C', 'A', 'P', '0', '\r', '\n'};
/// opcode (1) + content length (8).
constexpr std::size_t kRecordPrefixBytes = 9;
/// Footer content: summary_start, summary_offset_start, summary_crc.
constexpr std::size_t kFooterContentBytes = 8 + 8 + 4;
/// DataEnd content: data_section_crc.
constexpr std::size_t kDataEndContentBytes = 4;

struct HeaderRecord {
  std::string profile;
  std::string library;
};

struct SchemaRecord {
  std::uint16_t id = 0;            ///< never 0 (0 means "no schema")
  std::string name;                ///< e.g. "walk::Sample"
  std::string encoding;            ///< e.g. "omgidl"
  std::vector<std::uint8_t> data;  ///< e.g. the IDL text
};

struct ChannelRecord {
  std::uint16_t id = 0;
  std::uint16_t schema_id = 0;
  std::string topic;
  std::string message_encoding;  ///< e.g. "cdr"
  std::map<std::string, std::string> metadata;
};

/// A Message record whose payload stays in the buffer it was parsed from.
struct MessageView {
  std::uint16_t channel_id = 0;
  std::uint32_t sequence = 0;
  std::uint64_t log_time_ns = 0;
  std::uint64_t publish_time_ns = 0;
  const std::uint8_t* data = nullptr;
  std::size_t size = 0;
};

/// A Chunk record whose (possibly compressed) records stay in the buffer it was parsed from.
struct ChunkView {
  std::uint64_t message_start_time_ns = 0;
  std::uint64_t message_end_time_ns = 0;
  std::uint64_t uncompressed_size = 0;
  std::uint32_t uncompressed_crc = 0;  ///< 0 = not computed
  std::string compression;             ///< "", "zstd" or "lz4"
  const std::uint8_t* records = nullptr;
  std::size_t records_size = 0;
};

struct AttachmentRecord {
  std::uint64_t log_time_ns = 0;
  std::uint64_t create_time_ns = 0;
  std::string name;        ///< e.g. "surena_v.urdf"
  std::string media_type;  ///< e.g. "application/xml"
  std::vector<std::uint8_t> data;
};

/// Where an attachment sits in the file (summary section), for readers that list attachments.
struct AttachmentIndexRecord {
  std::uint64_t offset = 0;  ///< of the Attachment record, from the start of the file
  std::uint64_t length = 0;  ///< whole record, prefix included
  std::uint64_t log_time_ns = 0;
  std::uint64_t create_time_ns = 0;
  std::uint64_t data_size = 0;
  std::string name;
  std::string media_type;
};

struct MessageIndexEntry {
  std::uint64_t log_time_ns = 0;
  std::uint64_t offset = 0;  ///< from the start of the uncompressed chunk records
};

struct ChunkIndexRecord {
  std::uint64_t message_start_time_ns = 0;
  std::uint64_t message_end_time_ns = 0;
  std::uint64_t chunk_start_offset = 0;                          ///< from the start of the file
  std::uint64_t chunk_length = 0;                                ///< whole record, prefix included
  std::map<std::uint16_t, std::uint64_t> message_index_offsets;  ///< channel -> file offset
  std::uint64_t message_index_length = 0;
  std::string compression;
  std::uint64_t compressed_size = 0;
  std::uint64_t uncompressed_size = 0;
};

struct StatisticsRecord {
  std::uint64_t message_count = 0;
  std::uint16_t schema_count = 0;
  std::uint32_t channel_count = 0;
  std::uint32_t attachment_count = 0;
  std::uint32_t metadata_count = 0;
  std::uint32_t chunk_count = 0;
  std::uint64_t message_start_time_ns = 0;
  std::uint64_t message_end_time_ns = 0;
  std::map<std::uint16_t, std::uint64_t> channel_message_counts;
};

struct SummaryOffsetRecord {
  Opcode group_opcode = Opcode::kSchema;
  std::uint64_t group_start = 0;
  std::uint64_t group_length = 0;
};

struct FooterRecord {
  std::uint64_t summary_start = 0;
  std::uint64_t summary_offset_start = 0;
  std::uint32_t summary_crc = 0;
};

}  // namespace walk_record::mcap
