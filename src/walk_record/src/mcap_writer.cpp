#include "walk_record/mcap_writer.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <limits>

#include "walk_record/crc32.hpp"

namespace walk_record::mcap {
namespace {

constexpr std::size_t kMinChunkBytes = std::size_t{1} << 10;
constexpr std::size_t kMaxChunkBytes = std::size_t{256} << 20;

/// Adds `record` with `add` under the id `next_id`, which then moves on; `call` names the call in the errors
/// (e.g. "add_schema('walk::Sample')"), `kind` the ids: 0 is not an id, so after 65535 none is left.
template <typename Record, typename Add>
Result<std::uint16_t> add_with_next_id(std::uint16_t& next_id, Record record, const std::string& call,
                                       const std::string& kind, const Add& add) {
  if (next_id == 0) {
    return Status::error(call + ": all 65535 " + kind + " ids are used");
  }
  record.id = next_id;
  const Status added = add(record);
  if (!added) {
    return Status::error(call + ": " + added.message());
  }
  return next_id++;
}

}  // namespace

McapWriter::McapWriter(WriterOptions options)
    : options_(std::move(options)), compressor_(options_.compression, options_.zstd_level) {}

McapWriter::~McapWriter() {
  if (is_open()) {
    (void)close();
  }
}

Status McapWriter::open(const std::string& path) {
  if (is_open()) {
    return Status::error("McapWriter::open('" + path + "'): already writing '" + final_path_ + "'");
  }
  if (options_.chunk_target_bytes < kMinChunkBytes || options_.chunk_target_bytes > kMaxChunkBytes) {
    return Status::error("WriterOptions::chunk_target_bytes = " + std::to_string(options_.chunk_target_bytes) +
                         " is outside [1 KiB, 256 MiB]");
  }
  final_path_ = path;
  chunk_.reset();
  channel_known_.clear();
  next_schema_id_ = 1;
  next_channel_id_ = 1;
  assembler_.set_sync_each_chunk(options_.sync_each_chunk);
  return assembler_.open(temporary_path(path), HeaderRecord{options_.profile, options_.library});
}

Result<std::uint16_t> McapWriter::add_schema(const std::string& name, const std::string& encoding,
                                             const std::string& data) {
  const SchemaRecord schema{0, name, encoding, {data.begin(), data.end()}};
  return add_with_next_id(next_schema_id_, schema, "add_schema('" + name + "')", "schema",
                          [this](const SchemaRecord& record) { return assembler_.add_schema(record); });
}

Result<std::uint16_t> McapWriter::add_channel(std::uint16_t schema_id, const std::string& topic,
                                              const std::string& message_encoding,
                                              const std::map<std::string, std::string>& metadata) {
  const ChannelRecord channel{0, schema_id, topic, message_encoding, metadata};
  Result<std::uint16_t> id =
      add_with_next_id(next_channel_id_, channel, "add_channel('" + topic + "')", "channel",
                       [this](const ChannelRecord& record) { return assembler_.add_channel(record); });
  if (id) {
    if (channel_known_.size() <= id.value()) {
      channel_known_.resize(static_cast<std::size_t>(id.value()) + 1, false);
    }
    channel_known_[id.value()] = true;
  }
  return id;
}

Status McapWriter::add_attachment(const AttachmentRecord& attachment) {
  const Status added = assembler_.add_attachment(attachment);
  return added ? added : Status::error("add_attachment('" + attachment.name + "'): " + added.message());
}

Status McapWriter::write(std::uint16_t channel_id, std::uint32_t sequence, std::uint64_t log_time_ns,
                         std::uint64_t publish_time_ns, const std::uint8_t* data, std::size_t size) {
  if (!is_open()) {
    return Status::error("McapWriter::write: no file is open");
  }
  if (channel_id >= channel_known_.size() || !channel_known_[channel_id]) {
    return Status::error("McapWriter::write: unknown channel id " + std::to_string(channel_id));
  }
  chunk_.add_message(MessageView{channel_id, sequence, log_time_ns, publish_time_ns, data, size});
  if (chunk_.uncompressed_bytes() >= options_.chunk_target_bytes) {
    return flush_chunk();
  }
  return Status::ok();
}

Status McapWriter::flush_chunk() {
  if (chunk_.empty()) {
    return Status::ok();
  }
  if (options_.compression != Compression::kNone) {
    Status compressed = compressor_.compress(chunk_.records(), chunk_.uncompressed_bytes());
    if (!compressed) {
      chunk_.reset();
      return Status::error("chunk of '" + final_path_ + "' lost: " + compressed.message());
    }
  }
  const bool raw = options_.compression == Compression::kNone;
  ChunkView chunk;
  chunk.message_start_time_ns = chunk_.message_start_time_ns();
  chunk.message_end_time_ns = chunk_.message_end_time_ns();
  chunk.uncompressed_size = chunk_.uncompressed_bytes();
  chunk.uncompressed_crc = crc32(chunk_.records(), chunk_.uncompressed_bytes());
  chunk.compression = compression_name(options_.compression);
  chunk.records = raw ? chunk_.records() : compressor_.output().data();
  chunk.records_size = raw ? chunk_.uncompressed_bytes() : compressor_.output().size();

  index_refs_.clear();
  for (std::uint16_t channel_id : chunk_.channels()) {
    index_refs_.push_back({channel_id, &chunk_.sorted_index(channel_id)});
  }
  Status written = assembler_.add_chunk(chunk, index_refs_);
  chunk_.reset();
  return written;
}

Status McapWriter::close() {
  if (!is_open()) {
    return Status::error("McapWriter::close: no file is open");
  }
  Status chunk_written = flush_chunk();
  Status finished = assembler_.finish();
  if (!chunk_written) {
    return chunk_written;
  }
  if (!finished) {
    return finished;
  }
  const std::string temporary = temporary_path(final_path_);
  if (std::rename(temporary.c_str(), final_path_.c_str()) != 0) {
    return Status::error("cannot rename '" + temporary + "' to '" + final_path_ + "': " + std::strerror(errno));
  }
  return Status::ok();
}

}  // namespace walk_record::mcap
