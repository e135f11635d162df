#include "walk_record/mcap_assembler.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "walk_record/record_codec.hpp"

namespace walk_record::mcap {
namespace {

bool same_record(const SchemaRecord& a, const SchemaRecord& b) {
  return a.id == b.id && a.name == b.name && a.encoding == b.encoding && a.data == b.data;
}

bool same_record(const ChannelRecord& a, const ChannelRecord& b) {
  return a.id == b.id && a.schema_id == b.schema_id && a.topic == b.topic && a.message_encoding == b.message_encoding &&
         a.metadata == b.metadata;
}

void widen_time_range(StatisticsRecord& statistics, const ChunkView& chunk) {
  const bool first = statistics.message_count == 0;
  if (first || chunk.message_start_time_ns < statistics.message_start_time_ns) {
    statistics.message_start_time_ns = chunk.message_start_time_ns;
  }
  if (first || chunk.message_end_time_ns > statistics.message_end_time_ns) {
    statistics.message_end_time_ns = chunk.message_end_time_ns;
  }
}

}  // namespace

McapAssembler::~McapAssembler() { close_file(); }

void McapAssembler::close_file() {
  if (fd_ >= 0) {
    ::close(fd_);
    fd_ = -1;
  }
}

Status McapAssembler::open(const std::string& path, const HeaderRecord& header) {
  close_file();
  file_offset_ = 0;
  write_failed_ = false;
  staging_.clear();
  data_section_crc_.reset();
  schemas_.clear();
  channels_.clear();
  chunk_indexes_.clear();
  attachment_indexes_.clear();
  statistics_ = StatisticsRecord();
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) {
    return Status::error("cannot create MCAP file '" + path + "': " + std::strerror(errno));
  }
  path_ = path;
  in_data_section_ = true;
  staging_.raw(kMagic.data(), kMagic.size());
  encode_header(staging_, header);
  return flush_staging();
}

Status McapAssembler::flush_staging() {
  Status written = write_to_file(staging_.data(), staging_.size());
  staging_.clear();
  return written;
}

Status McapAssembler::write_to_file(const std::uint8_t* data, std::size_t size) {
  if (fd_ < 0) {
    return Status::error("MCAP file is not open");
  }
  if (write_failed_) {
    // A partial record may sit at the end: appending more would hide it mid-file.
    return Status::error("'" + path_ +
                         "' is unusable after an earlier write failure; recover() "
                         "can salvage its complete chunks");
  }
  if (in_data_section_) {
    data_section_crc_.update(data, size);
  }
  while (size > 0) {
    const ssize_t written = ::write(fd_, data, size);
    if (written < 0 && errno == EINTR) {
      continue;
    }
    if (written <= 0) {
      write_failed_ = true;
      const std::string reason = written < 0 ? std::strerror(errno) : "wrote nothing";
      return Status::error("write to '" + path_ + "' at offset " + std::to_string(file_offset_) + " failed: " + reason);
    }
    data += written;
    size -= static_cast<std::size_t>(written);
    file_offset_ += static_cast<std::uint64_t>(written);
  }
  return Status::ok();
}

template <typename Record, typename Count>
Status McapAssembler::add_once(std::map<std::uint16_t, Record>& table, Count& count, const Record& record,
                               const std::string& kind, void (*encode)(ByteWriter&, const Record&)) {
  const auto known = table.find(record.id);
  if (known != table.end()) {
    return same_record(known->second, record)
               ? Status::ok()
               : Status::error(kind + " id " + std::to_string(record.id) + " already used by a different " + kind);
  }
  table[record.id] = record;
  count = static_cast<Count>(table.size());
  encode(staging_, record);
  return flush_staging();
}

Status McapAssembler::add_schema(const SchemaRecord& schema) {
  if (schema.id == 0) {
    return Status::error("schema '" + schema.name + "': id 0 is reserved for 'no schema'");
  }
  return add_once(schemas_, statistics_.schema_count, schema, "schema", encode_schema);
}

Status McapAssembler::add_channel(const ChannelRecord& channel) {
  if (channel.schema_id != 0 && !has_schema(channel.schema_id)) {
    return Status::error("channel '" + channel.topic + "' refers to unknown schema id " +
                         std::to_string(channel.schema_id));
  }
  return add_once(channels_, statistics_.channel_count, channel, "channel", encode_channel);
}

