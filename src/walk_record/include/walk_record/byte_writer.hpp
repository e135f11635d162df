#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "walk_record/records.hpp"

namespace walk_record::mcap {

/// Appends little-endian MCAP primitives to a growable buffer. Clearing keeps the capacity, so a
/// writer that reuses one ByteWriter stops allocating once its buffer has reached working size.
class ByteWriter {
 public:
  void u8(std::uint8_t value) { bytes_.push_back(value); }
  void u16(std::uint16_t value) { append_le(value, 2); }
  void u32(std::uint32_t value) { append_le(value, 4); }
  void u64(std::uint64_t value) { append_le(value, 8); }
  void raw(const void* data, std::size_t size);
  /// uint32 byte length, then the bytes.
  void string(const std::string& value);

  /// Writes the opcode and a placeholder length; end_record() patches the length in.
  std::size_t begin_record(Opcode opcode);
  void end_record(std::size_t record_start);

  /// Writes a placeholder uint32 length for an Array or Map; end_u32_length() patches it.
  std::size_t begin_u32_length();
  void end_u32_length(std::size_t length_position);

  void patch_u64(std::size_t position, std::uint64_t value);
  void patch_u32(std::size_t position, std::uint32_t value);

  const std::vector<std::uint8_t>& bytes() const { return bytes_; }
  const std::uint8_t* data() const { return bytes_.data(); }
  std::size_t size() const { return bytes_.size(); }
  void clear() { bytes_.clear(); }
  void reserve(std::size_t capacity) { bytes_.reserve(capacity); }

 private:
  void append_le(std::uint64_t value, int byte_count);

  std::vector<std::uint8_t> bytes_;
};

}  // namespace walk_record::mcap
