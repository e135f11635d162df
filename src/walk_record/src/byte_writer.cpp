#include "walk_record/byte_writer.hpp"

#include <cstring>

namespace walk_record::mcap {

void ByteWriter::append_le(std::uint64_t value, int byte_count) {
  for (int i = 0; i < byte_count; ++i) {
    bytes_.push_back(static_cast<std::uint8_t>(value >> (8 * i)));
  }
}

void ByteWriter::raw(const void* data, std::size_t size) {
  if (size == 0) {
    return;
  }
  const auto* p = static_cast<const std::uint8_t*>(data);
  bytes_.insert(bytes_.end(), p, p + size);
}

void ByteWriter::string(const std::string& value) {
  u32(static_cast<std::uint32_t>(value.size()));
  raw(value.data(), value.size());
}

std::size_t ByteWriter::begin_record(Opcode opcode) {
  const std::size_t start = bytes_.size();
  u8(static_cast<std::uint8_t>(opcode));
  u64(0);
  return start;
}

void ByteWriter::end_record(std::size_t record_start) {
  patch_u64(record_start + 1, bytes_.size() - record_start - kRecordPrefixBytes);
}

std::size_t ByteWriter::begin_u32_length() {
  const std::size_t position = bytes_.size();
  u32(0);
  return position;
}

void ByteWriter::end_u32_length(std::size_t length_position) {
  patch_u32(length_position, static_cast<std::uint32_t>(bytes_.size() - length_position - 4));
}

void ByteWriter::patch_u64(std::size_t position, std::uint64_t value) {
  for (int i = 0; i < 8; ++i) {
    bytes_[position + i] = static_cast<std::uint8_t>(value >> (8 * i));
  }
}

void ByteWriter::patch_u32(std::size_t position, std::uint32_t value) {
  for (int i = 0; i < 4; ++i) {
    bytes_[position + i] = static_cast<std::uint8_t>(value >> (8 * i));
  }
}

}  // namespace walk_record::mcap
