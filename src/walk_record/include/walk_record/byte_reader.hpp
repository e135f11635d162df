#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace walk_record::mcap {

/// Reads little-endian MCAP primitives from a bounded buffer. A read past the end sets a sticky
/// failure flag and returns zero/empty instead of touching memory outside the buffer, so a parser
/// reads all fields and checks ok() once at the end.
class ByteReader {
 public:
  ByteReader(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}

  std::uint8_t u8() { return static_cast<std::uint8_t>(read_le(1)); }
  std::uint16_t u16() { return static_cast<std::uint16_t>(read_le(2)); }
  std::uint32_t u32() { return static_cast<std::uint32_t>(read_le(4)); }
  std::uint64_t u64() { return read_le(8); }
  /// uint32 length-prefixed string.
  std::string string();
  /// uint32 length-prefixed bytes.
  std::vector<std::uint8_t> u32_bytes();
  /// Skips `size` bytes and returns where they start (nullptr on underflow).
  const std::uint8_t* take(std::size_t size);
  /// A reader over the next `size` bytes, which this reader then skips.
  ByteReader sub_reader(std::size_t size);

  bool ok() const { return ok_; }
  std::size_t remaining() const { return size_ - position_; }
  std::size_t position() const { return position_; }

 private:
  std::uint64_t read_le(int byte_count);

  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t position_ = 0;
  bool ok_ = true;
};

}  // namespace walk_record::mcap
