#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include "walk_runtime/shm_hygiene.hpp"

TEST(ShmHygiene, RemovesOnlyUnusedFastDdsFiles) {
  char tmpl[] = "/tmp/walk_shm_XXXXXX";
  const std::string dir = mkdtemp(tmpl);
  std::ofstream(dir + "/fastrtps_stale1") << "x";
  std::ofstream(dir + "/fast_datasharing_stale2") << "x";
  std::ofstream(dir + "/unrelated") << "x";
  std::ofstream held(dir + "/fastrtps_in_use");  // this process holds it open
  held << "x" << std::flush;

  EXPECT_EQ(walk::runtime::fastdds_shm_files(dir).size(), 3u);
  const auto removed = walk::runtime::remove_stale_shm(dir);
  EXPECT_EQ(removed.size(), 2u);
  const auto left = walk::runtime::fastdds_shm_files(dir);
  ASSERT_EQ(left.size(), 1u);
  EXPECT_EQ(left[0], "fastrtps_in_use");
  EXPECT_TRUE(std::ifstream(dir + "/unrelated").good());
  EXPECT_TRUE(walk::runtime::remove_stale_shm(dir).empty());
  // Once this process says its own files do not count, the one it holds is stale too.
  const auto removed_own = walk::runtime::remove_stale_shm(dir, walk::runtime::ShmUsers::kOthers);
  ASSERT_EQ(removed_own.size(), 1u);
  EXPECT_TRUE(walk::runtime::fastdds_shm_files(dir).empty());
  held.close();
  std::system(("rm -rf " + dir).c_str());
}
