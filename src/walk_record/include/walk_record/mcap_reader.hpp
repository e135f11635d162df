#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "walk_record/file_source.hpp"
#include "walk_record/message_cursor.hpp"
#include "walk_record/records.hpp"
#include "walk_record/status.hpp"

namespace walk_record::mcap {

/// Reads an indexed MCAP file (one with a summary section, as McapWriter and recover() write):
/// schemas, channels, statistics and chunk indexes come from the summary; messages are read chunk
/// by chunk through the chunk indexes, decompressed and CRC-checked. Files without a summary
/// (a crashed recording) are refused with a message pointing to recover().
class McapReader {
 public:
  /// Reads the header, footer and summary, and checks the summary CRC.
  Status open(const std::string& path);

  const HeaderRecord& header() const { return header_; }
  const std::map<std::uint16_t, SchemaRecord>& schemas() const { return schemas_; }
  const std::map<std::uint16_t, ChannelRecord>& channels() const { return channels_; }
  const StatisticsRecord& statistics() const { return statistics_; }
  bool has_statistics() const { return has_statistics_; }
  const std::vector<ChunkIndexRecord>& chunk_indexes() const { return chunk_indexes_; }
  const std::vector<SummaryOffsetRecord>& summary_offsets() const { return summary_offsets_; }
  const FooterRecord& footer() const { return footer_; }
  std::uint32_t data_section_crc() const { return data_section_crc_; }
  /// The schema of a channel, or nullptr when it has none.
  const SchemaRecord* schema_of(const ChannelRecord& channel) const;

  /// The decompressed, CRC-checked records of chunk `chunk_number` (order of chunk_indexes()).
  Status read_chunk(std::size_t chunk_number, std::vector<std::uint8_t>& records) const;
  /// Calls `visit` for each message of one chunk, in file order.
  Status for_each_message_in_chunk(std::size_t chunk_number,
                                   const std::function<void(const MessageView&)>& visit) const;
  /// All messages in log-time order (ties in file order). The reader must outlive the cursor.
  MessageCursor messages() const { return MessageCursor(*this); }

  /// Full integrity check: the data-section CRC, every chunk's CRC, every Message Index record
  /// against its chunk, and the statistics against what the chunks hold.
  Status verify() const;

 private:
  Status read_header();
  Status read_footer();
  Status read_summary();
  Status verify_data_section_crc() const;
  Status verify_message_indexes(std::size_t chunk_number, const std::vector<std::uint8_t>& records,
                                std::uint64_t& message_count) const;

  FileSource file_;
  HeaderRecord header_;
  FooterRecord footer_;
  std::uint32_t data_section_crc_ = 0;
  std::map<std::uint16_t, SchemaRecord> schemas_;
  std::map<std::uint16_t, ChannelRecord> channels_;
  StatisticsRecord statistics_;
  bool has_statistics_ = false;
  std::vector<ChunkIndexRecord> chunk_indexes_;
  std::vector<SummaryOffsetRecord> summary_offsets_;
};

}  // namespace walk_record::mcap
