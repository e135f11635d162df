#include "walk_record/compression.hpp"

#include <lz4frame.h>
#include <zstd.h>

#include <cstring>

namespace walk_record::mcap {
namespace {

Status decompress_zstd(const std::uint8_t* data, std::size_t size, std::vector<std::uint8_t>& out) {
  const std::size_t written = ZSTD_decompress(out.data(), out.size(), data, size);
  if (ZSTD_isError(written) != 0) {
    return Status::error(std::string("zstd decompression failed: ") + ZSTD_getErrorName(written));
  }
  if (written != out.size()) {
    return Status::error("zstd chunk decompressed to " + std::to_string(written) + " bytes, header says " +
                         std::to_string(out.size()));
  }
  return Status::ok();
}

Status decompress_lz4(const std::uint8_t* data, std::size_t size, std::vector<std::uint8_t>& out) {
  LZ4F_dctx* context = nullptr;
  if (LZ4F_isError(LZ4F_createDecompressionContext(&context, LZ4F_VERSION)) != 0) {
    return Status::error("cannot create an lz4 decompression context");
  }
  std::size_t in_position = 0;
  std::size_t out_position = 0;
  std::size_t hint = 1;
  while (hint != 0 && in_position < size) {
    std::size_t out_room = out.size() - out_position;
    std::size_t in_room = size - in_position;
    hint = LZ4F_decompress(context, out.data() + out_position, &out_room, data + in_position, &in_room, nullptr);
    if (LZ4F_isError(hint) != 0) {
      LZ4F_freeDecompressionContext(context);
      return Status::error(std::string("lz4 decompression failed: ") + LZ4F_getErrorName(hint));
    }
    if (out_room == 0 && in_room == 0) {
      break;  // no progress: output full or input exhausted mid-frame
    }
    in_position += in_room;
    out_position += out_room;
  }
  LZ4F_freeDecompressionContext(context);
  if (hint != 0 || out_position != out.size()) {
    return Status::error("lz4 chunk decompressed to " + std::to_string(out_position) + " bytes (frame " +
                         (hint == 0 ? "complete" : "incomplete") + "), header says " + std::to_string(out.size()));
  }
  return Status::ok();
}

// Largest output per input byte: an lz4 match grows by 255 bytes per length byte; a zstd RLE block
// (3-byte header, 1 byte) expands to 128 KiB.
constexpr std::uint64_t kLz4MaxRatio = 255;
constexpr std::uint64_t kZstdMaxRatio = 32768;

Status check_uncompressed_size(const std::string& compression, const std::uint8_t* data, std::size_t size,
                               std::uint64_t uncompressed_size) {
  const std::string header_says = ", header says " + std::to_string(uncompressed_size);
  if (uncompressed_size > kMaxUncompressedChunkBytes) {
    return Status::error("chunk of " + std::to_string(uncompressed_size) + " bytes uncompressed exceeds the limit of " +
                         std::to_string(kMaxUncompressedChunkBytes));
  }
  if (compression.empty()) {
    if (size != uncompressed_size) {
      return Status::error("uncompressed chunk holds " + std::to_string(size) + " bytes" + header_says);
    }
  } else if (compression == "zstd") {
    const unsigned long long content = ZSTD_getFrameContentSize(data, size);
    if (content == ZSTD_CONTENTSIZE_ERROR) return Status::error("zstd chunk does not start with a zstd frame");
    if (content != ZSTD_CONTENTSIZE_UNKNOWN && content != uncompressed_size) {
      return Status::error("zstd frame holds " + std::to_string(content) + " bytes" + header_says);
    }
    if (uncompressed_size / kZstdMaxRatio > size) {
      return Status::error("zstd chunk of " + std::to_string(size) + " bytes cannot hold" + header_says);
    }
  } else if (compression == "lz4") {
    if (uncompressed_size / kLz4MaxRatio > size) {
      return Status::error("lz4 chunk of " + std::to_string(size) + " bytes cannot hold" + header_says);
    }
  } else {
    return Status::error("unsupported chunk compression '" + compression + "'");
  }
  return Status::ok();
}

}  // namespace

const char* compression_name(Compression compression) {
  switch (compression) {
    case Compression::kLz4: return "lz4";
    case Compression::kZstd: return "zstd";
    case Compression::kNone: break;
  }
  return "";
}

Result<Compression> compression_from_string(const std::string& name) {
  if (name.empty() || name == "none") {
    return Compression::kNone;
  }
  if (name == "lz4") {
    return Compression::kLz4;
  }
  if (name == "zstd") {
    return Compression::kZstd;
  }
  return Status::error("unknown MCAP chunk compression '" + name + "' (expected none, lz4 or zstd)");
}

ChunkCompressor::ChunkCompressor(Compression compression, int zstd_level)
    : compression_(compression), zstd_level_(zstd_level) {
  if (compression_ == Compression::kZstd) {
    zstd_context_ = ZSTD_createCCtx();
  }
}

ChunkCompressor::~ChunkCompressor() { ZSTD_freeCCtx(static_cast<ZSTD_CCtx*>(zstd_context_)); }

Status ChunkCompressor::compress(const std::uint8_t* data, std::size_t size) {
  switch (compression_) {
    case Compression::kNone: output_.assign(data, data + size); return Status::ok();
    case Compression::kZstd: {
      output_.resize(ZSTD_compressBound(size));
      const std::size_t written = ZSTD_compressCCtx(static_cast<ZSTD_CCtx*>(zstd_context_), output_.data(),
                                                    output_.size(), data, size, zstd_level_);
      if (ZSTD_isError(written) != 0) {
        return Status::error(std::string("zstd compression failed: ") + ZSTD_getErrorName(written));
      }
      output_.resize(written);
      return Status::ok();
    }
    case Compression::kLz4: {
      LZ4F_preferences_t preferences;
      std::memset(&preferences, 0, sizeof(preferences));
      preferences.frameInfo.contentSize = size;  // lets readers size their buffer up front
      output_.resize(LZ4F_compressFrameBound(size, &preferences));
      const std::size_t written = LZ4F_compressFrame(output_.data(), output_.size(), data, size, &preferences);
      if (LZ4F_isError(written) != 0) {
        return Status::error(std::string("lz4 compression failed: ") + LZ4F_getErrorName(written));
      }
      output_.resize(written);
      return Status::ok();
    }
  }
  return Status::error("unknown compression");
}

Status decompress_chunk(const std::string& compression, const std::uint8_t* data, std::size_t size,
                        std::uint64_t uncompressed_size, std::vector<std::uint8_t>& out) {
  // The header's size comes from the file: check it against what the bytes can hold before
  // allocating it (a flipped bit must not become a request for terabytes).
  Status plausible = check_uncompressed_size(compression, data, size, uncompressed_size);
  if (!plausible) {
    out.clear();
    return plausible;
  }
  out.resize(static_cast<std::size_t>(uncompressed_size));
  if (compression.empty()) {
    if (size > 0) {
      std::memcpy(out.data(), data, size);
    }
    return Status::ok();
  }
  if (compression == "zstd") {
    return decompress_zstd(data, size, out);
  }
  if (compression == "lz4") {
    return decompress_lz4(data, size, out);
  }
  return Status::error("unsupported chunk compression '" + compression + "'");
}

}  // namespace walk_record::mcap
