#include <gtest/gtest.h>

#include <tuple>

#include "test_files.hpp"
#include "walk_record/mcap_reader.hpp"
#include "walk_record/mcap_writer.hpp"

namespace walk_record::mcap {
namespace {

using test::TestMessage;

struct RoundTripCase {
  Compression compression;
  std::size_t chunk_target_bytes;
};

class RoundTrip : public ::testing::TestWithParam<RoundTripCase> {};

TEST_P(RoundTrip, ReadsBackEveryMessageSchemaAndChannel) {
  const RoundTripCase param = GetParam();
  WriterOptions options;
  options.compression = param.compression;
  options.chunk_target_bytes = param.chunk_target_bytes;
  McapWriter writer(options);
  const std::string path = test::temp_path("round_trip.mcap");
  const std::vector<TestMessage> written = test::write_recording(writer, path, 1500);
  EXPECT_TRUE(test::file_exists(McapWriter::temporary_path(path)));
  ASSERT_TRUE(writer.close().is_ok());
  EXPECT_TRUE(test::file_exists(path));
  EXPECT_FALSE(test::file_exists(McapWriter::temporary_path(path)));

  McapReader reader;
  const Status opened = reader.open(path);
  ASSERT_TRUE(opened.is_ok()) << opened.message();
  EXPECT_EQ(reader.header().profile, "");
  EXPECT_EQ(reader.header().library, "walk_record");
  ASSERT_EQ(reader.schemas().size(), static_cast<std::size_t>(test::kRecordingSchemas));
  EXPECT_EQ(reader.schemas().at(1).name, "walk::Sensors");
  EXPECT_EQ(reader.schemas().at(1).encoding, "omgidl");
  ASSERT_EQ(reader.channels().size(), static_cast<std::size_t>(test::kRecordingChannels));
  for (const auto& [id, channel] : reader.channels()) {
    EXPECT_EQ(channel.topic, test::kRecordingTopics[id - 1]);
    EXPECT_EQ(channel.message_encoding, "cdr");
    EXPECT_EQ(channel.metadata.at("index"), std::to_string(id - 1));
    EXPECT_NE(reader.schema_of(channel), nullptr);
  }

  ASSERT_TRUE(reader.has_statistics());
  const StatisticsRecord& statistics = reader.statistics();
  EXPECT_EQ(statistics.message_count, written.size());
  EXPECT_EQ(statistics.schema_count, test::kRecordingSchemas);
  EXPECT_EQ(statistics.channel_count, static_cast<std::uint32_t>(test::kRecordingChannels));
  EXPECT_EQ(statistics.chunk_count, reader.chunk_indexes().size());
  EXPECT_EQ(statistics.channel_message_counts.at(1), 500u);
  EXPECT_EQ(statistics.channel_message_counts.at(3), 500u);
  const std::vector<TestMessage> expected = test::in_log_time_order(written);
  EXPECT_EQ(statistics.message_start_time_ns, expected.front().log_time_ns);
  EXPECT_EQ(statistics.message_end_time_ns, expected.back().log_time_ns);
  // Schema, Channel, Statistics and Chunk Index groups each get a Summary Offset.
  EXPECT_EQ(reader.summary_offsets().size(), 4u);
  for (const ChunkIndexRecord& index : reader.chunk_indexes()) {
    EXPECT_EQ(index.compression, compression_name(param.compression));
    EXPECT_EQ(index.message_index_offsets.size(), static_cast<std::size_t>(test::kRecordingChannels));
  }
  if (param.chunk_target_bytes < 8192) {
    EXPECT_GT(reader.chunk_indexes().size(), 20u);  // 1500 messages of ~220 bytes in 4 KiB chunks
  } else {
    EXPECT_EQ(reader.chunk_indexes().size(), 1u);
  }

  const Status verified = reader.verify();
  EXPECT_TRUE(verified.is_ok()) << verified.message();
  const std::vector<TestMessage> read = test::read_all(reader);
  ASSERT_EQ(read.size(), expected.size());
  for (std::size_t i = 0; i < read.size(); ++i) {
    ASSERT_EQ(read[i], expected[i]) << "message " << i;
  }
}

INSTANTIATE_TEST_SUITE_P(
    AllCompressions, RoundTrip,
    ::testing::Values(RoundTripCase{Compression::kNone, 4096}, RoundTripCase{Compression::kLz4, 4096},
                      RoundTripCase{Compression::kZstd, 4096}, RoundTripCase{Compression::kNone, 1 << 20},
                      RoundTripCase{Compression::kLz4, 1 << 20}, RoundTripCase{Compression::kZstd, 1 << 20}),
    [](const ::testing::TestParamInfo<RoundTripCase>& info) {
      const char* name = info.param.compression == Compression::kNone  ? "none"
                         : info.param.compression == Compression::kLz4 ? "lz4"
                                                                       : "zstd";
      return std::string(name) + (info.param.chunk_target_bytes < 8192 ? "_small_chunks" : "_one_chunk");
    });

TEST(McapWriter, EmptyRecordingIsAValidFile) {
  const std::string path = test::temp_path("empty.mcap");
  McapWriter writer;
  ASSERT_TRUE(writer.open(path).is_ok());
  ASSERT_TRUE(writer.close().is_ok());
  McapReader reader;
  ASSERT_TRUE(reader.open(path).is_ok());
  EXPECT_TRUE(reader.verify().is_ok());
  EXPECT_EQ(reader.statistics().message_count, 0u);
  EXPECT_TRUE(reader.chunk_indexes().empty());
  EXPECT_TRUE(test::read_all(reader).empty());
}

TEST(McapWriter, MessageLargerThanTheChunkTargetGetsItsOwnChunk) {
  WriterOptions options;
  options.chunk_target_bytes = 1024;
  McapWriter writer(options);
  const std::string path = test::temp_path("large.mcap");
  ASSERT_TRUE(writer.open(path).is_ok());
  const auto channel = writer.add_channel(0, "/blob", "cdr");
  ASSERT_TRUE(channel.is_ok());
  const std::vector<std::uint8_t> blob(100'000, 0xAB);
  ASSERT_TRUE(writer.write(channel.value(), 0, 10, 10, blob.data(), blob.size()).is_ok());
  ASSERT_TRUE(writer.write(channel.value(), 1, 20, 20, blob.data(), 3).is_ok());
  ASSERT_TRUE(writer.close().is_ok());
  McapReader reader;
  ASSERT_TRUE(reader.open(path).is_ok());
  EXPECT_EQ(reader.chunk_indexes().size(), 2u);
  const std::vector<TestMessage> read = test::read_all(reader);
  ASSERT_EQ(read.size(), 2u);
  EXPECT_EQ(read[0].data, blob);
  EXPECT_EQ(read[1].data.size(), 3u);
}

TEST(McapWriter, RejectsBadUseWithMessages) {
  WriterOptions tiny;
  tiny.chunk_target_bytes = 10;
  McapWriter bad_options(tiny);
  const Status refused = bad_options.open(test::temp_path("tiny.mcap"));
  EXPECT_FALSE(refused.is_ok());
  EXPECT_NE(refused.message().find("chunk_target_bytes"), std::string::npos);

  McapWriter writer;
  const std::uint8_t byte = 1;
  EXPECT_FALSE(writer.write(1, 0, 0, 0, &byte, 1).is_ok());  // not open
  ASSERT_TRUE(writer.open(test::temp_path("bad_use.mcap")).is_ok());
  const Status unknown_channel = writer.write(7, 0, 0, 0, &byte, 1);
  EXPECT_FALSE(unknown_channel.is_ok());
  EXPECT_NE(unknown_channel.message().find("unknown channel id 7"), std::string::npos);
  const auto unknown_schema = writer.add_channel(9, "/x", "cdr");
  EXPECT_FALSE(unknown_schema.is_ok());
  EXPECT_NE(unknown_schema.status().message().find("unknown schema id 9"), std::string::npos);
  EXPECT_TRUE(writer.close().is_ok());
  EXPECT_FALSE(writer.close().is_ok());  // already closed
}

TEST(McapReader, RefusesAFileWithoutSummaryAndPointsToRecover) {
  McapWriter writer;
  const std::string path = test::temp_path("unfinished.mcap");
  test::write_recording(writer, path, 30);
  McapReader reader;
  const Status opened = reader.open(McapWriter::temporary_path(path));  // writer still open
  EXPECT_FALSE(opened.is_ok());
  EXPECT_NE(opened.message().find("recover()"), std::string::npos);
}

}  // namespace
}  // namespace walk_record::mcap
