// Real-time scheduling and memory locking, on request, before main(), in every executable of the stack
// (walk_add_executable compiles this file in, as it does src/fastdds_thread_id.cpp), as robot stacks run
// on hardware. Off by default (docs/timing.md, the loop benchmark's levers):
//   WALK_RT_PRIORITY=N   SCHED_FIFO at priority N (1..98) for the process, set before any thread starts, so
//                        every thread Fast DDS starts later inherits it (pthread's default inheritance);
//   WALK_MLOCK=1         mlockall(MCL_CURRENT | MCL_FUTURE): no page faults on the loop's path.
// A value that is not one of these, or a request the system refuses (no root, CAP_SYS_NICE or rtprio
// limit), ends the process with exit code 2 and says why: a run asked to be real time is never quietly
// measured without it.
#include <errno.h>
#include <sched.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>

extern "C" {

// Parses WALK_RT_PRIORITY's value: the priority, 0 for unset/empty, -1 for anything else.
__attribute__((visibility("default"), used)) int walk_realtime_parse_priority(const char* text) {
  if (text == nullptr || *text == '\0') return 0;
  char* end = nullptr;
  errno = 0;
  const long value = strtol(text, &end, 10);
  if (errno != 0 || *end != '\0' || value < 1 || value > 98) return -1;
  return static_cast<int>(value);
}

// Parses WALK_MLOCK's value: 1 to lock, 0 for unset/empty/"0", -1 for anything else.
__attribute__((visibility("default"), used)) int walk_realtime_parse_mlock(const char* text) {
  if (text == nullptr || *text == '\0' || strcmp(text, "0") == 0) return 0;
  return strcmp(text, "1") == 0 ? 1 : -1;
}

// Applies the environment's request; returns 0, or 2 after printing why it could not.
__attribute__((visibility("default"), used)) int walk_realtime_apply_from_env() {
  const char* priority_text = getenv("WALK_RT_PRIORITY");
  const char* mlock_text = getenv("WALK_MLOCK");
  const int priority = walk_realtime_parse_priority(priority_text);
  const int lock = walk_realtime_parse_mlock(mlock_text);
  if (priority < 0) {
    fprintf(stderr, "WALK_RT_PRIORITY: expected an integer in [1, 98] (SCHED_FIFO priority), got '%s'\n",
            priority_text);
    return 2;
  }
  if (lock < 0) {
    fprintf(stderr, "WALK_MLOCK: expected 1 (lock all memory) or 0, got '%s'\n", mlock_text);
    return 2;
  }
  if (priority > 0) {
    sched_param param{};
    param.sched_priority = priority;
    if (sched_setscheduler(0, SCHED_FIFO, &param) != 0) {
      fprintf(stderr, "WALK_RT_PRIORITY=%d: SCHED_FIFO refused (%s): needs root, CAP_SYS_NICE or an rtprio limit\n",
              priority, strerror(errno));
      return 2;
    }
  }
  if (lock > 0 && mlockall(MCL_CURRENT | MCL_FUTURE) != 0) {
    fprintf(stderr, "WALK_MLOCK=1: mlockall refused (%s): needs root, CAP_IPC_LOCK or a memlock limit\n",
            strerror(errno));
    return 2;
  }
  return 0;
}

}  // extern "C"

namespace {

// Before main(): no thread of the process exists yet.
const int kRealtimeStart = [] {
  const int code = walk_realtime_apply_from_env();
  if (code != 0) exit(code);
  return 0;
}();

}  // namespace
