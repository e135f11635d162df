#include "walk_tools/output_lines.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace walk::tools {
namespace {

TEST(LineSplitter, JoinsPiecesIntoLinesAndKeepsTheRestUntilFinish) {
  LineSplitter splitter;
  std::vector<std::string> lines;
  const auto collect = [&](const std::string& line) { lines.push_back(line); };
  splitter.feed("[sim] st", 8, collect);
  EXPECT_TRUE(lines.empty());
  splitter.feed("arted\n\nnext", 11, collect);
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0], "[sim] started");
  EXPECT_EQ(lines[1], "");
  splitter.finish(collect);
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[2], "next");
}

TEST(LineSplitter, CutsALineThatNeverEnds) {
  LineSplitter splitter;
  std::vector<std::string> lines;
  const std::string endless(LineSplitter::kMaxLine + 10, 'x');
  splitter.feed(endless.data(), endless.size(), [&](const std::string& line) { lines.push_back(line); });
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(lines[0].size(), LineSplitter::kMaxLine);
}

TEST(LogLevel, FollowsTheWordsOfTheLine) {
  EXPECT_EQ(log_level_of("[launch] started sim (pid 12)"), LogLevel::kInfo);
  EXPECT_EQ(log_level_of("walk_sim: config/sim/sim.yaml: key 'x': expected a number"), LogLevel::kError);
  EXPECT_EQ(log_level_of("[commander] Error: IK failed"), LogLevel::kError);
  EXPECT_EQ(log_level_of("[launch] sim refused its configuration (exit 2): not restarted"), LogLevel::kError);
  EXPECT_EQ(log_level_of("[launch] sim ignored SIGINT; sending SIGTERM"), LogLevel::kWarning);
  EXPECT_EQ(log_level_of("walk_record: 3 dropped"), LogLevel::kWarning);
  EXPECT_EQ(log_level_of("walk_record: walk/log   4 recorded      0 dropped      0 lost"), LogLevel::kInfo);
  EXPECT_EQ(log_level_of("walk_record: 10 dropped"), LogLevel::kWarning);
  EXPECT_EQ(log_level_of("[launch] sim exited with code 0"), LogLevel::kInfo);
  EXPECT_EQ(log_level_of("[launch] sim exited with code 139"), LogLevel::kError);
}

}  // namespace
}  // namespace walk::tools
