// Real child processes (sh), so the SIGINT -> SIGTERM -> SIGKILL escalation and restarts are real.
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <algorithm>
#include <fstream>
#include <thread>

#include "walk_tools/process_supervisor.hpp"

using namespace walk::tools;

namespace {

// A script file as the executable: it ignores the --name NAME arguments every process is given.
ProcessSpec shell(const std::string& name, const std::string& script, RestartPolicy restart = RestartPolicy::kNever) {
  const std::string path = "/tmp/walk_supervisor_test_" + name + ".sh";
  std::ofstream(path) << "#!/bin/sh\n" << script << "\n";
  chmod(path.c_str(), 0755);
  ProcessSpec spec;
  spec.name = name;
  spec.executable = path;
  spec.restart = restart;
  spec.restart_delay_s = 0.05;
  return spec;
}

template <class Pred>
bool poll_until(ProcessSupervisor& s, Pred pred, double timeout_s) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (!pred()) {
    if (std::chrono::steady_clock::now() > until) return false;
    s.poll();
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return true;
}

}  // namespace

TEST(ProcessSupervisor, EscalatesToSigkillForAProcessIgnoringSignals) {
  ProcessSupervisor s({shell("stubborn", "trap '' INT TERM; while true; do sleep 0.05; done")}, 0.2, 0.2);
  s.start_autostart();
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  EXPECT_EQ(s.stop("stubborn"), "");
  ASSERT_TRUE(poll_until(
      s, [&] { return s.all_stopped(); }, 3.0));
  EXPECT_EQ(s.status()[0].last_exit_code, 128 + 9);
}

TEST(ProcessSupervisor, SigintStopsAWellBehavedProcess) {
  ProcessSupervisor s({shell("polite", "trap 'exit 0' INT; while true; do sleep 0.05; done")}, 2.0, 2.0);
  s.start_autostart();
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  s.stop_all();
  ASSERT_TRUE(poll_until(
      s, [&] { return s.all_stopped(); }, 1.5));
  EXPECT_EQ(s.status()[0].last_exit_code, 0);
}

TEST(ProcessSupervisor, RestartsOnFailureOnlyAndReportsUnknownNames) {
  ProcessSupervisor s(
      {shell("crashy", "exit 3", RestartPolicy::kOnFailure), shell("clean", "exit 0", RestartPolicy::kOnFailure)}, 1,
      1);
  s.start_autostart();
  ASSERT_TRUE(poll_until(
      s, [&] { return s.status()[0].restarts >= 2; }, 3.0));
  EXPECT_EQ(s.status()[1].restarts, 0u);
  EXPECT_EQ(s.status()[0].last_exit_code, 3);
  EXPECT_EQ(s.start("nobody"), "no process named 'nobody' in the launch file");
}

TEST(ProcessSupervisor, AConfigurationErrorIsNotRestartedAndQuickFailuresBackOff) {
  ProcessSupervisor s(
      {shell("misconfigured", "exit 2", RestartPolicy::kAlways), shell("crashy", "exit 3", RestartPolicy::kOnFailure)},
      1, 1);
  s.start_autostart();
  // crashy: 0 s, then 0.1, 0.2, 0.4 ... between restarts; in 1 s it restarts about 4 times, not hundreds.
  const auto begin = std::chrono::steady_clock::now();
  while (std::chrono::steady_clock::now() - begin < std::chrono::seconds(1)) {
    s.poll();
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  EXPECT_EQ(s.status()[0].restarts, 0u) << "exit 2 means the config was refused: restarting cannot help";
  EXPECT_EQ(s.status()[0].last_exit_code, 2);
  EXPECT_FALSE(s.status()[0].running);
  EXPECT_GE(s.status()[1].restarts, 2u);
  EXPECT_LE(s.status()[1].restarts, 6u) << "the restart delay doubles after each quick failure";
}

TEST(ProcessSupervisor, GivesUpAfterRestartLimitQuickFailuresInARowUntilStartedAgain) {
  ProcessSpec crashy = shell("crashy_limited", "exit 3", RestartPolicy::kOnFailure);
  crashy.restart_limit = 3;
  std::vector<std::string> lines;
  ProcessSupervisor s({crashy}, 1, 1, [&](const std::string&, const std::string& line) { lines.push_back(line); });
  s.start_autostart();
  // Back-off 0.05, 0.1, 0.2 s: three restarts, then the fourth quick failure ends it, well within 3 s.
  const auto gave_up = [&] {
    return std::any_of(lines.begin(), lines.end(), [](const std::string& l) {
      return l.find("not restarted (restart_limit 3)") != std::string::npos;
    });
  };
  ASSERT_TRUE(poll_until(s, gave_up, 3.0));
  EXPECT_EQ(s.status()[0].restarts, 3u);
  EXPECT_FALSE(s.status()[0].running);
  // It stays given up ...
  poll_until(
      s, [] { return false; }, 0.5);
  EXPECT_EQ(s.status()[0].restarts, 3u);
  // ... until the operator starts it again: the limit counts afresh.
  EXPECT_EQ(s.start("crashy_limited"), "");
  ASSERT_TRUE(poll_until(
      s, [&] { return s.status()[0].restarts >= 5; }, 3.0));
}

TEST(ProcessSupervisor, AStartWhileItsStopIsUnderWayStartsItOnceItHasExited) {
  // Takes 0.3 s to wind down after SIGINT, as a node does.
  ProcessSupervisor s({shell("slow_stop", "trap 'sleep 0.3; exit 0' INT; while true; do sleep 0.05; done")}, 2.0, 2.0);
  s.start_autostart();
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  const pid_t first = s.status()[0].pid;
  EXPECT_EQ(s.stop("slow_stop"), "");
  EXPECT_EQ(s.start("slow_stop"), "") << "not 'already running': the operator's stop-then-start";
  EXPECT_TRUE(s.start_pending("slow_stop"));
  ASSERT_TRUE(poll_until(
      s, [&] { return s.status()[0].running && s.status()[0].pid != first; }, 3.0));
  EXPECT_FALSE(s.start_pending("slow_stop"));
  EXPECT_EQ(s.start("slow_stop"), "slow_stop is already running");
  // A stop after the pending start cancels it.
  EXPECT_EQ(s.stop("slow_stop"), "");
  EXPECT_EQ(s.start("slow_stop"), "");
  EXPECT_EQ(s.stop("slow_stop"), "");
  ASSERT_TRUE(poll_until(
      s, [&] { return s.all_stopped(); }, 3.0));
  poll_until(
      s, [] { return false; }, 0.3);
  EXPECT_FALSE(s.status()[0].running);
}

TEST(ProcessSupervisor, HandsOnEveryLineAChildPrintsWithItsName) {
  std::vector<std::pair<std::string, std::string>> lines;
  ProcessSupervisor s({shell("talker", "echo 'to stdout'; echo 'to stderr' >&2; printf 'no newline'")}, 1.0, 1.0,
                      [&](const std::string& process, const std::string& line) { lines.emplace_back(process, line); });
  s.start_autostart();
  ASSERT_TRUE(poll_until(
      s, [&] { return s.all_stopped(); }, 3.0));
  const auto has = [&](const std::string& process, const std::string& line) {
    return std::find(lines.begin(), lines.end(), std::make_pair(process, line)) != lines.end();
  };
  EXPECT_TRUE(has("talker", "to stdout"));
  EXPECT_TRUE(has("talker", "to stderr"));
  EXPECT_TRUE(has("talker", "no newline"));  // the rest, handed on when the child is gone
  EXPECT_TRUE(has("launch", "[launch] talker exited with code 0"));
}
