// Output names and the recovery of recordings a killed recorder left behind.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "node_test_support.hpp"
#include "walk_record/mcap_reader.hpp"
#include "walk_record/mcap_writer.hpp"
#include "walk_record/node/recording_files.hpp"

using namespace walk_record::node;
namespace fs = std::filesystem;
namespace mcap = walk_record::mcap;

namespace {

// A recording cut off as by SIGKILL: complete chunks on disk, no summary. Returns its messages on disk.
std::uint64_t write_unfinished(const std::string& tmp_path) {
  const std::string scratch = tmp_path + ".scratch.mcap";
  mcap::WriterOptions options;
  options.chunk_target_bytes = 1024;
  mcap::McapWriter writer(options);
  EXPECT_TRUE(writer.open(scratch).is_ok());
  const auto schema = writer.add_schema("walk::msg::Reply", "omgidl", "module walk { };");
  const auto channel = writer.add_channel(schema.value(), "walk/node/reply", "cdr");
  std::vector<std::uint8_t> payload(100, 0x5a);
  for (std::uint32_t i = 0; i < 50; ++i) {
    EXPECT_TRUE(writer.write(channel.value(), i, 1000 + i, 1000 + i, payload.data(), payload.size()).is_ok());
  }
  const std::uint64_t on_disk = writer.statistics().message_count;
  fs::copy_file(mcap::McapWriter::temporary_path(scratch), tmp_path);  // the writer is still open
  return on_disk;
}

std::uint64_t verified_message_count(const std::string& path) {
  mcap::McapReader reader;
  const auto opened = reader.open(path);
  EXPECT_TRUE(opened.is_ok()) << opened.message();
  const auto verified = reader.verify();
  EXPECT_TRUE(verified.is_ok()) << verified.message();
  return reader.statistics().message_count;
}

}  // namespace

TEST(RecordingFiles, StampPlaceholder) {
  std::tm when{};
  when.tm_year = 2024 - 1900;
  when.tm_mon = 2;
  when.tm_mday = 5;
  when.tm_hour = 7;
  when.tm_min = 8;
  when.tm_sec = 9;
  when.tm_isdst = -1;
  const std::time_t t = std::mktime(&when);
  EXPECT_EQ(expand_output_path("runs/walk-{stamp}.mcap", t), "runs/walk-20240305-070809.mcap");
  EXPECT_EQ(expand_output_path("runs/fixed.mcap", t), "runs/fixed.mcap");
}

TEST(RecordingFiles, FreeOutputPathNumbersTakenNames) {
  const std::string dir = test::temp_dir("free_name");
  EXPECT_EQ(free_output_path(dir + "/run.mcap"), dir + "/run.mcap");
  std::ofstream(dir + "/run.mcap") << "x";
  EXPECT_EQ(free_output_path(dir + "/run.mcap"), dir + "/run-1.mcap");
  std::ofstream(dir + "/run-1.mcap.tmp") << "x";  // a live recorder's file
  EXPECT_EQ(free_output_path(dir + "/run.mcap"), dir + "/run-2.mcap");
}

TEST(RecordingFiles, RecoversALeftoverIntoItsName) {
  const std::string dir = test::temp_dir("recover_one");
  const std::uint64_t on_disk = write_unfinished(dir + "/run.mcap.tmp");
  ASSERT_GT(on_disk, 0u);
  const auto recovered = recover_leftovers(dir);
  ASSERT_EQ(recovered.size(), 1u);
  EXPECT_EQ(recovered[0].recovered_path, dir + "/run.mcap") << recovered[0].summary;
  EXPECT_FALSE(fs::exists(dir + "/run.mcap.tmp"));
  EXPECT_EQ(verified_message_count(dir + "/run.mcap"), on_disk);
}

TEST(RecordingFiles, NeverOverwritesAnExistingRecording) {
  const std::string dir = test::temp_dir("recover_exists");
  std::ofstream(dir + "/run.mcap") << "an earlier recording";
  write_unfinished(dir + "/run.mcap.tmp");
  const auto recovered = recover_leftovers(dir);
  ASSERT_EQ(recovered.size(), 1u);
  EXPECT_EQ(recovered[0].recovered_path, dir + "/run.recovered-1.mcap");
  EXPECT_GT(verified_message_count(dir + "/run.recovered-1.mcap"), 0u);
  std::ifstream earlier(dir + "/run.mcap");
  std::string text;
  std::getline(earlier, text);
  EXPECT_EQ(text, "an earlier recording");
}

TEST(RecordingFiles, LeavesWhatIsNotMcapAndWhatIsStillOpen) {
  const std::string dir = test::temp_dir("recover_skip");
  std::ofstream(dir + "/junk.mcap.tmp") << "not an mcap file";
  write_unfinished(dir + "/live.mcap.tmp");
  const int fd = ::open((dir + "/live.mcap.tmp").c_str(), O_RDONLY);  // as a recorder still writing it
  ASSERT_GE(fd, 0);
  const auto recovered = recover_leftovers(dir);
  ::close(fd);
  ASSERT_EQ(recovered.size(), 1u) << "the open file is skipped";
  EXPECT_EQ(recovered[0].tmp_path, dir + "/junk.mcap.tmp");
  EXPECT_TRUE(recovered[0].recovered_path.empty());
  EXPECT_FALSE(recovered[0].summary.empty());
  EXPECT_TRUE(fs::exists(dir + "/junk.mcap.tmp"));
  EXPECT_TRUE(fs::exists(dir + "/live.mcap.tmp"));
  EXPECT_TRUE(recover_leftovers(dir + "/no_such_dir").empty());
}
