#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "walk_record/chunk_builder.hpp"
#include "walk_record/compression.hpp"
#include "walk_record/mcap_assembler.hpp"
#include "walk_record/status.hpp"

namespace walk_record::mcap {

/// Writer settings (checked by McapWriter::open).
struct WriterOptions {
  Compression compression = Compression::kZstd;
  /// A chunk is closed (compressed, written, flushed) once its uncompressed records reach this.
  /// Bigger compresses better; smaller loses less on a crash. Range [1 KiB, 256 MiB].
  std::size_t chunk_target_bytes = std::size_t{1} << 20;
  int zstd_level = 1;   ///< zstd's fastest standard level: the recorder favours CPU over ratio
  std::string profile;  ///< "" (no well-known profile: DDS topics, OMG IDL schemas)
  std::string library = "walk_record";
  bool sync_each_chunk = false;  ///< fdatasync after each chunk (power-loss safety, slower)
};

/// Records messages into an indexed, chunked MCAP file (mcap.dev/spec).
///
/// The file is written as `path + ".tmp"` and renamed to `path` by close(), so a file named
/// `path` is always complete; a crash leaves the .tmp file, which recover() turns into a valid one.
/// Schemas and channels go to the data section as soon as they are added. write() appends the
/// message to an in-memory chunk (no allocation once buffers have grown, no system call); when
/// the chunk reaches its target size it is compressed, CRC'd and written with its Message Index
/// records in one write(), so a crash loses at most the open chunk.
/// Not thread-safe: one thread owns a writer.
class McapWriter {
 public:
  explicit McapWriter(WriterOptions options = WriterOptions());
  /// Closes the file (as close()) if it is still open.
  ~McapWriter();
  McapWriter(const McapWriter&) = delete;
  McapWriter& operator=(const McapWriter&) = delete;

  Status open(const std::string& path);
  /// Registers a schema (e.g. name "walk::Sample", encoding "omgidl", data = IDL text).
  Result<std::uint16_t> add_schema(const std::string& name, const std::string& encoding, const std::string& data);
  /// Registers a channel; schema_id 0 means "no schema".
  Result<std::uint16_t> add_channel(std::uint16_t schema_id, const std::string& topic,
                                    const std::string& message_encoding,
                                    const std::map<std::string, std::string>& metadata = {});
  /// Writes a file attachment (e.g. the robot's URDF) to the data section at once.
  Status add_attachment(const AttachmentRecord& attachment);
  /// Appends one message. Returns an error (never throws) for an unknown channel, a closed
  /// writer, or a failed chunk write.
  Status write(std::uint16_t channel_id, std::uint32_t sequence, std::uint64_t log_time_ns,
               std::uint64_t publish_time_ns, const std::uint8_t* data, std::size_t size);
  /// Writes the open chunk, the summary and the footer, then renames the .tmp file to `path`.
  Status close();

  bool is_open() const { return assembler_.is_open(); }
  /// Counts of what reached the file so far (messages of the open chunk not included).
  const StatisticsRecord& statistics() const { return assembler_.statistics(); }
  static std::string temporary_path(const std::string& path) { return path + ".tmp"; }

 private:
  Status flush_chunk();

  WriterOptions options_;
  std::string final_path_;
  McapAssembler assembler_;
  ChunkBuilder chunk_;
  ChunkCompressor compressor_;
  std::vector<ChannelIndexRef> index_refs_;
  std::vector<bool> channel_known_;  // indexed by channel id
  std::uint16_t next_schema_id_ = 1;
  std::uint16_t next_channel_id_ = 1;
};

}  // namespace walk_record::mcap
