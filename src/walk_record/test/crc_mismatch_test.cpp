#include <gtest/gtest.h>

#include "test_files.hpp"
#include "walk_record/mcap_reader.hpp"
#include "walk_record/mcap_writer.hpp"
#include "walk_record/recover.hpp"

namespace walk_record::mcap {
namespace {

// Chunk record layout: prefix (9), start (8), end (8), uncompressed size (8), crc (4),
// compression string (4 + n), records length (8), then the records.
std::uint64_t records_start(const ChunkIndexRecord& index) {
  return index.chunk_start_offset + 9 + 8 + 8 + 8 + 4 + 4 + index.compression.size() + 8;
}

class CorruptedFile : public ::testing::Test {
 protected:
  void write(Compression compression) {
    WriterOptions options;
    options.compression = compression;
    options.chunk_target_bytes = 4096;
    McapWriter writer(options);
    path_ = test::temp_path("intact.mcap");
    test::write_recording(writer, path_, 300);
    ASSERT_TRUE(writer.close().is_ok());
    ASSERT_TRUE(intact_.open(path_).is_ok());
    ASSERT_GE(intact_.chunk_indexes().size(), 3u);
    bytes_ = test::read_file(path_);
  }

  /// A copy of the file with one byte inverted.
  std::string corrupt_at(std::uint64_t offset) {
    std::vector<std::uint8_t> copy = bytes_;
    copy.at(offset) ^= 0xFF;
    std::string corrupted = test::temp_path("corrupted.mcap");
    test::write_file(corrupted, copy.data(), copy.size());
    return corrupted;
  }

  std::string path_;
  McapReader intact_;
  std::vector<std::uint8_t> bytes_;
};

TEST_F(CorruptedFile, FlippedByteInUncompressedChunkIsAChunkCrcMismatch) {
  write(Compression::kNone);
  const ChunkIndexRecord& second = intact_.chunk_indexes()[1];
  const std::string corrupted = corrupt_at(records_start(second) + 40);  // inside a payload

  McapReader reader;
  ASSERT_TRUE(reader.open(corrupted).is_ok());  // the summary is intact
  std::vector<std::uint8_t> records;
  EXPECT_TRUE(reader.read_chunk(0, records).is_ok());
  const Status second_chunk = reader.read_chunk(1, records);
  EXPECT_FALSE(second_chunk.is_ok());
  EXPECT_NE(second_chunk.message().find("chunk CRC mismatch"), std::string::npos) << second_chunk.message();

  MessageCursor cursor = reader.messages();
  MessageView message;
  std::size_t delivered = 0;
  while (cursor.next(message)) ++delivered;
  EXPECT_FALSE(cursor.status().is_ok());
  EXPECT_NE(cursor.status().message().find("chunk 1"), std::string::npos);
  EXPECT_LT(delivered, 300u);
  EXPECT_FALSE(reader.verify().is_ok());
}

TEST_F(CorruptedFile, FlippedByteInCompressedChunkIsDetected) {
  for (Compression compression : {Compression::kLz4, Compression::kZstd}) {
    write(compression);
    const ChunkIndexRecord& first = intact_.chunk_indexes()[0];
    const std::string corrupted = corrupt_at(records_start(first) + first.compressed_size / 2);
    McapReader reader;
    ASSERT_TRUE(reader.open(corrupted).is_ok());
    std::vector<std::uint8_t> records;
    // Either the decompressor notices, or the CRC of what came out does.
    EXPECT_FALSE(reader.read_chunk(0, records).is_ok()) << compression_name(compression);
    EXPECT_TRUE(reader.read_chunk(1, records).is_ok()) << compression_name(compression);
  }
}

TEST_F(CorruptedFile, FlippedByteInSummaryIsASummaryCrcMismatch) {
  write(Compression::kZstd);
  const std::string corrupted = corrupt_at(intact_.footer().summary_start + 12);
  McapReader reader;
  const Status opened = reader.open(corrupted);
  EXPECT_FALSE(opened.is_ok());
  EXPECT_NE(opened.message().find("summary CRC mismatch"), std::string::npos) << opened.message();
}

TEST_F(CorruptedFile, FlippedByteOutsideChunksIsADataSectionCrcMismatch) {
  write(Compression::kZstd);
  // Byte 30 lies in the Header record (magic 8 + prefix 9 + profile length 4 + library text).
  const std::string corrupted = corrupt_at(30);
  McapReader reader;
  ASSERT_TRUE(reader.open(corrupted).is_ok());
  const Status verified = reader.verify();
  EXPECT_FALSE(verified.is_ok());
  EXPECT_NE(verified.message().find("data section CRC mismatch"), std::string::npos) << verified.message();
}

TEST_F(CorruptedFile, RecoverDropsOnlyTheCorruptChunk) {
  write(Compression::kNone);
  std::size_t messages_in_second = 0;
  ASSERT_TRUE(intact_.for_each_message_in_chunk(1, [&](const MessageView&) { ++messages_in_second; }).is_ok());
  const std::string corrupted = corrupt_at(records_start(intact_.chunk_indexes()[1]) + 40);
  const std::string out = test::temp_path("recovered.mcap");
  const Result<RecoveryReport> report = recover(corrupted, out);
  ASSERT_TRUE(report.is_ok()) << report.status().message();
  EXPECT_EQ(report.value().chunks_dropped, 1u);
  EXPECT_EQ(report.value().chunks_recovered, intact_.chunk_indexes().size() - 1);
  EXPECT_EQ(report.value().messages_recovered, 300u - messages_in_second);
  ASSERT_EQ(report.value().problems.size(), 1u);
  EXPECT_NE(report.value().problems[0].find("CRC mismatch"), std::string::npos);
  McapReader reader;
  ASSERT_TRUE(reader.open(out).is_ok());
  EXPECT_TRUE(reader.verify().is_ok());
  EXPECT_EQ(test::read_all(reader).size(), 300u - messages_in_second);
}

// Found by fuzz_mcap_reader: the chunk's uncompressed size was allocated as the file said, so a
// flipped high bit threw std::length_error (or asked for gigabytes) out of read_chunk and recover().
TEST_F(CorruptedFile, ImplausibleUncompressedSizeIsAnErrorNotAnAllocation) {
  for (Compression compression : {Compression::kNone, Compression::kLz4, Compression::kZstd}) {
    write(compression);
    const ChunkIndexRecord& first = intact_.chunk_indexes()[0];
    for (const std::uint64_t byte : {7u, 3u}) {  // size + 2^56 * k, and + 2^24 * k (tens of MiB)
      const std::string corrupted = corrupt_at(first.chunk_start_offset + 9 + 16 + byte);
      McapReader reader;
      ASSERT_TRUE(reader.open(corrupted).is_ok());
      std::vector<std::uint8_t> records;
      const Status status = reader.read_chunk(0, records);
      EXPECT_FALSE(status.is_ok()) << compression_name(compression);
      EXPECT_NE(status.message().find("chunk 0"), std::string::npos) << status.message();
      EXPECT_LT(records.capacity(), std::size_t{1} << 20) << status.message();
      const Result<RecoveryReport> report = recover(corrupted, test::temp_path("recovered.mcap"));
      ASSERT_TRUE(report.is_ok()) << report.status().message();
      EXPECT_EQ(report.value().chunks_dropped, 1u) << compression_name(compression);
    }
  }
}

}  // namespace
}  // namespace walk_record::mcap