Status McapAssembler::add_attachment(const AttachmentRecord& attachment) {
  AttachmentIndexRecord index;
  index.offset = file_offset_;
  index.log_time_ns = attachment.log_time_ns;
  index.create_time_ns = attachment.create_time_ns;
  index.data_size = attachment.data.size();
  index.name = attachment.name;
  index.media_type = attachment.media_type;
  encode_attachment(staging_, attachment);
  index.length = staging_.size();
  Status written = flush_staging();
  if (!written) return written;
  attachment_indexes_.push_back(std::move(index));
  statistics_.attachment_count = static_cast<std::uint32_t>(attachment_indexes_.size());
  return Status::ok();
}

Status McapAssembler::add_chunk(const ChunkView& chunk, const std::vector<ChannelIndexRef>& indexes) {
  ChunkIndexRecord index;
  index.message_start_time_ns = chunk.message_start_time_ns;
  index.message_end_time_ns = chunk.message_end_time_ns;
  index.chunk_start_offset = file_offset_;
  index.compression = chunk.compression;
  index.compressed_size = chunk.records_size;
  index.uncompressed_size = chunk.uncompressed_size;

  // Header, records and indexes go out as three writes so the records are never copied.
  encode_chunk_header(staging_, chunk);
  index.chunk_length = staging_.size() + chunk.records_size;
  Status written = flush_staging();
  if (written) written = write_to_file(chunk.records, chunk.records_size);
  std::uint64_t message_count = 0;
  for (const ChannelIndexRef& channel : indexes) {
    index.message_index_offsets[channel.channel_id] = file_offset_ + staging_.size();
    encode_message_index(staging_, channel.channel_id, *channel.entries);
    message_count += channel.entries->size();
  }
  index.message_index_length = staging_.size();
  if (written) written = flush_staging();
  staging_.clear();
  if (!written) {
    return written;
  }
  if (sync_each_chunk_ && ::fdatasync(fd_) != 0) {
    return Status::error("fdatasync of '" + path_ + "' failed: " + std::strerror(errno));
  }

  if (message_count > 0) {
    widen_time_range(statistics_, chunk);
  }
  for (const ChannelIndexRef& channel : indexes) {
    statistics_.channel_message_counts[channel.channel_id] += channel.entries->size();
  }
  statistics_.message_count += message_count;
  statistics_.chunk_count += 1;
  chunk_indexes_.push_back(std::move(index));
  return Status::ok();
}

void McapAssembler::stage_summary(std::vector<SummaryOffsetRecord>& offsets) {
  // Each group is contiguous and remembered for the Summary Offset section.
  auto group = [&](Opcode opcode, auto&& stage_records) {
    const std::size_t start = staging_.size();
    stage_records();
    if (staging_.size() > start) {
      offsets.push_back({opcode, file_offset_ + start, staging_.size() - start});
    }
  };
  group(Opcode::kSchema, [&] {
    for (const auto& entry : schemas_) encode_schema(staging_, entry.second);
  });
  group(Opcode::kChannel, [&] {
    for (const auto& entry : channels_) encode_channel(staging_, entry.second);
  });
  group(Opcode::kStatistics, [&] { encode_statistics(staging_, statistics_); });
  group(Opcode::kChunkIndex, [&] {
    for (const ChunkIndexRecord& index : chunk_indexes_) encode_chunk_index(staging_, index);
  });
  group(Opcode::kAttachmentIndex, [&] {
    for (const AttachmentIndexRecord& index : attachment_indexes_) encode_attachment_index(staging_, index);
  });
}

Status McapAssembler::finish() {
  if (fd_ < 0) {
    return Status::error("MCAP file is not open");
  }
  in_data_section_ = false;
  encode_data_end(staging_, data_section_crc_.value());
  Status written = flush_staging();
  if (!written) {
    return written;
  }

  FooterRecord footer;
  footer.summary_start = file_offset_;
  std::vector<SummaryOffsetRecord> offsets;
  stage_summary(offsets);
  footer.summary_offset_start = file_offset_ + staging_.size();
  for (const SummaryOffsetRecord& offset : offsets) {
    encode_summary_offset(staging_, offset);
  }
  // The summary CRC covers the summary, the summary offsets and the footer up to its crc field.
  encode_footer(staging_, footer);
  const std::size_t crc_position = staging_.size() - 4;
  staging_.patch_u32(crc_position, crc32(staging_.data(), crc_position));
  staging_.raw(kMagic.data(), kMagic.size());
  written = flush_staging();
  if (written && ::fsync(fd_) != 0) {
    written = Status::error("fsync of '" + path_ + "' failed: " + std::strerror(errno));
  }
  close_file();
  return written;
}

}  // namespace walk_record::mcap
