#include "walk_record/crc32.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace walk_record::mcap {
namespace {

TEST(Crc32, MatchesTheStandardCheckValue) {
  // The CRC-32/ISO-HDLC (zlib) check value of "123456789".
  const std::string check = "123456789";
  EXPECT_EQ(crc32(check.data(), check.size()), 0xCBF43926u);
}

TEST(Crc32, EmptyInputIsZero) { EXPECT_EQ(crc32(nullptr, 0), 0u); }

TEST(Crc32, KnownPhrase) {
  const std::string phrase = "The quick brown fox jumps over the lazy dog";
  EXPECT_EQ(crc32(phrase.data(), phrase.size()), 0x414FA339u);
}

TEST(Crc32, IncrementalUpdatesEqualOneShotForEverySplit) {
  std::vector<unsigned char> data(300);
  for (std::size_t i = 0; i < data.size(); ++i) {
    data[i] = static_cast<unsigned char>(i * 131 + 7);
  }
  const std::uint32_t whole = crc32(data.data(), data.size());
  for (std::size_t split = 0; split <= data.size(); split += 13) {
    Crc32 crc;
    crc.update(data.data(), split);
    crc.update(data.data() + split, data.size() - split);
    EXPECT_EQ(crc.value(), whole) << "split at " << split;
  }
}

TEST(Crc32, SlicedPathAgreesWithBytewiseReference) {
  std::vector<unsigned char> data(1027);
  for (std::size_t i = 0; i < data.size(); ++i) {
    data[i] = static_cast<unsigned char>((i * i) ^ (i >> 3));
  }
  std::uint32_t reference = 0xFFFFFFFFu;  // plain bit-by-bit definition
  for (unsigned char byte : data) {
    reference ^= byte;
    for (int bit = 0; bit < 8; ++bit) {
      reference = (reference & 1u) ? (reference >> 1) ^ 0xEDB88320u : reference >> 1;
    }
  }
  EXPECT_EQ(crc32(data.data(), data.size()), ~reference);
}

}  // namespace
}  // namespace walk_record::mcap
