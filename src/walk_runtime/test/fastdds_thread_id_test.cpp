// The stack's replacement of Fast DDS's WriterProxy::get_thread_id() (fastdds_thread_id.cpp):
// symbol lookup, which libfastrtps's PLT uses too, finds it before the library's own, and it returns
// each thread's kernel id. The DDS tests of this binary then run through it under Fast DDS's own
// assertions (mutex owner == calling thread).
#include <dlfcn.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <thread>

namespace {

using ThreadIdFn = int (*)(const void*);
constexpr const char* kSymbol = "_ZNK8eprosima8fastrtps4rtps11WriterProxy13get_thread_idEv";

int kernel_tid() { return static_cast<int>(syscall(SYS_gettid)); }

}  // namespace

// The replacement as this binary links it (the same declaration as in fastdds_thread_id.cpp).
extern "C" int walk_fastdds_thread_id(const void*) __asm__("_ZNK8eprosima8fastrtps4rtps11WriterProxy13get_thread_idEv");

TEST(FastddsThreadId, LookupFindsTheReplacementFirst) {
  void* found = dlsym(RTLD_DEFAULT, kSymbol);
  ASSERT_NE(found, nullptr);
  EXPECT_EQ(found, reinterpret_cast<void*>(&walk_fastdds_thread_id));
  Dl_info info{};
  ASSERT_NE(dladdr(found, &info), 0);
  EXPECT_EQ(std::string(info.dli_fname).find("libfastrtps"), std::string::npos) << info.dli_fname;
}

TEST(FastddsThreadId, ReturnsTheCallingThreadsKernelId) {
  const auto fn = reinterpret_cast<ThreadIdFn>(dlsym(RTLD_DEFAULT, kSymbol));
  ASSERT_NE(fn, nullptr);
  EXPECT_EQ(fn(nullptr), kernel_tid());
  EXPECT_EQ(fn(nullptr), kernel_tid());  // cached
  int other = 0, other_expected = -1;
  std::thread([&] {
    other = fn(nullptr);
    other_expected = kernel_tid();
  }).join();
  EXPECT_EQ(other, other_expected);
  EXPECT_NE(other, kernel_tid());
}
