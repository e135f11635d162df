#include "walk_record/recover.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "test_files.hpp"
#include "walk_record/chunk_decoder.hpp"
#include "walk_record/mcap_reader.hpp"
#include "walk_record/mcap_writer.hpp"
#include "walk_record/record_codec.hpp"

namespace walk_record::mcap {
namespace {

using test::TestMessage;

TestMessage copy_of(const MessageView& view) {
  return {view.channel_id, view.sequence, view.log_time_ns, view.publish_time_ns,
          std::vector<std::uint8_t>(view.data, view.data + view.size)};
}

struct IntactRecording {
  std::vector<std::uint8_t> bytes;
  std::vector<ChunkIndexRecord> chunks;
  std::vector<std::vector<TestMessage>> messages_by_chunk;
  std::uint64_t header_end = 0;
};

IntactRecording make_recording(Compression compression) {
  WriterOptions options;
  options.compression = compression;
  options.chunk_target_bytes = 4096;
  McapWriter writer(options);
  const std::string path = test::temp_path("intact.mcap");
  test::write_recording(writer, path, 450);
  EXPECT_TRUE(writer.close().is_ok());
  IntactRecording recording;
  recording.bytes = test::read_file(path);
  McapReader reader;
  EXPECT_TRUE(reader.open(path).is_ok());
  recording.chunks = reader.chunk_indexes();
  for (std::size_t i = 0; i < recording.chunks.size(); ++i) {
    recording.messages_by_chunk.emplace_back();
    EXPECT_TRUE(reader
                    .for_each_message_in_chunk(
                        i, [&](const MessageView& m) { recording.messages_by_chunk.back().push_back(copy_of(m)); })
                    .is_ok());
  }
  // magic (8) + Header prefix (9) + profile "" (4) + library "walk_record" (4 + 11)
  recording.header_end = 8 + 9 + 4 + 4 + reader.header().library.size();
  return recording;
}

/// Offsets to cut at: a regular sweep plus the bytes around every chunk's start and end.
std::set<std::uint64_t> cut_offsets(const IntactRecording& recording) {
  std::set<std::uint64_t> offsets;
  const std::uint64_t size = recording.bytes.size();
  for (std::uint64_t offset = 0; offset <= size; offset += 173) offsets.insert(offset);
  for (const ChunkIndexRecord& chunk : recording.chunks) {
    const std::uint64_t end = chunk.chunk_start_offset + chunk.chunk_length;
    for (std::uint64_t at : {chunk.chunk_start_offset, chunk.chunk_start_offset + 1, chunk.chunk_start_offset + 9,
                             end - 1, end, end + 1, end + chunk.message_index_length}) {
      offsets.insert(at);
    }
  }
  for (std::uint64_t at : {recording.header_end - 1, recording.header_end, size - 1, size}) {
    offsets.insert(at);
  }
  return offsets;
}

class TruncatedRecording : public ::testing::TestWithParam<Compression> {};

TEST_P(TruncatedRecording, RecoversEveryMessageOfEveryCompleteChunkAtAnyCut) {
  const IntactRecording recording = make_recording(GetParam());
  ASSERT_GE(recording.chunks.size(), 8u);
  const std::string cut = test::temp_path("cut.mcap");
  const std::string out = test::temp_path("recovered.mcap");
  std::size_t cuts_checked = 0;
  for (std::uint64_t offset : cut_offsets(recording)) {
    if (offset > recording.bytes.size()) continue;
    SCOPED_TRACE("cut at byte " + std::to_string(offset) + " of " + std::to_string(recording.bytes.size()));
    test::write_file(cut, recording.bytes.data(), static_cast<std::size_t>(offset));
    const Result<RecoveryReport> report = recover(cut, out);
    if (offset < recording.header_end) {
      EXPECT_FALSE(report.is_ok());  // no complete Header: nothing to recover
      continue;
    }
    ASSERT_TRUE(report.is_ok()) << report.status().message();

    std::vector<TestMessage> expected;
    std::size_t complete_chunks = 0;
    for (std::size_t i = 0; i < recording.chunks.size(); ++i) {
      const ChunkIndexRecord& chunk = recording.chunks[i];
      if (chunk.chunk_start_offset + chunk.chunk_length <= offset) {
        ++complete_chunks;
        expected.insert(expected.end(), recording.messages_by_chunk[i].begin(), recording.messages_by_chunk[i].end());
      }
    }
    expected = test::in_log_time_order(expected);
    EXPECT_EQ(report.value().chunks_recovered, complete_chunks);
    EXPECT_EQ(report.value().chunks_dropped, 0u);
    EXPECT_EQ(report.value().messages_recovered, expected.size());
    EXPECT_EQ(report.value().bytes_scanned + report.value().bytes_discarded, offset);

    McapReader reader;
    const Status opened = reader.open(out);
    ASSERT_TRUE(opened.is_ok()) << opened.message();
    const Status verified = reader.verify();
    ASSERT_TRUE(verified.is_ok()) << verified.message();
    EXPECT_EQ(reader.statistics().message_count, expected.size());
    EXPECT_EQ(reader.chunk_indexes().size(), complete_chunks);
    const std::vector<TestMessage> read = test::read_all(reader);
    ASSERT_EQ(read.size(), expected.size());
    EXPECT_TRUE(std::equal(read.begin(), read.end(), expected.begin()));
    if (complete_chunks > 0) {
      // Schemas and channels are written before the first chunk, so all of them survive.
      EXPECT_EQ(reader.channels().size(), static_cast<std::size_t>(test::kRecordingChannels));
      EXPECT_EQ(reader.schemas().size(), static_cast<std::size_t>(test::kRecordingSchemas));
    }
    ++cuts_checked;
  }
  EXPECT_GT(cuts_checked, 100u);
}

INSTANTIATE_TEST_SUITE_P(
    AllCompressions, TruncatedRecording, ::testing::Values(Compression::kNone, Compression::kLz4, Compression::kZstd),
    [](const ::testing::TestParamInfo<Compression>& info) {
      return std::string(info.param == Compression::kNone ? "none" : info.param == Compression::kLz4 ? "lz4" : "zstd");
    });

TEST(Recover, FileOfAWriterThatNeverClosedKeepsEveryFlushedChunk) {
  WriterOptions options;
  options.chunk_target_bytes = 2048;
  McapWriter writer(options);
  const std::string path = test::temp_path("crashed.mcap");
  const std::vector<TestMessage> written = test::write_recording(writer, path, 200);
  // What is on disk now is what a crash would leave: the .tmp file, no summary.
  const std::vector<std::uint8_t> on_disk = test::read_file(McapWriter::temporary_path(path));
  const std::uint64_t flushed = writer.statistics().message_count;
  ASSERT_GT(flushed, 0u);
  ASSERT_LT(flushed, written.size());  // the open chunk is what a crash loses
  const std::string snapshot = test::temp_path("snapshot.mcap");
  test::write_file(snapshot, on_disk.data(), on_disk.size());

  const std::string out = test::temp_path("recovered.mcap");
  const Result<RecoveryReport> report = recover(snapshot, out);
  ASSERT_TRUE(report.is_ok()) << report.status().message();
  EXPECT_FALSE(report.value().reached_data_end);
  EXPECT_EQ(report.value().bytes_discarded, 0u);  // chunks are written whole
  McapReader reader;
  ASSERT_TRUE(reader.open(out).is_ok());
  EXPECT_TRUE(reader.verify().is_ok());
  const std::vector<TestMessage> read = test::read_all(reader);
  const std::vector<TestMessage> expected =
      test::in_log_time_order(std::vector<TestMessage>(written.begin(), written.begin() + static_cast<long>(flushed)));
  ASSERT_EQ(read.size(), expected.size());
  EXPECT_TRUE(std::equal(read.begin(), read.end(), expected.begin()));
}

// The recorder attaches the URDF; a recovered crash file must still carry it (Foxglove draws the robot
// from it). A file cut in its summary keeps it.
TEST(Recover, CarriesTheAttachmentsOver) {
  WriterOptions options;
  options.chunk_target_bytes = 2048;
  McapWriter writer(options);
  const std::string path = test::temp_path("with_attachment.mcap");
  AttachmentRecord urdf{11, 12, "surena_v.urdf", "application/xml", {'<', 'r', 'o', 'b', 'o', 't', '/', '>'}};
  test::write_recording(writer, path, 20);
  ASSERT_TRUE(writer.add_attachment(urdf).is_ok());
  ASSERT_TRUE(writer.close().is_ok());
  std::vector<std::uint8_t> bytes = test::read_file(path);
  const std::string cut = test::temp_path("attachment_cut.mcap");
  test::write_file(cut, bytes.data(), bytes.size() - 40);  // into the summary: no footer

  const std::string out = test::temp_path("attachment_recovered.mcap");
  const Result<RecoveryReport> report = recover(cut, out);
  ASSERT_TRUE(report.is_ok()) << report.status().message();
  EXPECT_EQ(report.value().attachments_recovered, 1u);
  McapReader reader;
  ASSERT_TRUE(reader.open(out).is_ok());
  EXPECT_TRUE(reader.verify().is_ok());
  const std::vector<std::uint8_t> recovered = test::read_file(out);
  std::vector<AttachmentRecord> found;
  const Status walked = for_each_record(recovered.data() + 8, recovered.size() - 16,  // between the magics
                                        [&](Opcode opcode, ByteReader content, std::size_t) {
                                          AttachmentRecord a;
                                          if (opcode == Opcode::kAttachment && decode_attachment(content, a))
                                            found.push_back(a);
                                          return Status::ok();
                                        });
  ASSERT_TRUE(walked.is_ok()) << walked.message();
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].name, "surena_v.urdf");
  EXPECT_EQ(found[0].media_type, "application/xml");
  EXPECT_EQ(found[0].data, urdf.data);
  EXPECT_EQ(found[0].log_time_ns, 11u);
}

