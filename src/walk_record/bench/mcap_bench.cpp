// Write throughput of McapWriter: messages/s and bytes/s for 200-byte and 2 kB messages, with
// zstd, lz4 and no compression, 1 MiB chunks, to a file in /tmp (page cache, no fsync).
// Budget: the recorder must take ~10 topics x 1 kHz = 10k messages/s in < 10% of a core, i.e.
// at least 100k messages/s here.

#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "walk_record/crc32.hpp"
#include "walk_record/mcap_writer.hpp"

namespace {

using walk_record::mcap::Compression;
using walk_record::mcap::McapWriter;
using walk_record::mcap::WriterOptions;

/// Sensor-like payloads: a CDR header then slowly varying doubles, so they compress as real data
/// does (neither random nor constant).
std::vector<std::vector<std::uint8_t>> make_payloads(std::size_t size, int count) {
  std::vector<std::vector<std::uint8_t>> payloads(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) {
    std::vector<std::uint8_t>& payload = payloads[static_cast<std::size_t>(i)];
    payload.assign(size, 0);
    payload[1] = 0x01;
    for (std::size_t offset = 8; offset + 8 <= size; offset += 8) {
      const double value = std::sin(0.001 * i + 0.1 * static_cast<double>(offset)) * 9.81;
      std::memcpy(&payload[offset], &value, sizeof(value));
    }
  }
  return payloads;
}

void BM_Write(benchmark::State& state) {
  const auto size = static_cast<std::size_t>(state.range(0));
  const auto compression = static_cast<Compression>(state.range(1));
  constexpr int kTopics = 10;
  const std::vector<std::vector<std::uint8_t>> payloads = make_payloads(size, 1000);
  WriterOptions options;
  options.compression = compression;
  McapWriter writer(options);
  const std::string path = "/tmp/walk_mcap_bench_" + std::to_string(::getpid()) + ".mcap";
  if (!writer.open(path)) {
    state.SkipWithError("cannot open the bench file");
    return;
  }
  const auto schema =
      writer.add_schema("walk::Blob", "omgidl", "module walk { struct Blob { sequence<octet> data; }; };");
  std::uint16_t channels[kTopics];
  for (int t = 0; t < kTopics; ++t) {
    channels[t] = writer.add_channel(schema.value(), "/bench/topic_" + std::to_string(t), "cdr").value();
  }
  std::uint64_t i = 0;
  for (auto _ : state) {
    const auto& payload = payloads[i % payloads.size()];
    const auto status = writer.write(channels[i % kTopics], static_cast<std::uint32_t>(i), 1000 * i, 1000 * i,
                                     payload.data(), payload.size());
    if (!status) {
      state.SkipWithError(status.message().c_str());
      break;
    }
    ++i;
  }
  (void)writer.close();  // summary writing is a one-off cost, kept out of the loop's per-item time
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * size));
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (file != nullptr) {
    std::fseek(file, 0, SEEK_END);
    const double file_bytes = static_cast<double>(std::ftell(file));
    std::fclose(file);
    state.counters["ratio"] = static_cast<double>(state.iterations() * size) / file_bytes;
  }
  std::remove(path.c_str());
}

BENCHMARK(BM_Write)
    ->ArgNames({"bytes", "compression"})
    ->ArgsProduct({{200, 2000},
                   {static_cast<int>(Compression::kZstd), static_cast<int>(Compression::kLz4),
                    static_cast<int>(Compression::kNone)}})
    ->MinTime(1.0);

}  // namespace

namespace {

// CRC-32 throughput: each chunk is hashed once uncompressed and once more (compressed) for the
// data-section CRC.
void BM_Crc32(benchmark::State& state) {
  std::vector<std::uint8_t> data(std::size_t{1} << 20);
  for (std::size_t i = 0; i < data.size(); ++i) data[i] = static_cast<std::uint8_t>(i * 2654435761u >> 24);
  for (auto _ : state) {
    benchmark::DoNotOptimize(walk_record::mcap::crc32(data.data(), data.size()));
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * data.size()));
}
BENCHMARK(BM_Crc32);

}  // namespace
