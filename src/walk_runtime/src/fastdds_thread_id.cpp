// Replaces Fast DDS's WriterProxy::get_thread_id() in the process that links this file: every executable of
// the stack (walk_add_executable links walk_runtime::fastdds_thread_id).
//
// Why: Debian builds Fast DDS 2.9 with its assertions on (no NDEBUG), and every method of the
// reliable reader's WriterProxy starts with assert(get_mutex_owner() == get_thread_id()), where
// get_thread_id() is syscall(SYS_gettid). That is five or six system calls per received sample; at
// 7,000 samples/s they were 37 % of the recorder's CPU (perf), system calls being dear on this VM; every
// process of the loop receives samples every tick (docs/timing.md, the loop benchmark).
//
// How: the library calls the function through its PLT, so a definition in the executable comes
// first in symbol lookup (ELF interposition) and takes its place. It returns the same value, the
// calling thread's kernel id, read once per thread; the assertion still checks what it checked.
// Compiled into executables only: a shared library is not guaranteed to precede libfastrtps in the
// lookup order. WALK_FASTDDS_THREAD_ID_CACHE=0 in the environment asks the kernel every time, as the
// library does: the same binaries then measure the lever both ways (docs/timing.md, the loop benchmark).
#include <pthread.h>
#include <stdlib.h>
#include <string.h>
#include <sys/syscall.h>
#include <unistd.h>

namespace {

thread_local int cached_tid = 0;

bool cache_enabled() {
  const char* value = getenv("WALK_FASTDDS_THREAD_ID_CACHE");
  return value == nullptr || strcmp(value, "0") != 0;
}

// The one thread of a forked child has a new id but inherits the parent thread's cache.
const int kResetInChild = pthread_atfork(nullptr, nullptr, [] { cached_tid = 0; });

}  // namespace

// `int eprosima::fastrtps::rtps::WriterProxy::get_thread_id() const` by its mangled name: the class
// is internal to the library (no installed header). A const member function taking no argument has
// the calling convention of a function of `this`.
extern "C" int walk_fastdds_thread_id(const void* writer_proxy) __asm__(
    "_ZNK8eprosima8fastrtps4rtps11WriterProxy13get_thread_idEv");

extern "C" __attribute__((visibility("default"), used)) int walk_fastdds_thread_id(const void*) {
  (void)kResetInChild;
  static const bool cache = cache_enabled();
  if (!cache) return static_cast<int>(syscall(SYS_gettid));
  if (cached_tid == 0) cached_tid = static_cast<int>(syscall(SYS_gettid));
  return cached_tid;
}