TEST(Recover, ACorruptAttachmentIsSkippedNotCopied) {
  ByteWriter out;
  encode_attachment(out, AttachmentRecord{1, 2, "a.urdf", "application/xml", {1, 2, 3}});
  std::vector<std::uint8_t> record(out.data(), out.data() + out.size());
  AttachmentRecord a;
  EXPECT_TRUE(decode_attachment(ByteReader(record.data() + 9, record.size() - 9), a));
  record[9 + 8 + 8 + 4 + 1] ^= 0x20;  // a bit of the name: the crc no longer matches
  EXPECT_FALSE(decode_attachment(ByteReader(record.data() + 9, record.size() - 9), a));
  EXPECT_FALSE(decode_attachment(ByteReader(record.data() + 9, record.size() - 13), a));  // cut short
}

TEST(Recover, RefusesWhatIsNotMcap) {
  const std::string junk = test::temp_path("junk.mcap");
  const std::string text = "this is not an MCAP file at all, just text";
  test::write_file(junk, reinterpret_cast<const std::uint8_t*>(text.data()), text.size());
  const Result<RecoveryReport> report = recover(junk, test::temp_path("out.mcap"));
  EXPECT_FALSE(report.is_ok());
  EXPECT_NE(report.status().message().find("magic"), std::string::npos);
  EXPECT_FALSE(recover(junk, junk).is_ok());
}

}  // namespace
}  // namespace walk_record::mcap
