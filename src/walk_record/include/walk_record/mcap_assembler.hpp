#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "walk_record/byte_writer.hpp"
#include "walk_record/crc32.hpp"
#include "walk_record/records.hpp"
#include "walk_record/status.hpp"

namespace walk_record::mcap {

/// One channel's message index for a chunk being written.
struct ChannelIndexRef {
  std::uint16_t channel_id = 0;
  const std::vector<MessageIndexEntry>* entries = nullptr;  ///< sorted by log time
};

/// Lays out an indexed MCAP file (mcap.dev/spec, "File Structure"):
///   Magic, Header, data section (Schema, Channel, Chunk + its Message Index records), DataEnd,
///   summary (Schema, Channel, Statistics, Chunk Index, Attachment Index groups), Summary Offsets,
///   Footer, Magic.
/// It keeps what the summary needs (schemas, channels, chunk indexes, statistics) and the running
/// data-section CRC. Every add_* call goes to the file at once (write(), no user-space buffering), so a
/// crash loses nothing that was handed over. Shared by McapWriter and recover().
class McapAssembler {
 public:
  McapAssembler() = default;
  ~McapAssembler();
  McapAssembler(const McapAssembler&) = delete;
  McapAssembler& operator=(const McapAssembler&) = delete;

  /// Creates (truncates) `path` and writes the magic and Header.
  Status open(const std::string& path, const HeaderRecord& header);
  /// Writes the Schema record to the data section. Re-adding an identical record is a no-op;
  /// a different record with a known id is an error.
  Status add_schema(const SchemaRecord& schema);
  Status add_channel(const ChannelRecord& channel);
  /// Writes an Attachment record to the data section (indexed in the summary).
  Status add_attachment(const AttachmentRecord& attachment);
  /// Writes a Chunk record (records already compressed as `chunk.compression` says), then one
  /// Message Index record per entry of `indexes`, and flushes them together.
  Status add_chunk(const ChunkView& chunk, const std::vector<ChannelIndexRef>& indexes);
  /// Writes DataEnd, the summary, the footer and the closing magic, then closes the file.
  Status finish();

  bool is_open() const { return fd_ >= 0; }
  bool has_schema(std::uint16_t id) const { return schemas_.count(id) != 0; }
  bool has_channel(std::uint16_t id) const { return channels_.count(id) != 0; }
  /// fsync() after every chunk: survives power loss, not only a process crash. Off by default.
  void set_sync_each_chunk(bool sync) { sync_each_chunk_ = sync; }
  const StatisticsRecord& statistics() const { return statistics_; }
  std::uint64_t bytes_written() const { return file_offset_; }

 private:
  Status flush_staging();
  /// Adds a schema or channel under its id to `table` (its size into `count`) and writes it with `encode`; the same
  /// record again is fine and written once, a different one under its id an error naming it as a `kind`.
  template <typename Record, typename Count>
  Status add_once(std::map<std::uint16_t, Record>& table, Count& count, const Record& record, const std::string& kind,
                  void (*encode)(ByteWriter&, const Record&));
  Status write_to_file(const std::uint8_t* data, std::size_t size);
  void stage_summary(std::vector<SummaryOffsetRecord>& offsets);
  void close_file();

  int fd_ = -1;
  std::string path_;
  bool sync_each_chunk_ = false;
  bool write_failed_ = false;
  std::uint64_t file_offset_ = 0;  // bytes already written to the file
  ByteWriter staging_;             // bytes of the current call, not yet written
  bool in_data_section_ = false;   // the data-section CRC covers magic, Header, ... up to DataEnd
  Crc32 data_section_crc_;
  std::map<std::uint16_t, SchemaRecord> schemas_;
  std::map<std::uint16_t, ChannelRecord> channels_;
  std::vector<ChunkIndexRecord> chunk_indexes_;
  std::vector<AttachmentIndexRecord> attachment_indexes_;
  StatisticsRecord statistics_;
};

}  // namespace walk_record::mcap
