// McapWriter::write() must not touch the heap in steady state, except in the call that closes a
// chunk (compression, chunk index bookkeeping). Counts every operator new in this test binary.

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <vector>

#include "test_files.hpp"
#include "walk_record/mcap_writer.hpp"

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace walk_record::mcap {
namespace {

TEST(McapWriterAllocation, WriteAllocatesOnlyWhenItClosesAChunk) {
  for (Compression compression : {Compression::kNone, Compression::kLz4, Compression::kZstd}) {
    WriterOptions options;
    options.compression = compression;
    options.chunk_target_bytes = 16 * 1024;
    McapWriter writer(options);
    ASSERT_TRUE(writer.open(test::temp_path("allocation.mcap")).is_ok());
    const auto schema = writer.add_schema("walk::Blob", "omgidl", "module walk { struct Blob { octet b[200]; }; };");
    std::vector<std::uint16_t> channels;
    channels.reserve(10);
    for (int c = 0; c < 10; ++c) {
      channels.push_back(writer.add_channel(schema.value(), "/t" + std::to_string(c), "cdr").value());
    }
    std::vector<std::uint8_t> payload(200, 0x5A);
    std::uint64_t tick = 0;
    auto write_one = [&] {
      const std::uint16_t channel = channels[tick % channels.size()];
      const Status status = writer.write(channel, static_cast<std::uint32_t>(tick), 1000 * tick, 1000 * tick,
                                         payload.data(), payload.size());
      ++tick;
      return status.is_ok();
    };
    // Warm up: let the chunk and index buffers reach their working size.
    while (writer.statistics().chunk_count < 3) ASSERT_TRUE(write_one());

    long allocations_in_plain_writes = 0;
    long plain_writes = 0;
    long chunk_closing_writes = 0;
    long allocations_in_closing_writes = 0;
    for (int i = 0; i < 2000; ++i) {
      const std::uint32_t chunks_before = writer.statistics().chunk_count;
      const long before = g_allocations.load();
      ASSERT_TRUE(write_one());
      const long allocated = g_allocations.load() - before;
      if (writer.statistics().chunk_count == chunks_before) {
        allocations_in_plain_writes += allocated;
        ++plain_writes;
      } else {
        allocations_in_closing_writes += allocated;
        ++chunk_closing_writes;
      }
    }
    EXPECT_EQ(allocations_in_plain_writes, 0) << compression_name(compression);
    EXPECT_GT(plain_writes, 1900) << compression_name(compression);
    EXPECT_GT(chunk_closing_writes, 10) << compression_name(compression);
    // The counter works: closing a chunk does allocate (its Chunk Index entry).
    EXPECT_GT(allocations_in_closing_writes, 0) << compression_name(compression);
    EXPECT_TRUE(writer.close().is_ok());
  }
}

}  // namespace
}  // namespace walk_record::mcap
