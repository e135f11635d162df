#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <set>
#include <string>

#include "walk_runtime/participant_id.hpp"

using walk::runtime::choose_participant_id;
using walk::runtime::metatraffic_unicast_port;
using walk::runtime::user_unicast_port;

TEST(ParticipantId, PortsFollowTheRtpsMapping) {
  EXPECT_EQ(metatraffic_unicast_port(0, 0), 7410u);
  EXPECT_EQ(user_unicast_port(0, 0), 7411u);
  EXPECT_EQ(metatraffic_unicast_port(61, 3), 7400u + 250u * 61u + 10u + 6u);
}

TEST(ParticipantId, SkipsIdsWhosePortsAreTaken) {
  const std::set<std::uint32_t> taken{metatraffic_unicast_port(5, 7), user_unicast_port(5, 8)};
  const auto is_taken = [&](std::uint32_t port) { return taken.count(port) > 0; };
  EXPECT_EQ(choose_participant_id(5, 7, is_taken), 9);
  EXPECT_EQ(choose_participant_id(5, 6, is_taken), 6);
}

TEST(ParticipantId, NeverTakesADiscoveryMulticastPort) {
  const auto none = [](std::uint32_t) { return false; };
  const int id = choose_participant_id(0, 120, none);  // 7410 + 2 * 120 = 7650, domain 1's multicast port
  EXPECT_EQ(id, 121);
  EXPECT_NE(metatraffic_unicast_port(0, id) % 250, 7400u % 250);
}

TEST(ParticipantId, WrapsAroundAndGivesUpWhenEverythingIsTaken) {
  const auto none = [](std::uint32_t) { return false; };
  EXPECT_EQ(choose_participant_id(0, walk::runtime::kMaxParticipantIds, none), 0);
  EXPECT_EQ(choose_participant_id(0, 0, [](std::uint32_t) { return true; }), -1);
  // Domain 232's ports leave no room above Fast DDS's own id range: Fast DDS chooses.
  EXPECT_EQ(choose_participant_id(232, 0, none), -1);
}

TEST(ParticipantId, AProcessNeverHandsOutOneIdTwice) {
  char tmpl[] = "/tmp/walk_pid_XXXXXX";
  const std::string dir = mkdtemp(tmpl);
  std::set<int> chosen;
  for (int i = 0; i < 200; ++i) {  // no segment files at all: only the process's own record stops a repeat
    const int id = choose_participant_id(11, dir);
    ASSERT_GE(id, 0);
    ASSERT_TRUE(chosen.insert(id).second) << "id " << id << " handed out twice";
  }
  std::system(("rm -rf " + dir).c_str());
}

TEST(ParticipantId, APortIsTakenWhileItsSegmentFileExists) {
  char tmpl[] = "/tmp/walk_pid_XXXXXX";
  const std::string dir = mkdtemp(tmpl);
  std::set<int> chosen;
  for (int i = 0; i < 5; ++i) {
    const int id = choose_participant_id(9, dir);
    ASSERT_GE(id, 0);
    EXPECT_TRUE(chosen.insert(id).second) << "id " << id << " chosen twice";
    std::ofstream(dir + "/fastrtps_port" + std::to_string(metatraffic_unicast_port(9, id))) << "x";
  }
  std::system(("rm -rf " + dir).c_str());
}
