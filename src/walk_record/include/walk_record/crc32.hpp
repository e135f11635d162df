#pragma once

#include <cstddef>
#include <cstdint>

namespace walk_record::mcap {

/// CRC-32 with the IEEE 802.3 / zlib polynomial (reflected 0xEDB88320, initial value and final
/// xor 0xFFFFFFFF), as MCAP requires for chunk, data-section and summary checksums.
/// Table-driven, 8 bytes per step ("slicing by 8"), so checksumming a 1 MiB chunk stays well under
/// a millisecond.
class Crc32 {
 public:
  void update(const void* data, std::size_t size);
  /// The CRC of everything passed to update() so far (does not reset).
  std::uint32_t value() const { return ~state_; }
  void reset() { state_ = 0xFFFFFFFFu; }

 private:
  std::uint32_t state_ = 0xFFFFFFFFu;
};

/// One-shot CRC-32 of a buffer.
std::uint32_t crc32(const void* data, std::size_t size);

}  // namespace walk_record::mcap
