#include "walk_record/byte_reader.hpp"

namespace walk_record::mcap {

std::uint64_t ByteReader::read_le(int byte_count) {
  const std::uint8_t* p = take(static_cast<std::size_t>(byte_count));
  if (p == nullptr) {
    return 0;
  }
  std::uint64_t value = 0;
  for (int i = 0; i < byte_count; ++i) {
    value |= static_cast<std::uint64_t>(p[i]) << (8 * i);
  }
  return value;
}

const std::uint8_t* ByteReader::take(std::size_t size) {
  if (!ok_ || size > remaining()) {
    ok_ = false;
    return nullptr;
  }
  const std::uint8_t* start = data_ + position_;
  position_ += size;
  return start;
}

std::string ByteReader::string() {
  const std::size_t length = u32();
  const std::uint8_t* p = take(length);
  return p == nullptr ? std::string() : std::string(reinterpret_cast<const char*>(p), length);
}

std::vector<std::uint8_t> ByteReader::u32_bytes() {
  const std::size_t length = u32();
  const std::uint8_t* p = take(length);
  return p == nullptr ? std::vector<std::uint8_t>() : std::vector<std::uint8_t>(p, p + length);
}

ByteReader ByteReader::sub_reader(std::size_t size) {
  const std::uint8_t* p = take(size);
  ByteReader sub(p, p == nullptr ? 0 : size);
  sub.ok_ = p != nullptr;
  return sub;
}

}  // namespace walk_record::mcap
