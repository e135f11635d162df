// Writes the MCAP and CDR seeds of tests/fuzz/corpus (run by scripts/fuzz --seeds; the output is
// committed, small files only): one CDR sample per topic, and short recordings of every topic in
// each compression, with CRCs, without them (so mutations reach the records), and cut short (a
// crashed recording, for recover()).
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "walk_interfaces/topics.hpp"
#include "walk_record/mcap_reader.hpp"
#include "walk_record/mcap_writer.hpp"
#include "walk_record/node/raw_type.hpp"

namespace mcap = walk_record::mcap;
namespace rtps = eprosima::fastrtps::rtps;

namespace {

using Bytes = std::vector<std::uint8_t>;

// A sample with a little in it: sequences of two items, so their paths are covered.
template <class T>
void fill(T&) {}
void fill(walk::msg::NodeStatus& s) {
  s.name("planner");
  s.parameters().resize(2);
  s.parameters()[0].name("kp");
  s.message("ok");
}
void fill(walk::msg::LauncherStatus& s) { s.processes().resize(2); }
void fill(foxglove::FrameTransforms& s) {
  s.transforms().resize(2);
  s.transforms()[0].child_frame_id("r_foot");
}
void fill(foxglove::Log& s) { s.message("walk_sim: started"); }
void fill(walk::msg::Correction& s) { s.source("bump_layer"); }
void fill(walk::msg::LayerTelemetry& s) {
  s.source("bump_layer");
  s.values().resize(2);
  s.values()[0].name("du_left_m");
}

template <class T>
Bytes serialize_one() {
  typename walk::msg::TypeSupportOf<T>::type support;
  T sample;
  fill(sample);
  rtps::SerializedPayload_t payload(support.getSerializedSizeProvider(&sample)());
  if (!support.serialize(&sample, &payload)) std::abort();
  return Bytes(payload.data, payload.data + payload.length);
}

Bytes sample_of(std::string_view type) {
#define WALK_SAMPLE_ROW(id, topic_name, Type, how) \
  if (type == #Type) return serialize_one<Type>();
  WALK_TOPIC_TABLE(WALK_SAMPLE_ROW)
#undef WALK_SAMPLE_ROW
  std::abort();
}

void write(const std::string& path, const Bytes& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

Bytes read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return Bytes(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

void check(const mcap::Status& status) {
  if (!status) {
    std::fprintf(stderr, "make_seeds: %s\n", status.message().c_str());
    std::exit(1);
  }
}

// A recording of every topic, `rounds` messages each, in 1 KiB chunks; `crashed` also receives a
// copy of the .tmp file as it is before close() (no summary, the open chunk not yet written).
void record(const std::string& path, mcap::Compression compression, int rounds, const std::string& crashed) {
  mcap::WriterOptions options;
  options.compression = compression;
  options.chunk_target_bytes = 1024;
  mcap::McapWriter writer(options);
  check(writer.open(path));
  std::map<std::string, std::uint16_t> schema_of;
  std::vector<std::uint16_t> channels;
  for (const auto& info : walk::topics::all()) {
    const std::string type(info.type_name);
    if (!schema_of.count(type)) {
      // Stand-in schema text: the reader does not parse it, and the real IDL would bloat the seeds.
      auto schema = writer.add_schema(type, "omgidl", "module walk { struct X { double x; }; };");
      check(schema.status());
      schema_of[type] = schema.value();
    }
    auto channel = writer.add_channel(schema_of[type], std::string(info.topic), "cdr", {{"dds_type", type}});
    check(channel.status());
    channels.push_back(channel.value());
  }
  mcap::AttachmentRecord attachment;
  attachment.name = "robot.urdf";
  attachment.media_type = "application/xml";
  const std::string urdf = "<robot name=\"r\"/>";
  attachment.data.assign(urdf.begin(), urdf.end());
  check(writer.add_attachment(attachment));
  std::uint32_t sequence = 0;
  for (int round = 0; round < rounds; ++round) {
    for (std::size_t i = 0; i < channels.size(); ++i) {
      const Bytes payload = sample_of(walk::topics::all()[i].type_name);
      const std::uint64_t t = 1000000 * static_cast<std::uint64_t>(round) + 1000 * (channels.size() - i);
      check(writer.write(channels[i], sequence++, t, t, payload.data(), payload.size()));
    }
  }
  if (!crashed.empty()) std::filesystem::copy_file(mcap::McapWriter::temporary_path(path), crashed);
  check(writer.close());
}

void put_u32(Bytes& bytes, std::uint64_t at, std::uint32_t value) {
  for (int i = 0; i < 4; ++i) bytes[at + i] = static_cast<std::uint8_t>(value >> (8 * i));
}

// The same file with every CRC set to 0 ("not computed"): a mutation then reaches the parsers.
Bytes without_crcs(const std::string& path) {
  mcap::McapReader reader;
  check(reader.open(path));
  Bytes bytes = read(path);
  for (const auto& index : reader.chunk_indexes()) put_u32(bytes, index.chunk_start_offset + 9 + 24, 0);
  put_u32(bytes, reader.footer().summary_start - 13 + 9, 0);  // DataEnd
  put_u32(bytes, bytes.size() - 8 - 4, 0);                    // Footer summary_crc
  return bytes;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_seeds CORPUS_DIR\n");
    return 2;
  }
  const std::string dir = argv[1];
  const std::string cdr = dir + "/fuzz_cdr_topics";
  const std::string mcap_dir = dir + "/fuzz_mcap_reader";
  std::filesystem::create_directories(cdr);
  std::filesystem::create_directories(mcap_dir);
  for (std::size_t i = 0; i < walk::topics::kTopicCount; ++i) {
    Bytes seed{static_cast<std::uint8_t>(i)};
    const Bytes payload = sample_of(walk::topics::all()[i].type_name);
    seed.insert(seed.end(), payload.begin(), payload.end());
    std::string name(walk::topics::all()[i].topic);
    for (char& c : name) c = c == '/' ? '.' : c;
    write(cdr + "/" + name + ".cdr", seed);
  }
  const std::string scratch = std::filesystem::temp_directory_path() / "walk_make_seeds.mcap";
  const std::pair<const char*, mcap::Compression> kinds[] = {
      {"none", mcap::Compression::kNone}, {"zstd", mcap::Compression::kZstd}, {"lz4", mcap::Compression::kLz4}};
  for (const auto& [name, compression] : kinds) {
    const std::string crashed = mcap_dir + "/crashed_" + name + ".mcap";
    std::filesystem::remove(crashed);
    record(mcap_dir + "/all_topics_" + name + ".mcap", compression, 2, crashed);
    write(mcap_dir + "/all_topics_" + name + "_nocrc.mcap", without_crcs(mcap_dir + "/all_topics_" + name + ".mcap"));
  }
  record(mcap_dir + "/one_round_none.mcap", mcap::Compression::kNone, 1, "");
  write(mcap_dir + "/one_round_none_nocrc.mcap", without_crcs(mcap_dir + "/one_round_none.mcap"));
  std::filesystem::remove(scratch);
  return 0;
}
