// Real-time start (realtime_start.cpp, compiled into this binary as into every executable): the values
// it accepts, and the scheduling it gives a process that asks, in a forked child.
#include <sched.h>
#include <stdlib.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <thread>

extern "C" int walk_realtime_parse_priority(const char* text);
extern "C" int walk_realtime_parse_mlock(const char* text);
extern "C" int walk_realtime_apply_from_env();

TEST(RealtimeStart, AcceptsAPriorityOrNothing) {
  EXPECT_EQ(walk_realtime_parse_priority(nullptr), 0);
  EXPECT_EQ(walk_realtime_parse_priority(""), 0);
  EXPECT_EQ(walk_realtime_parse_priority("1"), 1);
  EXPECT_EQ(walk_realtime_parse_priority("98"), 98);
  for (const char* bad : {"0", "99", "-3", "abc", "50x", "5.5"})
    EXPECT_EQ(walk_realtime_parse_priority(bad), -1) << bad;
}

TEST(RealtimeStart, MemoryLockingIsOneOrZero) {
  EXPECT_EQ(walk_realtime_parse_mlock(nullptr), 0);
  EXPECT_EQ(walk_realtime_parse_mlock("0"), 0);
  EXPECT_EQ(walk_realtime_parse_mlock("1"), 1);
  EXPECT_EQ(walk_realtime_parse_mlock("yes"), -1);
}

TEST(RealtimeStart, ThisProcessWasNotAskedAndRunsAsUsual) { EXPECT_EQ(sched_getscheduler(0), SCHED_OTHER); }

namespace {

// In a child: apply the request, then report the policy of a thread started afterwards (exit code).
int child_policy(const char* priority, const char* mlock) {
  const pid_t pid = fork();
  if (pid == 0) {
    setenv("WALK_RT_PRIORITY", priority, 1);
    setenv("WALK_MLOCK", mlock, 1);
    if (walk_realtime_apply_from_env() != 0) _exit(100);
    int policy = -1;
    std::thread([&] { policy = sched_getscheduler(0); }).join();
    _exit(policy == SCHED_FIFO ? 0 : 101);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

TEST(RealtimeStart, AskedProcessesAndTheirLaterThreadsRunUnderFifo) {
  sched_param param{};
  param.sched_priority = 1;
  if (sched_setscheduler(0, SCHED_FIFO, &param) != 0) GTEST_SKIP() << "SCHED_FIFO not permitted here";
  param.sched_priority = 0;
  sched_setscheduler(0, SCHED_OTHER, &param);
  EXPECT_EQ(child_policy("10", "1"), 0);
  EXPECT_EQ(child_policy("abc", "0"), 100);  // refused with a message, exit code 2 in a real process
}
