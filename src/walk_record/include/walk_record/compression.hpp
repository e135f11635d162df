#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "walk_record/status.hpp"

namespace walk_record::mcap {

/// Chunk compression formats MCAP knows (mcap.dev/spec/registry, "compression"): zstd frames, LZ4
/// *frame* format (not raw blocks), or none.
enum class Compression { kNone, kLz4, kZstd };

/// The name written in Chunk and Chunk Index records: "", "lz4" or "zstd".
const char* compression_name(Compression compression);
/// Parses "none"/"" , "lz4" or "zstd" (configuration-time helper).
Result<Compression> compression_from_string(const std::string& name);

/// Compresses chunk records, reusing its compression context and output buffer from one chunk to
/// the next so that a steady-state recording does not allocate per chunk.
class ChunkCompressor {
 public:
  /// `zstd_level` 1 is zstd's fastest standard level; the recorder prefers CPU over ratio.
  explicit ChunkCompressor(Compression compression, int zstd_level = 1);
  ~ChunkCompressor();
  ChunkCompressor(const ChunkCompressor&) = delete;
  ChunkCompressor& operator=(const ChunkCompressor&) = delete;

  /// Compresses `size` bytes into output(); for kNone, output() is a copy.
  Status compress(const std::uint8_t* data, std::size_t size);
  const std::vector<std::uint8_t>& output() const { return output_; }
  Compression compression() const { return compression_; }

 private:
  Compression compression_;
  int zstd_level_;
  void* zstd_context_ = nullptr;  // ZSTD_CCtx*, kept opaque so zstd.h stays out of this header
  std::vector<std::uint8_t> output_;
};

/// Largest uncompressed chunk a reader accepts: twice the writer's largest chunk target (256 MiB).
constexpr std::uint64_t kMaxUncompressedChunkBytes = std::uint64_t{512} << 20;

/// Decompresses a chunk's records given its compression name, into `out` resized to
/// `uncompressed_size`. Fails (with the reason) on an unknown name, corrupt data or a size that
/// does not match. A size the compressed bytes cannot hold (the frame's own content size, the
/// format's largest ratio, kMaxUncompressedChunkBytes) fails before anything is allocated.
Status decompress_chunk(const std::string& compression, const std::uint8_t* data, std::size_t size,
                        std::uint64_t uncompressed_size, std::vector<std::uint8_t>& out);

}  // namespace walk_record::mcap
