// Writes an MCAP file for the independent JavaScript check in tests/mcap_conformance:
// OMG IDL schema text (encoding "omgidl"), hand-serialized little-endian XCDR1 payloads
// (encoding "cdr"), and a JSON file listing the values each message must decode to.
//
// usage: conformance_writer OUT.mcap EXPECTED.json [zstd|lz4|none]

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "walk_record/mcap_writer.hpp"

namespace {

using walk_record::mcap::Compression;
using walk_record::mcap::McapWriter;
using walk_record::mcap::WriterOptions;

const char* const kIdl =
    "module walk {\n"
    "  struct Sample {\n"
    "    octet flag;\n"
    "    uint64 tick;\n"
    "    double values[3];\n"
    "    string<32> name;\n"
    "    short mode;\n"
    "    float gain;\n"
    "  };\n"
    "};\n";

struct Sample {
  std::uint8_t flag;
  std::uint64_t tick;
  double values[3];
  std::string name;
  std::int16_t mode;
  float gain;
};

/// Classic CDR (XCDR1) little-endian: each primitive aligned to its own size (8 for 64-bit),
/// offsets counted from the end of the 4-byte encapsulation header.
class CdrLittleEndian {
 public:
  CdrLittleEndian() : bytes_{0x00, 0x01, 0x00, 0x00} {}  // CDR_LE, options 0

  template <typename T>
  void put(T value) {
    align(sizeof(T));
    unsigned char raw[sizeof(T)];
    std::memcpy(raw, &value, sizeof(T));  // the host is little-endian (x86-64, aarch64)
    bytes_.insert(bytes_.end(), raw, raw + sizeof(T));
  }
  void put_string(const std::string& text) {
    put(static_cast<std::uint32_t>(text.size() + 1));  // length includes the terminating NUL
    bytes_.insert(bytes_.end(), text.begin(), text.end());
    bytes_.push_back(0);
  }
  const std::vector<std::uint8_t>& bytes() const { return bytes_; }

 private:
  void align(std::size_t alignment) {
    while ((bytes_.size() - 4) % alignment != 0) bytes_.push_back(0);
  }
  std::vector<std::uint8_t> bytes_;
};

std::vector<std::uint8_t> serialize(const Sample& sample) {
  CdrLittleEndian cdr;
  cdr.put(sample.flag);
  cdr.put(sample.tick);
  for (double value : sample.values) cdr.put(value);
  cdr.put_string(sample.name);
  cdr.put(sample.mode);
  cdr.put(sample.gain);
  return cdr.bytes();
}

std::string number(double value) {
  char text[40];
  std::snprintf(text, sizeof(text), "%.17g", value);
  return text;
}

/// The expected decoded value; uint64 as a decimal string (JavaScript decodes it as a BigInt).
std::string to_json(const std::string& topic, int index, const Sample& sample) {
  return "{\"topic\": \"" + topic + "\", \"index\": " + std::to_string(index) +
         ", \"value\": {\"flag\": " + std::to_string(sample.flag) + ", \"tick\": \"" + std::to_string(sample.tick) +
         "\", \"values\": [" + number(sample.values[0]) + ", " + number(sample.values[1]) + ", " +
         number(sample.values[2]) + "], \"name\": \"" + sample.name + "\", \"mode\": " + std::to_string(sample.mode) +
         ", \"gain\": " + number(static_cast<double>(sample.gain)) + "}}";
}

Sample make_sample(int topic, int index) {
  Sample sample;
  sample.flag = static_cast<std::uint8_t>((index + topic) % 2);
  // Above 2^53 on purpose: the decoder must keep all 64 bits.
  sample.tick = 9'007'199'254'740'993ull + static_cast<std::uint64_t>(index) * 1000 + topic;
  sample.values[0] = 0.001 * index - 0.25;
  sample.values[1] = std::sin(0.1 * index) * (topic + 1);
  sample.values[2] = -1.0e-9 * index * index;
  sample.name = (topic == 0 ? "left_" : "right_") + std::to_string(index);
  sample.mode = static_cast<std::int16_t>(index % 7 - 3);
  sample.gain = 0.5f + 0.125f * static_cast<float>(index % 5) + 1.0e-3f * static_cast<float>(topic);
  return sample;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s OUT.mcap EXPECTED.json [zstd|lz4|none]\n", argv[0]);
    return 2;
  }
  const auto compression = walk_record::mcap::compression_from_string(argc > 3 ? argv[3] : "zstd");
  if (!compression) {
    std::fprintf(stderr, "%s\n", compression.status().message().c_str());
    return 2;
  }
  WriterOptions options;
  options.compression = compression.value();
  options.chunk_target_bytes = 2048;  // several chunks, so chunk indexes and ordering are exercised
  McapWriter writer(options);
  if (!writer.open(argv[1])) {
    std::fprintf(stderr, "cannot open %s\n", argv[1]);
    return 1;
  }
  const auto schema = writer.add_schema("walk::Sample", "omgidl", kIdl);
  const char* const topics[] = {"/walk/sample_left", "/walk/sample_right"};
  std::uint16_t channels[2] = {};
  for (int t = 0; t < 2; ++t) {
    const auto channel = writer.add_channel(schema.value(), topics[t], "cdr");
    if (!channel) {
      std::fprintf(stderr, "%s\n", channel.status().message().c_str());
      return 1;
    }
    channels[t] = channel.value();
  }
  constexpr int kMessagesPerTopic = 120;
  std::string json = "[\n";
  for (int index = 0; index < kMessagesPerTopic; ++index) {
    for (int t = 0; t < 2; ++t) {
      const Sample sample = make_sample(t, index);
      const std::vector<std::uint8_t> payload = serialize(sample);
      const std::uint64_t log_time_ns = 1'000'000ull * static_cast<std::uint64_t>(index) + 10 * t;
      const auto status = writer.write(channels[t], static_cast<std::uint32_t>(index), log_time_ns, log_time_ns,
                                       payload.data(), payload.size());
      if (!status) {
        std::fprintf(stderr, "%s\n", status.message().c_str());
        return 1;
      }
      json += (index == 0 && t == 0 ? "  " : ",\n  ") + to_json(topics[t], index, sample);
    }
  }
  json += "\n]\n";
  const auto closed = writer.close();
  if (!closed) {
    std::fprintf(stderr, "%s\n", closed.message().c_str());
    return 1;
  }
  FILE* out = std::fopen(argv[2], "w");
  if (out == nullptr || std::fputs(json.c_str(), out) < 0 || std::fclose(out) != 0) {
    std::fprintf(stderr, "cannot write %s\n", argv[2]);
    return 1;
  }
  return 0;
}
